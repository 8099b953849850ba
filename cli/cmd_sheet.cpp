// `toonc sheet PRESET... -o sheet.png`: a contact sheet, one labelled row per preset with its
// look on the sphere and on the cube standing on a floor (the cube shows the hard-edge outline
// gaps, and the floor its cast shadow: the spot blacks comic looks depend on) and on each
// --model, so a person
// can compare every look at once. With --godot-shots DIR each row also shows the HLSL render and
// Godot 4.6's render of the same preset (GLSL | HLSL | Godot | cube). With --target wgsl the cells
// are the WGSL drawn by Chromium's WebGPU (lib/wgsl_render, every cell in one browser boot).
// Nothing generated is committed; docs/rendering.md shows how to make one.
#include <algorithm>
#include <deque>
#include <filesystem>
#include <map>
#include <iostream>

#include "command_registry.h"
#include "exit_codes.h"
#include "godot_render_setup.h"
#include "image/compose.h"
#include "image/image.h"
#include "compare/edges_check.h"
#include "render/supersample.h"
#include "render/preset_input.h"
#include "render_setup.h"
#include "wgsl_render/webgpu_render.h"

namespace toonc::cli {
namespace {

struct SheetArgs {
  std::vector<std::string> presets;
  std::string out = "sheet.png";
  std::string target = "glsl";
  std::string device;
  int size = 160;
  int aa = 4;
  std::string godot_shots;  // `toonc godot-check --screenshot-dir` output: <dir>/<preset name>.png
  bool godot = false;       // render the Godot column in Godot 4.6 on the sheet's sphere scene
  std::string engine_dir;
  std::vector<std::string> models;  // --model: one more cell per model, after the cube
  bool preset_base_map = false;     // model cells keep the preset's base map, not the model's texture
};

// The Godot column: every preset's material on the sheet's own sphere scene, rendered by Godot
// 4.6 in one engine boot (lib/godot_render). Fills `frames` by preset name.
int render_godot_column(const SheetArgs& a, const render::Scene& sphere, std::map<std::string, ImageRGBA8>* frames) {
  int code = kOk;
  std::deque<BuildResult> builds;
  std::vector<godot_render::GodotRenderJob> jobs;
  for (const std::string& preset : a.presets) {
    builds.emplace_back();
    if (!compile_for_godot_render(preset, &builds.back(), &code)) return code;
    jobs.push_back(godot_render::parity_job(builds.back(), sphere, a.aa));
  }
  godot_engine::EngineLocation engine;
  if (!locate_godot(a.engine_dir, &engine, &code)) return code;
  GodotWorkDir work("");
  auto run = godot_render::render_in_godot(engine, jobs, {}, work.path());
  for (const auto& f : run.frames) {
    for (const auto& d : f.diagnostics) std::cerr << format_diagnostic(d) << "\n";
    if (!f.rendered) {
      std::cerr << "toonc: error: Godot rendered no frame for " << f.id << (run.error.empty() ? "" : ": " + run.error) << "\n";
      return run.environment_missing ? kEnvironmentMissing : kValidationFailed;
    }
    (*frames)[f.id.substr(0, f.id.rfind('.'))] = f.image;
  }
  if (run.frames.empty()) {
    std::cerr << "toonc: error: " << run.error << "\n";
    return run.environment_missing ? kEnvironmentMissing : kInternalError;
  }
  return kOk;
}

std::vector<render::Scene> sheet_scenes(int size);
constexpr int kEdgesCell = 3;  // after sheet_scenes' sphere, cube and plane

// The edge cell anti-aliases its lines by supersampling (render/supersample.h) with the largest
// square grid --aa holds: 2x2 for the default 4 samples, as the other cells' MSAA.
int edge_cell_grid(const SheetArgs& a) {
  return std::max(1, std::min(render::supersampling_factor_within(a.aa), render::kMaxSupersampledSide / a.size));
}

render::Scene edges_cell_scene(const SheetArgs& a) {
  return render::supersampled_scene(render::make_edges_scene(a.size), edge_cell_grid(a));
}

// --target wgsl: every preset's cells (sphere, cube, the plane when it hatches, and the edges
// scene through the edge pass when it has one) drawn by WebGPU in one browser boot, keyed by
// (preset, kEdgesCell or the scene index).
int render_wgsl_cells(const SheetArgs& a, std::map<std::pair<std::string, int>, ImageRGBA8>* cells) {
  int code = kOk;
  std::vector<wgsl_render::FramePackage> packages;
  std::vector<std::pair<std::string, int>> keys;
  auto scenes = sheet_scenes(a.size);
  render::RenderOptions options;
  options.samples = a.aa;
  for (const std::string& preset : a.presets) {
    BuildResult build;
    if (!compile_for_render(preset, &build, &code)) return code;
    auto add = [&](int key, const render::Scene& scene, const render::RenderOptions& opts, bool edge_pass) {
      packages.emplace_back();
      render::RenderError rerr;
      if (!wgsl_render::make_preset_frame_package(build, scene, opts, &packages.back(), &rerr, edge_pass)) {
        std::cerr << "toonc: error: " << preset << ": " << rerr.message << "\n";
        code = render_error_exit_code(rerr);
        return false;
      }
      keys.emplace_back(preset, key);
      return true;
    };
    for (int i = 0; i < 3; ++i) {
      if (i == 2 && !build.plan.has(Feature::Hatching)) continue;
      if (!add(i, scenes[i], options, false)) return code;
    }
    // The edge cell supersampled, as on Vulkan (edge_cell_grid): its own build with the pixel
    // lengths scaled, drawn at the grid's size and resolved below.
    if (build.plan.pass(PassKind::Edges)) {
      if (!compile_for_render(preset, &build, &code, {}, false, nullptr, edge_cell_grid(a))) return code;
      if (!add(kEdgesCell, edges_cell_scene(a), {}, true)) return code;
    }
  }
  godot_engine::EngineLocation engine;
  if (!locate_godot(a.engine_dir, &engine, &code)) return code;
  GodotWorkDir work("");
  wgsl_render::WebGpuRun run;
  render::RenderError rerr;
  if (!wgsl_render::render_frames(engine, packages, work.path(), wgsl_render::default_timeout_s(packages.size()), &run,
                                  &rerr)) {
    std::cerr << "toonc: error: " << rerr.message << "\n";
    return render_error_exit_code(rerr);
  }
  const render::Scene edges = edges_cell_scene(a);
  for (size_t i = 0; i < keys.size(); ++i) {
    (*cells)[keys[i]] = keys[i].second != kEdgesCell ? std::move(run.frames[i].image)
                        : render::resolved_srgb_image(run.frames[i].edges.final_rgba, edges.width, edges.height,
                                                      edge_cell_grid(a));
  }
  return kOk;
}

std::vector<render::Scene> sheet_scenes(int size) {
  render::Scene sphere = render::make_sphere_scene(size);
  sphere.objects[0].tess = 96;
  render::Scene cube = render::make_sphere_scene(size);
  cube.objects[0].mesh = render::MeshKind::Cube;
  cube.objects[0].tess = 2;
  cube.objects[0].rotate_y_degrees = 35;
  cube.camera.eye = {0, 1.8, 3.6};
  // The floor it stands on receives its cast shadow (light 0's depth pass, docs/rendering.md).
  render::SceneObject floor;
  floor.mesh = render::MeshKind::Plane;
  floor.tess = 2;
  floor.translate = {0, -render::mesh_size(render::MeshKind::Cube).size, 0};
  floor.scale = 3.0;
  floor.outline = false;
  cube.objects.push_back(floor);
  // Flat geometry, for the hatching layer (the study found hatching poor on flat faces): a
  // ground plane under a low light, seen from above.
  render::Scene plane = render::make_sphere_scene(size);
  plane.objects[0].mesh = render::MeshKind::Plane;
  plane.objects[0].tess = 2;
  plane.objects[0].outline = false;
  plane.camera.eye = {0, 2.6, 2.2};
  plane.lights[0].direction = {1.0, 0.35, 0.2};
  return {sphere, cube, plane};
}

// The sphere scene with each --model as its object, lit and framed like the sphere cell.
bool model_scenes(const SheetArgs& a, std::vector<render::Scene>* out, int* code) {
  for (const std::string& path : a.models) {
    render::Scene scene = render::make_sphere_scene(a.size);
    scene.camera.eye = {1.6, 1.2, 3.4};
    if (!use_model(path, &scene.objects[0], code)) return false;
    out->push_back(std::move(scene));
  }
  return true;
}

int run_sheet(const SheetArgs& a) {
  int code = kOk;
  const bool webgpu = a.target == "wgsl";
  if (webgpu && !a.models.empty()) {
    std::cerr << "toonc: error: sheet --target wgsl does not draw --model cells through WebGPU yet; drop one\n";
    return kUsageError;
  }
  std::vector<render::Scene> models;
  if (!model_scenes(a, &models, &code)) return code;
  std::map<std::pair<std::string, int>, ImageRGBA8> webgpu_cells;
  if (webgpu && (code = render_wgsl_cells(a, &webgpu_cells)) != kOk) return code;
  // Vulkan draws every cell, or with --target wgsl the other-language column only.
  std::unique_ptr<render::Renderer> renderer;
  if ((!webgpu || a.godot || !a.godot_shots.empty()) && !(renderer = open_renderer(a.device, &code))) return code;
  std::map<std::string, ImageRGBA8> godot_frames;
  if (a.godot && (code = render_godot_column(a, sheet_scenes(a.size)[0], &godot_frames)) != kOk) return code;
  const int label_h = 14;
  std::vector<ImageRGBA8> rows;
  for (const std::string& preset : a.presets) {
    BuildResult build;
    if (!compile_for_render(preset, &build, &code)) return code;
    render::RenderInput input;
    std::string error;
    if (!render::make_render_input(build, parse_render_target(a.target), &input, &error)) {
      std::cerr << "toonc: error: " << error << "\n";
      return kValidationFailed;
    }
    std::vector<ImageRGBA8> cells;
    auto scenes = sheet_scenes(a.size);
    auto draw_scene = [&](const render::Scene& scene, const render::RenderInput& in) {
      render::RenderOptions options;
      options.samples = a.aa;
      render::RenderOutput out;
      render::RenderError rerr;
      if (!renderer->render(scene, in, options, &out, &rerr)) {
        std::cerr << "toonc: error: " << preset << ": " << rerr.message << "\n";
        code = render_error_exit_code(rerr);
        return false;
      }
      cells.push_back(out.image);
      return true;
    };
    // Scene `i` of the sheet: from WebGPU (--target wgsl, not for the other-language column), else Vulkan.
    auto draw = [&](int i, const render::RenderInput& in, bool other_language = false) {
      if (webgpu && !other_language) {
        cells.push_back(webgpu_cells.at({preset, i}));
        return true;
      }
      return draw_scene(scenes[i], in);
    };
    if (!draw(0, input)) return code;
    if (a.godot || !a.godot_shots.empty()) {
      // Beside the GLSL sphere: the HLSL one, then Godot's own render of the .gdshader (beside
      // the WebGPU sphere: the GLSL one on Vulkan).
      Target other = webgpu || parse_render_target(a.target) == Target::Hlsl ? Target::Glsl : Target::Hlsl;
      render::RenderInput other_input;
      if (!render::make_render_input(build, other, &other_input, &error)) {
        std::cerr << "toonc: error: " << error << "\n";
        return kValidationFailed;
      }
      if (!draw(0, other_input, true)) return code;
      if (a.godot) {
        cells.push_back(godot_frames[build.style.name]);
      } else {
      ImageRGBA8 shot;
      std::string shot_path = (std::filesystem::path(a.godot_shots) / (build.style.name + ".png")).string();
      if (!read_png(shot_path, &shot, &error)) {
        std::cerr << "toonc: error: no Godot screenshot for " << build.style.name << " (" << error
                  << "); make them with `toonc godot-check --screenshot-dir " << a.godot_shots << "`\n";
        return kUsageError;
      }
      cells.push_back(resize_box(shot, a.size, a.size));
      }
    }
    if (!draw(1, input)) return code;
    // Each model in its own colors: its base texture as the base map (compile_for_render).
    for (const render::Scene& model : models) {
      const render::SceneObject& object = model.objects[0];
      if (a.preset_base_map || !object.model_base_texture) {
        if (!draw_scene(model, input)) return code;
        continue;
      }
      BuildResult textured;
      render::RenderInput textured_input;
      if (!compile_for_render(preset, &textured, &code, {}, false, &object)) return code;
      if (!render::make_render_input(textured, parse_render_target(a.target), &textured_input, &error)) {
        std::cerr << "toonc: error: " << error << "\n";
        return kValidationFailed;
      }
      if (!draw_scene(model, textured_input)) return code;
    }
    if (build.plan.pass(PassKind::Edges) && webgpu) {
      cells.push_back(webgpu_cells.at({preset, kEdgesCell}));
    } else if (build.plan.pass(PassKind::Edges)) {
      // A preset with edge lines gets one more cell: the edges scene through the edge pass,
      // supersampled (its own build with the pixel lengths scaled).
      BuildResult supersampled;
      if (!compile_for_render(preset, &supersampled, &code, {}, false, nullptr, edge_cell_grid(a))) return code;
      compare::EdgesCheck edges;
      render::RenderError rerr;
      const render::Scene scene = edges_cell_scene(a);
      if (!compare::check_edges(*renderer, supersampled, parse_render_target(a.target), scene, &edges, &rerr)) {
        std::cerr << "toonc: error: " << preset << ": " << rerr.message << "\n";
        return render_error_exit_code(rerr);
      }
      cells.push_back(render::resolved_srgb_image(edges.gpu.final_rgba, scene.width, scene.height, edge_cell_grid(a)));
    }
    if (build.plan.has(Feature::Hatching) && !draw(2, input)) return code;
    const uint8_t bg[4] = {32, 32, 36, 255}, ink[4] = {235, 235, 235, 255};
    ImageRGBA8 row = tile_images(cells, int(cells.size()), 1, 2, bg);
    ImageRGBA8 labelled(row.width, row.height + label_h);
    for (size_t i = 0; i < labelled.pixels.size(); i += 4) std::copy(bg, bg + 4, &labelled.pixels[i]);
    for (int y = 0; y < row.height; ++y) std::copy(row.at(0, y), row.at(0, y) + row.width * 4, labelled.at(0, y + label_h));
    draw_text(&labelled, 4, 4, build.style.name, ink, 1);
    rows.push_back(std::move(labelled));
    std::cerr << "sheet: " << build.style.name << "\n";
  }
  const uint8_t bg[4] = {32, 32, 36, 255};
  ImageRGBA8 sheet = tile_images(rows, rows.size() > 3 ? 2 : 1, 1, 4, bg);
  std::string error;
  if (!write_png(a.out, sheet, &error)) {
    std::cerr << "toonc: error: " << error << "\n";
    return kInternalError;
  }
  std::cout << "wrote " << a.out << " (" << rows.size() << " presets, " << sheet.width << "x" << sheet.height << ")\n";
  return kOk;
}

CommandRegistrar sheet_command(60, [](CLI::App& app, const GlobalOptions&) -> CommandRun {
  auto a = std::make_shared<SheetArgs>();
  auto* cmd = app.add_subcommand("sheet", "Render every given preset on a sphere and a cube into one labelled PNG");
  cmd->add_option("presets", a->presets, "Preset files (JSON)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", a->out, "Output PNG")->capture_default_str();
  cmd->add_option("--target", a->target, "Shader language")->check(CLI::IsMember({"glsl", "hlsl", "wgsl"}))->capture_default_str();
  cmd->add_option("--device", a->device, "Use the Vulkan device whose name contains this text");
  cmd->add_option("--size", a->size, "Cell size in pixels")->check(CLI::Range(16, 1024))->capture_default_str();
  cmd->add_option("--aa", a->aa, "MSAA samples")->check(CLI::IsMember({1, 2, 4, 8}))->capture_default_str();
  cmd->add_option("--godot-shots", a->godot_shots,
                  "Also show the other shader language and Godot's own render (from godot-check --screenshot-dir)")
      ->check(CLI::ExistingDirectory);
  cmd->add_flag("--godot", a->godot,
                "Also show the other shader language and the preset's Godot material rendered by Godot 4.6 on the "
                "same sphere scene (one engine boot; see docs/godot.md)");
  cmd->add_option("--engine-dir", a->engine_dir, "With --godot or --target wgsl: the installed harness");
  cmd->add_option("--model", a->models,
                  "Also show every preset on this model file (repeatable; fitted into the unit sphere, docs/models.md)")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--preset-base-map", a->preset_base_map,
                "Model cells keep each preset's own base map (or none) instead of the model's base texture");
  return [a] { return run_sheet(*a); };
});

}  // namespace
}  // namespace toonc::cli
