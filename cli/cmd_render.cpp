// `toonc render PRESET -o sphere.png [--target glsl|hlsl|wgsl|godot] [--compare] ...`: draws a
// preset's emitted GLSL or HLSL with the headless Vulkan renderer (its WGSL with Chromium's
// WebGPU, lib/wgsl_render) and, with --compare, checks the picture against the CPU reference
// (docs/rendering.md).
#include <algorithm>
#include <cmath>
#include <deque>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>

#include "command_registry.h"
#include "compare/edges_check.h"
#include "compare/render_check.h"
#include "exit_codes.h"
#include "godot_render/godot_edges.h"
#include "godot_render_setup.h"
#include "image/image.h"
#include "render/preset_input.h"
#include "render/supersample.h"
#include "render_setup.h"
#include "wgsl_render/webgpu_render.h"

namespace toonc::cli {
namespace {

struct RenderArgs {
  std::string preset;
  std::string out = "render.png";
  std::string target = "glsl";
  int aa = 1;
  render::ShadowOptions shadow;  // the cast-shadow pass (docs/rendering.md, "Cast shadows")
  std::string device;
  bool compare = false;
  std::string diff;
  std::string reference_out;
  double probe_tolerance = compare::kProbeTolerance;
  std::string engine_dir;   // --target godot / wgsl: the installed harness
  std::string work_dir;     // --target godot / wgsl: keep the pack (frame package) and the harness output here
  SceneArgs scene;
};

// One image comparison (compare.h) as JSON.
nlohmann::json compare_report_json(const compare::CompareReport& r) {
  return {{"max_abs", r.max_abs},
          {"mean_abs", r.mean_abs},
          {"psnr_db", std::isinf(r.psnr) ? nlohmann::json("inf") : nlohmann::json(r.psnr)},
          {"fraction_over_tolerance", r.fraction_over},
          {"max_abs_shifted", r.max_abs_shifted},
          {"edge_displacement_mean_px", r.edge_mean_px},
          {"edge_displacement_max_px", r.edge_max_px},
          {"passed_by", r.passed_by()},
          {"pass", r.pass}};
}

nlohmann::json report_json(const compare::RenderCheck& c) {
  nlohmann::json probes = nlohmann::json::array();
  for (auto& p : c.probes)
    probes.push_back({{"name", p.probe.name}, {"x", p.probe.x}, {"y", p.probe.y}, {"error", p.error}, {"pass", p.pass}});
  nlohmann::json j = compare_report_json(c.report);
  j["probes"] = probes;
  j["pass"] = c.pass();
  j["reference_ms"] = c.reference.ms;
  return j;
}

// What the Godot edge comparison found, as JSON (godot_render::EdgesParity).
nlohmann::json edges_parity_json(const godot_render::EdgesParity& p) {
  nlohmann::json j = {{"pass", p.pass()},
                      {"against", "the lavapipe edge pass on the screen and depth textures Godot's quad read"},
                      {"lines", compare_report_json(p.report)},
                      {"mask_vs_reference", p.lavapipe.pass()}};
  if (p.factor == 1) return j;
  j["resolved"] = compare_report_json(p.resolved);
  j["coverage"] = {{"pass", p.coverage.pass()},
                   {"partial_pixels", p.coverage.partial},
                   {"unexplained", p.coverage.unexplained},
                   {"max_error", p.coverage.max_error}};
  j["edges_resolve_in_godot"] = compare_report_json(p.in_godot);
  if (p.has_scaling_3d)
    j["scaling_3d_scale_measured"] = {{"vs_linear_light_resolve", compare_report_json(p.scaling_3d)},
                                      {"max_abs_vs_encoded_bytes_resolve", p.scaling_3d_max_vs_encoded}};
  return j;
}

// An edge preset's --aa must make a square grid (render/supersample.h): usage error otherwise.
int refuse_edge_samples(int aa) {
  std::cerr << "toonc: error: the edge pass anti-aliases by supersampling a square grid of samples: --aa 4 (2x2) "
               "or --aa 16 (4x4), not " << aa << "\n";
  return kUsageError;
}

// Godot's messages over all of a run's frames, each once (the frames load the same files).
void print_godot_messages(const godot_render::GodotRenderRun& run) {
  std::set<std::string> said;
  for (const auto& f : run.frames)
    for (const auto& d : f.diagnostics)
      if (said.insert(format_diagnostic(d)).second) std::cerr << format_diagnostic(d) << "\n";
}

// `render --target godot --json` on an edge preset; `parity` null when nothing was compared.
void print_godot_edges_json(const RenderArgs& a, const godot_render::GodotRenderRun& run, const ImageRGBA8& picture,
                            const godot_render::EdgesOverlay& overlay, const godot_render::EdgesParity* parity,
                            int code) {
  nlohmann::json j = {{"preset", a.preset},       {"target", "godot"},          {"engine", run.engine_version},
                      {"renderer", run.renderer}, {"webgl", run.webgl},         {"output", a.out},
                      {"width", picture.width},   {"height", picture.height},   {"samples", a.aa},
                      {"godot_ms", run.wall_ms},  {"exit_code", code}};
  if (overlay.supersampling > 1)
    j["supersampling"] = {{"grid", overlay.supersampling}, {"resolved_by", "godot/edges_resolve.gdshader"}};
  if (overlay.variant) j["edges_variant"] = "Compatibility (no normal source or grazing mask)";
  if (parity) j["compare"] = {{"edges", edges_parity_json(*parity)}};
  std::cout << j.dump(2) << "\n";
}

void print_godot_edges_text(const RenderArgs& a, const godot_render::GodotRenderRun& run, const ImageRGBA8& picture,
                            const godot_render::EdgesOverlay& overlay, const godot_render::EdgesParity* parity) {
  const int factor = overlay.supersampling;
  std::cout << "wrote " << a.out << " (" << picture.width << "x" << picture.height << ", godot with edge lines"
            << (overlay.variant ? " (Compatibility variant)" : "");
  if (factor > 1) std::cout << ", anti-aliased: " << factor << "x" << factor << " samples resolved by edges_resolve.gdshader";
  std::cout << ", " << run.wall_ms << " ms with the engine boot)\n";
  if (!parity) return;
  std::cout << "godot lines vs the lavapipe edge pass on Godot's inputs: " << parity->report.summary() << "\n"
            << "lavapipe line mask vs the CPU edge reference: " << (parity->lavapipe.pass() ? "agrees" : "DIFFERS")
            << "\n";
  if (factor > 1) {
    std::cout << "resolved: " << parity->resolved.summary() << "\n"
              << "resolved line coverage vs the CPU edge reference: " << parity->coverage.partial
              << " partly covered pixels, max error " << parity->coverage.max_error << ", "
              << parity->coverage.unexplained << " unexplained\n"
              << "edges_resolve.gdshader in Godot vs the CPU resolve: " << parity->in_godot.summary() << "\n";
  }
  std::cout << (parity->pass() ? "Godot's edge lines match" : "Godot's edge lines do NOT match") << "\n";
}

// The overlay `render --target godot` draws for an edge preset at `factor` x `factor` samples.
bool plan_godot_edges(const BuildResult& build, const render::Scene& scene, int factor,
                      std::deque<BuildResult>* variants, godot_render::ProjectOptions* project,
                      godot_render::EdgesOverlay* overlay) {
  std::string error;
  const bool planned = factor == 1
                           ? godot_render::edges_overlay_job(build, scene, variants, project, overlay, &error)
                           : godot_render::supersampled_edges_overlay_job(build, scene, factor, variants, project,
                                                                          overlay, &error);
  if (!planned) std::cerr << "toonc: error: " << error << "\n";
  return planned;
}

// `--target godot` on a preset with edge lines: the scene with the preset's edges_quad.tscn
// under its camera (the Compatibility variant where the preset reads the normal buffer). --aa 4
// or 16 draws it 2x2 or 4x4 times larger with the preset scaled for it and shows it through
// edges_resolve.gdshader, as docs/godot.md tells users to. With --compare, against the lavapipe
// edge pass on the screen and depth textures Godot's quad read (godot_render/godot_edges.h).
int run_render_godot_edges(const RenderArgs& a, const BuildResult& build, const render::Scene& scene,
                           const godot_engine::EngineLocation& engine, const std::string& work,
                           const GlobalOptions& global) {
  const int factor = render::supersampling_factor(a.aa);
  if (factor == 0) return refuse_edge_samples(a.aa);
  std::deque<BuildResult> variants;
  godot_render::ProjectOptions project;
  godot_render::EdgesOverlay overlay;
  if (!plan_godot_edges(build, scene, factor, &variants, &project, &overlay)) return kUsageError;
  std::string error;
  // Without --compare only the picture: no frame without the lines, no probes.
  std::vector<godot_render::GodotRenderJob> jobs = overlay.jobs();
  if (!a.compare) jobs = {jobs[overlay.picture_job()]};
  godot_render::GodotRenderRun run = godot_render::render_in_godot(engine, jobs, project, work);
  const size_t picture_at = a.compare ? overlay.picture_job() : 0;
  if (run.frames.size() != jobs.size() || !run.frames[picture_at].rendered) {
    print_godot_messages(run);
    std::cerr << "toonc: error: " << (run.error.empty() ? "Godot drew no frame" : run.error) << "\n";
    return run.environment_missing ? kEnvironmentMissing : kValidationFailed;
  }
  const godot_render::GodotFrame& picture = run.frames[picture_at];
  if (!write_png(a.out, picture.image, &error)) {
    std::cerr << "toonc: error: " << error << "\n";
    return kInternalError;
  }
  int code = kOk;
  for (const auto& f : run.frames)
    if (f.has_errors()) code = kValidationFailed;
  godot_render::EdgesParity parity;
  if (a.compare && code == kOk) {
    auto renderer = open_renderer(a.device, &code);
    if (!renderer) return code;
    if (!godot_render::compare_edges_with_lavapipe(*renderer, overlay, run.frames.data(), &parity, &error)) {
      std::cerr << "toonc: error: " << error << "\n";
      return kValidationFailed;
    }
    if (!parity.pass()) code = kCompareFailed;
    const ImageRGBA8& expected = factor == 1 ? parity.expected : parity.expected_resolved;
    if ((!a.diff.empty() && !write_png(a.diff, compare::diff_image(picture.image, expected, {}), &error)) ||
        (!a.reference_out.empty() && !write_png(a.reference_out, expected, &error))) {
      std::cerr << "toonc: error: " << error << "\n";
      return kInternalError;
    }
  }
  print_godot_messages(run);
  const bool compared = a.compare && code != kValidationFailed;
  if (global.json) print_godot_edges_json(a, run, picture.image, overlay, compared ? &parity : nullptr, code);
  else print_godot_edges_text(a, run, picture.image, overlay, compared ? &parity : nullptr);
  return code;
}

// `--target godot`: the preset's Godot material in the real Godot 4.6 engine on the same scene
// (lib/godot_render); with --compare, checked against the lavapipe GLSL render of that scene.
int run_render_godot(const RenderArgs& a, const render::Scene& scene, const GlobalOptions& global) {
  int code = kOk;
  BuildResult build;
  if (!compile_for_godot_render(a.preset, &build, &code)) return code;
  const bool edge_pass = build.plan.pass(PassKind::Edges) != nullptr;
  if (!edge_pass && a.aa == 16) {
    std::cerr << "toonc: error: Godot's MSAA has 1, 2, 4 or 8 samples; --aa 16 (4x4 supersampling) is for edge "
                 "presets\n";
    return kUsageError;
  }
  godot_engine::EngineLocation engine;
  if (!locate_godot(a.engine_dir, &engine, &code)) return code;
  GodotWorkDir work(a.work_dir);
  if (!work.ok()) {
    std::cerr << "toonc: error: cannot create a work folder for Godot\n";
    return kInternalError;
  }
  if (edge_pass) return run_render_godot_edges(a, build, scene, engine, work.path(), global);
  godot_render::ParityRun parity;
  godot_render::GodotFrame frame;
  if (a.compare) {
    auto renderer = open_renderer(a.device, &code);
    if (!renderer) return code;
    godot_render::ParityOptions options;
    options.samples = a.aa;
    options.probe_tolerance = a.probe_tolerance;
    options.work_dir = work.path();
    std::string error;
    bool missing = false;
    if (!godot_render::check_godot_parity(*renderer, {&build}, scene, engine, options, &parity, &error, &missing)) {
      std::cerr << "toonc: error: " << error << "\n";
      return missing ? kEnvironmentMissing : kUsageError;
    }
    frame = parity.presets[0].godot;
  } else {
    auto run = godot_render::render_in_godot(engine, {godot_render::parity_job(build, scene, a.aa)}, {}, work.path());
    parity.godot = run;
    if (!run.frames.empty()) frame = run.frames[0];
  }
  if (!parity.godot.error.empty() && !frame.rendered) {
    for (const auto& d : frame.diagnostics)
      std::cerr << d.file << (d.pos.line ? ":" + std::to_string(d.pos.line) + ":1" : "") << ": error: " << d.message
                << "\n";
    std::cerr << "toonc: error: " << parity.godot.error << "\n";
    return parity.godot.environment_missing ? kEnvironmentMissing : kValidationFailed;
  }
  std::string error;
  if (frame.rendered && !write_png(a.out, frame.image, &error)) {
    std::cerr << "toonc: error: " << error << "\n";
    return kInternalError;
  }
  if (frame.has_errors() || !frame.rendered) code = kValidationFailed;
  else if (a.compare && !parity.presets[0].pass()) code = kCompareFailed;
  if (a.compare && !a.diff.empty() && frame.rendered &&
      !write_png(a.diff, compare::diff_image(frame.image, parity.presets[0].glsl, {}), &error)) {
    std::cerr << "toonc: error: " << error << "\n";
    return kInternalError;
  }
  if (a.compare && !a.reference_out.empty() && !write_png(a.reference_out, parity.presets[0].glsl, &error)) {
    std::cerr << "toonc: error: " << error << "\n";
    return kInternalError;
  }
  if (global.json) {
    nlohmann::json j = {{"preset", a.preset},
                        {"target", "godot"},
                        {"engine", parity.godot.engine_version},
                        {"renderer", parity.godot.renderer},
                        {"webgl", parity.godot.webgl},
                        {"output", a.out},
                        {"width", scene.width},
                        {"height", scene.height},
                        {"samples", a.aa},
                        {"godot_ms", parity.godot.wall_ms},
                        {"exit_code", code}};
    nlohmann::json diags = nlohmann::json::array();
    for (const auto& d : frame.diagnostics)
      diags.push_back({{"file", d.file}, {"line", d.pos.line}, {"severity", d.severity == Severity::Error ? "error" : "warning"},
                       {"message", d.message}});
    j["diagnostics"] = diags;
    if (a.compare) {
      const auto& p = parity.presets[0];
      compare::RenderCheck as_check;
      as_check.report = p.report;
      as_check.probes = p.probes;
      as_check.probes_pass = p.probes_pass;
      j["compare"] = report_json(as_check);
      j["compare"]["against"] = "glsl (lavapipe)";
    }
    std::cout << j.dump(2) << "\n";
    return code;
  }
  for (const auto& d : frame.diagnostics)
    std::cerr << d.file << (d.pos.line ? ":" + std::to_string(d.pos.line) + ":1" : "") << ": "
              << (d.severity == Severity::Error ? "error" : "warning") << ": " << d.message << "\n";
  if (frame.rendered)
    std::cout << "wrote " << a.out << " (" << scene.width << "x" << scene.height << ", godot, " << parity.godot.engine_version
              << ", " << parity.godot.wall_ms << " ms with the engine boot)\n";
  if (a.compare) print_parity(parity.presets[0]);
  return code;
}

// `--target wgsl`: the frame the Vulkan renderer would draw, drawn from the WGSL by Chromium's
// WebGPU (lib/wgsl_render); with an edge pass, also its G-buffer and the edge outputs.
bool render_wgsl(const RenderArgs& a, const BuildResult& build, const render::Scene& scene,
                 const render::RenderOptions& options, wgsl_render::WebGpuFrame* frame, std::string* device,
                 render::RenderError* error, int* code) {
  godot_engine::EngineLocation engine;
  if (!locate_godot(a.engine_dir, &engine, code)) {
    *error = {render::RenderErrorKind::EnvironmentMissing, "the WebGPU harness is not installed (scripts/install-godot-check.sh)"};
    return false;
  }
  GodotWorkDir work(a.work_dir);
  if (!work.ok()) {
    *error = {render::RenderErrorKind::VulkanFailure, "cannot create a work folder for the WebGPU render"};
    return false;
  }
  std::string adapter;
  if (!wgsl_render::render_preset(engine, build, scene, options, work.path(), frame, &adapter, error)) return false;
  *device = "WebGPU (" + adapter + ")";
  return true;
}

int run_render(const RenderArgs& a, const GlobalOptions& global) {
  int code = kOk;
  render::Scene scene;
  std::string error;
  bool bad_file = false;
  if (!make_scene(a.scene, &scene, &error, &bad_file)) {
    std::cerr << (bad_file ? "" : "toonc: error: ") << error << "\n";
    return bad_file ? kBadPreset : kUsageError;
  }
  if (!a.scene.model.empty() && !use_model(a.scene.model, &scene.objects[0], &code, global.json)) return code;
  if (a.target == "godot") return run_render_godot(a, scene, global);
  BuildResult build;
  // A model is drawn with its own base texture as the base map, unless --preset-base-map.
  const render::SceneObject* textured_model =
      a.scene.model.empty() || a.scene.preset_base_map ? nullptr : &scene.objects[0];
  // An edge preset anti-aliases by supersampling (render/supersample.h): the whole frame drawn
  // `grid` times larger with the preset's pixel lengths scaled (compile_for_render), then
  // resolved; any other preset takes --aa as MSAA. 0: no square grid of --aa samples.
  const int grid = render::supersampling_factor(a.aa);
  if (!compile_for_render(a.preset, &build, &code, plan_for_render_scene(scene), false, textured_model,
                          std::max(grid, 1)))
    return code;
  render::RenderOptions options;
  options.samples = a.aa;
  options.shadow = a.shadow;
  render::RenderError rerr;
  compare::RenderCheck check;
  bool ok;
  const bool edge_pass = build.plan.pass(PassKind::Edges) != nullptr;
  const int supersampling = edge_pass ? grid : 1;
  if (supersampling == 0) {
    return refuse_edge_samples(a.aa);
  }
  if (!edge_pass && a.aa == 16) {
    std::cerr << "toonc: error: MSAA has 1, 2, 4 or 8 samples; --aa 16 (4x4 supersampling) is for edge presets\n";
    return kUsageError;
  }
  if (supersampling > 1 && std::max(scene.width, scene.height) * supersampling > render::kMaxSupersampledSide) {
    std::cerr << "toonc: error: --aa " << a.aa << " would draw the frame " << scene.width * supersampling << "x"
              << scene.height * supersampling << "; at most " << render::kMaxSupersampledSide
              << " per side: lower --size or --aa\n";
    return kUsageError;
  }
  if (supersampling > 1) {
    scene = render::supersampled_scene(scene, supersampling);
    options.samples = 1;
  }
  std::string toon_not_compared;  // an edge preset on a scene the toon reference cannot draw: why
  const Target target = parse_render_target(a.target);
  std::unique_ptr<render::Renderer> renderer;
  std::string device;
  wgsl_render::WebGpuFrame webgpu;
  if (a.target == "wgsl") {
    ok = render_wgsl(a, build, scene, options, &webgpu, &device, &rerr, &code);
    if (ok) {
      // The toon picture compared with the toon reference: under the edge pass, its G-buffer color.
      check.gpu.image = webgpu.has_edges ? webgpu.toon_image : webgpu.image;
      check.gpu.gpu_ms = check.gpu.total_ms = webgpu.gpu_ms;
    }
    if (ok && a.compare)
      ok = compare::check_output_against_reference(build.style, scene, options, compare::CompareOptions{},
                                                   a.probe_tolerance, &check, &rerr);
    if (!ok && edge_pass && rerr.kind == render::RenderErrorKind::Unsupported) {
      toon_not_compared = rerr.message;  // the edge pass is still compared, on any scene
      ok = true;
      rerr = {};
    }
  } else if (!(renderer = open_renderer(a.device, &code))) {
    return code;
  } else if (device = renderer->device_name(); a.compare) {
    ok = compare::check_against_reference(*renderer, build, target, scene, options, compare::CompareOptions{},
                                          a.probe_tolerance, &check, &rerr);
    if (!ok && edge_pass && rerr.kind == render::RenderErrorKind::Unsupported) {
      toon_not_compared = rerr.message;  // the edge pass is still compared, on any scene
      ok = true;
      rerr = {};
    }
  } else {
    render::RenderInput input;
    ok = render::make_render_input(build, target, &input, &error);
    if (!ok) rerr = {render::RenderErrorKind::BadInput, error};
    if (ok) ok = renderer->render(scene, input, options, &check.gpu, &rerr);
  }
  // A preset with an edge pass: the picture is the edge pass over the G-buffer, checked against
  // the CPU edge reference with --compare (compare/edges_check.h).
  compare::EdgesCheck edges;
  bool has_edges = ok && edge_pass;
  if (has_edges && a.target == "wgsl") {  // WebGPU drew the G-buffer and the edge pass itself
    edges.gbuffer = std::move(webgpu.gbuffer);
    edges.gpu = std::move(webgpu.edges);
    compare::compare_with_edge_reference(build.style.edges, scene, &edges);
    check.gpu.image = edges.gpu.image;
  } else if (has_edges && (ok = compare::check_edges(*renderer, build, target, scene, &edges, &rerr))) {
    check.gpu.image = edges.gpu.image;
    check.gpu.gpu_ms += edges.gpu.gpu_ms;
  }
  if (!ok) {
    std::cerr << "toonc: error: " << rerr.message << "\n";
    return render_error_exit_code(rerr);
  }
  // The reference of the picture written: with an edge pass, the reference lines over the toon
  // reference (the sphere scene) or over the G-buffer's color (any other scene).
  const std::vector<double> toon_reference = toon_not_compared.empty() ? check.reference.linear : std::vector<double>{};
  ImageRGBA8 reference_picture = !a.compare ? ImageRGBA8{}
                                 : has_edges ? edges.reference_image(build.style.edges, toon_reference)
                                             : check.reference.srgb;
  compare::ResolvedEdges resolved;  // with supersampling: the pictures at their own size
  if (has_edges && supersampling > 1) {
    resolved = compare::resolve_supersampled(edges, build.style.edges, toon_reference, supersampling);
    check.gpu.image = resolved.image;
    reference_picture = resolved.reference;
  }
  if (!write_png(a.out, check.gpu.image, &error)) {
    std::cerr << "toonc: error: " << error << "\n";
    return kInternalError;
  }
  if (a.compare && !a.diff.empty() &&
      !write_png(a.diff, compare::diff_image(check.gpu.image, reference_picture, {}), &error)) {
    std::cerr << "toonc: error: " << error << "\n";
    return kInternalError;
  }
  if (a.compare && !a.reference_out.empty() && !write_png(a.reference_out, reference_picture, &error)) {
    std::cerr << "toonc: error: " << error << "\n";
    return kInternalError;
  }
  const bool toon_pass = toon_not_compared.empty() ? check.pass() : true;
  const bool edges_pass = !has_edges || (edges.pass() && (supersampling == 1 || resolved.coverage.pass()));
  if (a.compare && (!toon_pass || !edges_pass)) code = kCompareFailed;
  if (global.json) {
    nlohmann::json j = {{"preset", a.preset},      {"target", a.target},          {"device", device},
                        {"output", a.out},         {"width", check.gpu.image.width}, {"height", check.gpu.image.height},
                        {"samples", a.aa},         {"gpu_ms", check.gpu.gpu_ms},  {"total_ms", check.gpu.total_ms},
                        {"exit_code", code}};
    if (!a.scene.model.empty())
      j["model"] = {{"file", a.scene.model}, {"triangles", scene.objects[0].model->indices.size() / 3}};
    if (a.compare) j["compare"] = toon_not_compared.empty() ? report_json(check)
                                                            : nlohmann::json{{"toon", "not compared: " + toon_not_compared}};
    if (supersampling > 1) j["supersampling"] = {{"grid", supersampling}, {"drawn_width", scene.width}, {"drawn_height", scene.height}};
    if (a.compare && has_edges)
      j["compare"]["edges"] = {{"pass", edges_pass},
                               {"line_pixels", edges.final.line_pixels},
                               {"unexplained", edges.detection.unexplained + edges.final.unexplained},
                               {"near_threshold", edges.detection.near_threshold + edges.final.near_threshold}};
    if (a.compare && has_edges && supersampling > 1)
      j["compare"]["edges"]["coverage"] = {{"pass", resolved.coverage.pass()},
                                           {"covered_pixels", resolved.coverage.covered},
                                           {"partial_pixels", resolved.coverage.partial},
                                           {"unexplained", resolved.coverage.unexplained},
                                           {"max_error", resolved.coverage.max_error}};
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "wrote " << a.out << " (" << check.gpu.image.width << "x" << check.gpu.image.height << ", "
              << a.target << ", " << device << ", " << check.gpu.gpu_ms << " ms";
    if (supersampling > 1)
      std::cout << ", edge lines anti-aliased: drawn " << scene.width << "x" << scene.height << ", " << supersampling
                << "x" << supersampling << " samples per pixel";
    std::cout << ")\n";
    if (a.compare && !toon_not_compared.empty())
      std::cout << "toon picture not compared: " << toon_not_compared << "\n";
    if (a.compare && toon_not_compared.empty()) {
      std::cout << "compare: " << check.report.summary() << "\n";
      for (auto& p : check.probes)
        std::cout << "probe " << p.probe.name << " (" << p.probe.x << "," << p.probe.y << "): error " << p.error
                  << (p.pass ? " ok" : " FAIL") << "\n";
      std::cout << (check.pass() ? "matches the CPU reference" : "does NOT match the CPU reference") << " ("
                << check.reference.ms << " ms reference)\n";
    }
    if (a.compare && has_edges)
      std::cout << "edges: " << edges.final.line_pixels << " line pixels, "
                << edges.detection.unexplained + edges.final.unexplained << " unexplained and "
                << edges.detection.near_threshold + edges.final.near_threshold << " near-threshold differences: "
                << (edges.pass() ? "matches" : "does NOT match") << " the CPU edge reference\n";
    if (a.compare && has_edges && supersampling > 1)
      std::cout << "edge coverage: " << resolved.coverage.covered << " pixels with ink, " << resolved.coverage.partial
                << " partly covered, max error " << resolved.coverage.max_error << ", "
                << resolved.coverage.unexplained << " unexplained: "
                << (resolved.coverage.pass() ? "matches" : "does NOT match") << " the resolved CPU edge reference\n";
  }
  return code;
}

CommandRegistrar render_command(40, [](CLI::App& app, const GlobalOptions& global) -> CommandRun {
  auto a = std::make_shared<RenderArgs>();
  auto* cmd = app.add_subcommand("render", "Render a preset's GLSL or HLSL with Vulkan (lavapipe), its WGSL with WebGPU (headless Chromium), or its Godot material in Godot 4.6, to a PNG");
  cmd->add_option("preset", a->preset, "Preset file (JSON)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", a->out, "Output PNG")->capture_default_str();
  cmd->add_option("--target", a->target, "Shader language to render")
      ->check(CLI::IsMember({"glsl", "hlsl", "wgsl", "godot"}))
      ->capture_default_str();
  cmd->add_option("--engine-dir", a->engine_dir, "--target godot / wgsl: the installed harness (see godot-check)");
  cmd->add_option("--work-dir", a->work_dir, "--target godot / wgsl: keep the resource pack (frame package) and the harness output here");
  cmd->add_option("--aa", a->aa, "Samples per pixel: MSAA (1, 2, 4, 8); an edge preset supersamples (4 = 2x2, 16 = 4x4)")
      ->check(CLI::IsMember({1, 2, 4, 8, 16}))
      ->capture_default_str();
  cmd->add_option("--shadow-pcf", a->shadow.pcf_radius,
                  "Cast shadows: percentage-closer filtering radius in shadow-map texels ((2r+1)^2 taps; 0 = hard)")
      ->check(CLI::Range(0, 3))
      ->capture_default_str();
  cmd->add_option("--shadow-map-size", a->shadow.map_size, "Cast shadows: light 0's depth map, texels per side")
      ->check(CLI::Range(16, 8192))
      ->capture_default_str();
  cmd->add_option("--shadow-bias", a->shadow.bias, "Cast shadows: depth bias in scene units along the light")
      ->check(CLI::Range(0.0, 10.0))
      ->capture_default_str();
  cmd->add_option("--device", a->device, "Use the Vulkan device whose name contains this text");
  cmd->add_flag("--compare", a->compare,
                "Compare against the CPU reference (the exact sphere; several spheres, cubes, planes without outlines at 1 "
                "sample; the mesh reference for one other mesh or --model; the edge pass on any scene); exit 6 on mismatch");
  cmd->add_option("--diff", a->diff, "With --compare: write a diff image here");
  cmd->add_option("--reference-out", a->reference_out, "With --compare: write the reference image here");
  cmd->add_option("--probe-tolerance", a->probe_tolerance, "With --compare: probe tolerance in 8-bit levels")
      ->capture_default_str();
  add_scene_options(cmd, a->scene);
  return [a, &global] { return run_render(*a, global); };
});

}  // namespace
}  // namespace toonc::cli
