// Godot parity (lib/godot_render): toonc's own resource pack, booted in the real Godot 4.6 engine
// (Compatibility renderer, the web export in headless Chromium), renders every bundled preset's
// emitted material on the lavapipe sphere scene, and the frame Godot reads back is compared with
// the lavapipe GLSL render by toonc's rule (compare.h) and the CPU reference's probes. The pack
// writer and the output parser need no browser; the engine test needs the harness installed
// (scripts/install-godot-check.sh) and fails, not skips, without it. ONE engine boot runs every
// preset plus two materials that must fail: a toon shader that multiplies by ALBEDO twice, and a
// .tres whose ext_resource path is broken; and the edge lines (edges_quad.tscn) against the
// lavapipe edge pass fed the screen and depth textures Godot's edge shader reads
// (godot_render/godot_edges.h), with an edge shader that must fail.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <deque>
#include <set>
#include <unistd.h>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "godot_engine/godot_engine.h"
#include "compare/edges_check.h"
#include "godot_render/godot_edges.h"
#include "godot_render/godot_parity.h"
#include "godot_render/godot_project.h"
#include "godot_render/godot_render.h"
#include "godot_render/pck_writer.h"
#include "image/image.h"
#include "pipeline/pipeline.h"
#include "render/renderer.h"
#include "test_support.h"

namespace toonc {
namespace {
namespace fs = std::filesystem;
namespace gr = toonc::godot_render;
using nlohmann::json;

std::string hex(const std::array<uint8_t, 16>& d) {
  std::string s;
  char b[3];
  for (auto v : d) {
    std::snprintf(b, sizeof b, "%02x", v);
    s += b;
  }
  return s;
}

uint32_t u32(const std::string& s, size_t at) {
  return uint32_t(uint8_t(s[at])) | uint32_t(uint8_t(s[at + 1])) << 8 | uint32_t(uint8_t(s[at + 2])) << 16 |
         uint32_t(uint8_t(s[at + 3])) << 24;
}
uint64_t u64(const std::string& s, size_t at) { return u32(s, at) | uint64_t(u32(s, at + 4)) << 32; }

TEST(GodotPack, Md5MatchesRfc1321) {
  EXPECT_EQ(hex(gr::md5("")), "d41d8cd98f00b204e9800998ecf8427e");
  EXPECT_EQ(hex(gr::md5("abc")), "900150983cd24fb0d6963f7d28e17f72");
  EXPECT_EQ(hex(gr::md5(std::string(1000, 'a'))), "cabe45dcc9ae5b66ba86600cca6b8ba8");
}

// The layout Godot 4.6's PackedSourcePCK reads: header, files from the file base, directory last.
TEST(GodotPack, HeaderFilesAndDirectoryAreWhereGodotReadsThem) {
  std::string pck = gr::write_pck({{"project.godot", "config_version=5\n"}, {"a/b.tres", "xyz"}});
  EXPECT_EQ(pck.substr(0, 4), "GDPC");
  EXPECT_EQ(u32(pck, 4), 3u);   // pack format version
  EXPECT_EQ(u32(pck, 8), 4u);   // engine 4.6.0
  EXPECT_EQ(u32(pck, 12), 6u);
  EXPECT_EQ(u32(pck, 16), 0u);
  EXPECT_EQ(u32(pck, 20), 2u);  // PACK_REL_FILEBASE
  const uint64_t base = u64(pck, 24), dir = u64(pck, 32);
  EXPECT_EQ(base, 0x70u);
  EXPECT_EQ(pck.substr(base, 17), "config_version=5\n");
  ASSERT_LT(dir, pck.size());
  EXPECT_EQ(u32(pck, dir), 2u);
  size_t at = dir + 4;
  EXPECT_EQ(u32(pck, at), 16u);  // "project.godot" padded to 16
  EXPECT_EQ(pck.substr(at + 4, 13), "project.godot");
  at += 4 + 16;
  EXPECT_EQ(u64(pck, at), 0u);
  EXPECT_EQ(u64(pck, at + 8), 17u);
  at += 16 + 16 + 4;
  EXPECT_EQ(pck.substr(at + 4, 8), "a/b.tres");
  EXPECT_EQ(pck.substr(base + u64(pck, at + 4 + 8), 3), "xyz");
  EXPECT_EQ(pck.size(), at + 4 + 8 + 16 + 16 + 4);
  // Deterministic.
  EXPECT_EQ(pck, gr::write_pck({{"project.godot", "config_version=5\n"}, {"a/b.tres", "xyz"}}));
}

TEST(GodotPack, ProjectHoldsThePresetFilesTheSceneAndTheRunner) {
  BuildOptions o;
  o.targets = {Target::Godot};
  BuildResult r = compile_preset_file(test::source_path("style_presets/anime_cel.json"), o);
  ASSERT_TRUE(r.preset_ok && r.shaders_ok) << r.diagnostics.format();
  std::vector<gr::PackFile> files;
  std::string error;
  ASSERT_TRUE(gr::make_godot_project({gr::parity_job(r, render::make_sphere_scene(64), 4)}, {}, &files, &error)) << error;
  std::map<std::string, std::string> by_path;
  for (const auto& f : files) by_path[f.path] = f.data;
  EXPECT_NE(by_path["project.godot"].find("rendering_method=\"gl_compatibility\""), std::string::npos);
  EXPECT_NE(by_path["project.godot"].find("run/main_scene=\"res://toonc/main.tscn\""), std::string::npos);
  EXPECT_TRUE(by_path.count("anime_cel/godot/toon_material.tres"));
  EXPECT_TRUE(by_path.count("anime_cel/godot/toon.gdshader"));
  EXPECT_TRUE(by_path.count("toonc/runner.gd"));
  json jobs = json::parse(by_path["toonc/jobs.json"]);
  ASSERT_EQ(jobs.size(), 1u);
  EXPECT_EQ(jobs[0]["material"], "res://anime_cel/godot/toon_material.tres");
  EXPECT_EQ(jobs[0]["msaa"], 4);
  EXPECT_EQ(jobs[0]["width"], 64);
  EXPECT_EQ(jobs[0]["camera"]["fov"], 40.0);
  // The mesh is toonc's own: as many vertices and indices as render::make_mesh gives.
  render::Mesh mesh = render::make_mesh(render::MeshKind::UvSphere, 64);
  EXPECT_EQ(jobs[0]["objects"][0]["vertex_count"], mesh.vertices.size());
  EXPECT_EQ(by_path[jobs[0]["objects"][0]["mesh"].get<std::string>().substr(6)].size(),
            mesh.vertices.size() * 64 + mesh.indices.size() * 4);
  // A point light cannot be mirrored (Godot's omni falloff differs): refused with the reason.
  render::Scene lit = render::make_sphere_scene(64);
  lit.lights[0].directional = false;
  EXPECT_FALSE(gr::make_godot_project({gr::parity_job(r, lit, 1)}, {}, &files, &error));
  EXPECT_NE(error.find("omni"), std::string::npos) << error;
}

// What godot-render printed for a job whose material did not load (recorded from Godot 4.6).
TEST(GodotRenderParser, GodotsLoadErrorIsMappedToTheFileItNames) {
  BuildResult b;
  b.style.name = "bad";
  gr::GodotRenderJob job;
  job.id = "bad.sphere";
  job.build = &b;
  json log = json::array({
      {{"kind", "print"}, {"text", "Godot Engine v4.6.stable.official.89cea1439 - https://godotengine.org"}},
      {{"kind", "print"}, {"text", "TOONC-BEGIN bad.sphere"}},
      {{"kind", "printerr"}, {"text", "ERROR: res://bad/godot/toon_material.tres:3 - Parse Error: Can't open file."}},
      {{"kind", "printerr"}, {"text", "   at: _parse_ext_resource (scene/resources/resource_format_text.cpp:163)"}},
      {{"kind", "printerr"}, {"text", "ERROR: Failed loading resource: res://bad/godot/toon_material.tres."}},
      {{"kind", "print"}, {"text", "TOONC-LOAD-FAILED bad.sphere res://bad/godot/toon_material.tres"}},
      {{"kind", "print"}, {"text", "TOONC-END bad.sphere"}},
      {{"kind", "print"}, {"text", "TOONC-DONE"}},
  });
  gr::GodotRenderRun run = gr::parse_render_output(json{{"log", log}, {"webgl", "ANGLE"}}.dump(), {job});
  EXPECT_TRUE(run.booted);
  ASSERT_EQ(run.frames.size(), 1u);
  EXPECT_FALSE(run.frames[0].rendered);
  ASSERT_GE(run.frames[0].diagnostics.size(), 1u);
  EXPECT_EQ(format_diagnostic(run.frames[0].diagnostics[0]),
            "bad/godot/toon_material.tres:3:1: error: res://bad/godot/toon_material.tres:3 - Parse Error: Can't open file.");
}

TEST(GodotRenderParser, AFrameIsDecodedRowsTopFirst) {
  BuildResult b;
  b.style.name = "p";
  gr::GodotRenderJob job;
  job.id = "p.sphere";
  job.build = &b;
  // 1x2: a red pixel over a blue one, base64 of the 8 bytes.
  json log = json::array({{{"kind", "print"}, {"text", "TOONC-BEGIN p.sphere"}},
                          {{"kind", "print"}, {"text", "TOONC-FRAME p.sphere 1 2 /wAA/wAA//8="}},
                          {{"kind", "print"}, {"text", "TOONC-END p.sphere"}},
                          {{"kind", "print"}, {"text", "TOONC-DONE"}}});
  gr::GodotRenderRun run = gr::parse_render_output(json{{"log", log}}.dump(), {job});
  ASSERT_TRUE(run.frames[0].rendered);
  EXPECT_EQ(run.frames[0].image.at(0, 0)[0], 255);
  EXPECT_EQ(run.frames[0].image.at(0, 1)[2], 255);
}

BuildResult build_for_godot(const std::string& preset) {
  BuildOptions o;
  o.targets = {Target::Glsl, Target::Hlsl, Target::Godot};
  return compile_preset_file(preset, o);
}

EmittedFile* godot_file(BuildResult& r, const std::string& path) {
  for (auto& f : r.files)
    if (f.language == Target::Godot && f.path == path) return &f;
  return nullptr;
}

TEST(GodotParity, BundledPresetsInGodotOnTheLavapipeSceneAgainstGlsl) {
  std::vector<std::string> dirs = {(fs::path(TOONC_CLI_PATH).parent_path() / "godot-check").string()};
  for (const auto& d : godot_engine::harness_search_dirs("")) dirs.push_back(d);
  godot_engine::EngineLocation engine;
  std::string missing;
  ASSERT_TRUE(godot_engine::locate_engine(dirs, &engine, &missing))
      << missing << "\nthe Godot check is not installed: run `bash scripts/install-godot-check.sh`";
  render::RenderError rerr;
  auto renderer = render::Renderer::create("", &rerr);
  ASSERT_TRUE(renderer) << rerr.message;

  std::deque<BuildResult> builds;
  for (const auto& p : test::bundled_presets()) {
    builds.push_back(build_for_godot(p));
    ASSERT_TRUE(builds.back().preset_ok && builds.back().shaders_ok) << p << "\n" << builds.back().diagnostics.format();
  }
  const size_t bundled = builds.size();
  // Must fail the comparison: the toon shader multiplies by ALBEDO a second time in light().
  builds.push_back(build_for_godot(test::source_path("style_presets/anime_cel.json")));
  BuildResult& twice = builds.back();
  twice.style.name = "albedo_twice";
  EmittedFile* toon = godot_file(twice, "godot/toon.gdshader");
  ASSERT_NE(toon, nullptr);
  size_t at = toon->text.find("\tDIFFUSE_LIGHT += diffuse;");
  ASSERT_NE(at, std::string::npos);
  toon->text.replace(at, 26, "\tDIFFUSE_LIGHT += diffuse * ALBEDO;");
  // Must fail to load, with Godot's error at the .tres: an ext_resource path that does not exist.
  builds.push_back(build_for_godot(test::source_path("style_presets/study_step.json")));
  BuildResult& broken = builds.back();
  broken.style.name = "broken_tres";
  EmittedFile* tres = godot_file(broken, "godot/toon_material.tres");
  ASSERT_NE(tres, nullptr);
  at = tres->text.find("path=\"toon.gdshader\"");
  ASSERT_NE(at, std::string::npos);
  tres->text.replace(at, 20, "path=\"no_such_toon.gdshader\"");

  std::string error;
  std::vector<const BuildResult*> all;
  for (const auto& b : builds) all.push_back(&b);
  std::string work = (fs::temp_directory_path() / ("toonc-godot-parity-" + std::to_string(::getpid()))).string();
  fs::create_directories(work);
  gr::ParityOptions options;
  options.work_dir = work;
  // The example project (examples/godot/), packed and booted the same way: its main.tscn as it
  // is, with a freshly built anime_cel material where its ext_resource looks for it.
  const BuildResult* anime = nullptr;
  for (const auto& b : builds)
    if (b.style.name == "anime_cel" && !anime) anime = &b;
  ASSERT_NE(anime, nullptr);
  for (const auto& f : anime->files) {
    if (f.language == Target::Godot)
      options.project.replacements.push_back({"materials/anime_cel/" + f.path, f.text});
  }
  options.project.replacements.push_back({"main.tscn", test::read_text(test::source_path("examples/godot/main.tscn"))});
  gr::GodotRenderJob example;
  example.id = "example.main";
  example.instance = "res://main.tscn";
  example.scene.width = 160;
  example.scene.height = 90;
  options.extra_jobs.push_back(example);
  // The edge lines: edges_quad.tscn on the edges scene (the Compatibility variant where the
  // emitted shader reads the normal buffer), the same scene without it and the two probes of
  // what the quad reads, per edge preset and for the golden edges_all; and one edge shader that
  // must fail: study_edges' variant that forgets Compatibility's depth range (NDC z = 2 d - 1).
  std::deque<BuildResult> variants, edge_extras;
  std::vector<gr::EdgesOverlay> overlays;
  const render::Scene edges_scene = render::make_edges_scene(128);
  std::vector<const BuildResult*> edge_presets;
  for (size_t i = 0; i < bundled; ++i)
    if (builds[i].plan.pass(PassKind::Edges)) edge_presets.push_back(&builds[i]);
  for (const auto* b : edge_presets)
    if (b->style.name == "study_edges") edge_extras.push_back(*b);
  ASSERT_EQ(edge_extras.size(), 1u);
  edge_extras.back().style.name = "wrong_depth_edges";
  // And the golden input with every source: its variant has the color source (weight 0.5), 3 px
  // lines at opacity 0.9, so partly covering lines (blended in linear light by the shader).
  edge_extras.push_back(build_for_godot(test::source_path("tests/golden/inputs/edges_all.json")));
  ASSERT_TRUE(edge_extras.back().shaders_ok) << edge_extras.back().diagnostics.format();
  edge_presets.push_back(&edge_extras.back());
  edge_presets.push_back(&edge_extras.front());
  for (const auto* b : edge_presets) {
    gr::EdgesOverlay o;
    ASSERT_TRUE(gr::edges_overlay_job(*b, edges_scene, &variants, &options.project, &o, &error)) << error;
    overlays.push_back(o);
    for (const auto& job : o.jobs()) options.extra_jobs.push_back(job);
  }
  std::string& wrong_shader = options.project.replacements.back().second;
  ASSERT_EQ(options.project.replacements.back().first, "wrong_depth_edges/godot/edges.gdshader");
  const std::string unpack = "return depth * 2.0 - 1.0;";
  at = wrong_shader.find(unpack);
  ASSERT_NE(at, std::string::npos);
  wrong_shader.replace(at, unpack.size(), "return depth;");
  ASSERT_GE(overlays.size(), 1u);
  // Anti-aliased lines, 2 x 2 samples per pixel: edges_all (3 px, partly covering, two sources)
  // scaled for it and drawn twice as large, resolved on the CPU and by edges_resolve.gdshader in
  // Godot; and Godot's own scaling_3d_scale 2 at the picture's size, measured. (study_edges' 1 px
  // lines: GodotRenderCli below, through `toonc render`.)
  {
    gr::EdgesOverlay o;
    ASSERT_TRUE(gr::supersampled_edges_overlay_job(edge_extras.back(), edges_scene, 2, &variants, &options.project,
                                                   &o, &error))
        << error;
    overlays.push_back(o);
    for (const auto& job : o.jobs()) options.extra_jobs.push_back(job);
  }
  gr::ParityRun run;
  bool env_missing = false;
  ASSERT_TRUE(gr::check_godot_parity(*renderer, all, render::make_sphere_scene(128), engine, options, &run, &error,
                                     &env_missing))
      << error;
  EXPECT_TRUE(run.godot.booted) << run.godot.error;
  EXPECT_NE(run.godot.renderer.find("Compatibility"), std::string::npos) << run.godot.renderer;
  ASSERT_EQ(run.presets.size(), builds.size());
  // Measured (docs/godot.md, "Tolerance and results"): every bundled preset matches the GLSL
  // render under toonc's rule and the probes.
  const std::set<std::string> matching = {"anime_cel", "comic_ink",   "flat_minimal", "painted_cel", "pastel_soft",
                                          "study",     "study_edges", "study_hatch",  "study_step"};
  size_t matched = 0;
  for (size_t i = 0; i < bundled; ++i) {
    const auto& p = run.presets[i];
    std::string why;
    for (const auto& d : p.godot.diagnostics) why += format_diagnostic(d) + "\n";
    EXPECT_TRUE(p.godot.rendered) << p.build->style.name << "\n" << why;
    EXPECT_FALSE(p.godot.has_errors()) << p.build->style.name << "\n" << why;
    if (matching.count(p.build->style.name)) {
      ++matched;
      EXPECT_TRUE(p.pass()) << p.build->style.name << ": " << p.report.summary() << "\n" << why;
      for (const auto& r : p.probes) EXPECT_TRUE(r.pass) << p.build->style.name << " probe " << r.probe.name << " " << r.error;
    }
    double worst_probe = 0;
    for (const auto& r : p.probes) worst_probe = std::max(worst_probe, r.error);
    std::printf("[ godot    ] %-12s %s; worst probe %.1f%s\n", p.build->style.name.c_str(), p.report.summary().c_str(),
                worst_probe, p.pass() ? "" : " (known divergence, see docs/godot.md)");
    std::string ignored;
    if (p.godot.rendered) write_png(work + "/" + p.godot.id + ".godot.png", p.godot.image, &ignored);
    write_png(work + "/" + p.godot.id + ".glsl.png", p.glsl, &ignored);
  }
  EXPECT_EQ(matched, matching.size());
  const auto& wrong = run.presets[bundled];
  EXPECT_TRUE(wrong.godot.rendered);
  EXPECT_FALSE(wrong.pass()) << "ALBEDO twice was not caught: " << wrong.report.summary();
  std::printf("[ godot    ] albedo_twice %s\n", wrong.report.summary().c_str());
  const auto& bad = run.presets[bundled + 1];
  EXPECT_TRUE(bad.godot.has_errors());
  EXPECT_FALSE(bad.pass());
  bool at_tres = false;
  std::string said;
  for (const auto& d : bad.godot.diagnostics) {
    said += format_diagnostic(d) + "\n";
    // Godot names the missing file; toonc points at the ext_resource line that asks for it (3).
    if (d.file == "broken_tres/godot/toon_material.tres" && d.pos.line == 3 && d.severity == Severity::Error)
      at_tres = true;
  }
  EXPECT_TRUE(at_tres) << said;
  EXPECT_NE(said.find("no_such_toon.gdshader"), std::string::npos) << said;
  std::printf("[ godot    ] broken_tres:\n%s", said.c_str());
  size_t overlay_frames = 0;
  for (const auto& o : overlays) overlay_frames += o.jobs().size();
  ASSERT_EQ(run.godot.frames.size(), builds.size() + 1 + overlay_frames);
  const gr::GodotFrame& ex = run.godot.frames[builds.size()];
  size_t first_frame = builds.size() + 1;
  for (size_t k = 0; k < overlays.size(); ++k) {
    const gr::GodotFrame* frames = &run.godot.frames[first_frame];
    const size_t frame_count = overlays[k].jobs().size();
    first_frame += frame_count;
    const gr::GodotFrame &lines = frames[0], &plain = frames[1];
    std::string lines_said;
    for (size_t f = 0; f < frame_count; ++f)
      for (const auto& d : frames[f].diagnostics) lines_said += format_diagnostic(d) + "\n";
    gr::EdgesParity parity;
    ASSERT_TRUE(gr::compare_edges_with_lavapipe(*renderer, overlays[k], frames, &parity, &error))
        << error << "\n" << lines_said;
    // Against the lavapipe edge pass of the same (variant) shaders fed Godot's screen and depth
    // textures, its lines over Godot's frame: toonc's rule, no widening (docs/godot.md).
    compare::CompareReport drawn = compare::compare_images(lines.image, plain.image, {});
    const bool must_fail = overlays[k].job.build->style.name == "wrong_depth_edges";
    if (must_fail) {
      EXPECT_FALSE(parity.report.pass) << lines.id << ": the wrong depth range was not caught";
    } else {
      // The quad drew lines: a share of the pixels changed against the same scene without it.
      EXPECT_GT(drawn.fraction_over, 0.01) << lines.id << ": the edge quad drew nothing";
      EXPECT_TRUE(parity.pass()) << lines.id << ": " << parity.report.summary() << "\n" << lines_said;
    }
    const double pixels = double(plain.image.width) * plain.image.height;
    std::printf("[ godot    ] %s%s: lines change %.1f%% of the pixels; vs lavapipe edge pass on Godot's inputs: %s; "
                "lavapipe mask vs CPU reference %s; screen probe vs frame: %s; Godot's depth vs lavapipe's "
                "differs at %.1f%%, lavapipe's mask on its own G-buffer at %.1f%% of the pixels\n",
                lines.id.c_str(), overlays[k].variant ? " (Compatibility variant)" : "", drawn.fraction_over * 100,
                parity.report.summary().c_str(), parity.lavapipe.pass() ? "agrees" : "DIFFERS",
                parity.screen.summary().c_str(), 100 * parity.depth_differs / pixels,
                100 * parity.mask_differs / pixels);
    if (parity.factor > 1) {
      // Resolved to the picture's pixels: Godot's lines against the lavapipe pass's, by toonc's
      // rule; the lavapipe pass's line coverage against the CPU detector's (CoverageAgreement).
      EXPECT_TRUE(parity.resolved.pass) << lines.id << " resolved: " << parity.resolved.summary();
      EXPECT_TRUE(parity.coverage.pass()) << lines.id << ": " << parity.coverage.unexplained
                                          << " pixels' coverage unexplained";
      EXPECT_GT(parity.coverage.partial, 0) << lines.id << ": no partly covered pixel, nothing anti-aliased";
      std::printf("[ godot    ] %s resolved %dx%d: vs lavapipe %s; coverage vs CPU detector: %d partial pixels, "
                  "max error %.4f, %d unexplained\n",
                  lines.id.c_str(), parity.factor, parity.factor, parity.resolved.summary().c_str(),
                  parity.coverage.partial, parity.coverage.max_error, parity.coverage.unexplained);
      // In Godot itself, through the emitted edges_resolve.gdshader: the CPU resolve of its own
      // supersampled frame, by toonc's rule.
      EXPECT_TRUE(parity.in_godot.pass) << lines.id << " edges_resolve.gdshader: " << parity.in_godot.summary();
      std::printf("[ godot    ] %s through edges_resolve.gdshader vs the CPU resolve of Godot's %dx frame: %s\n",
                  lines.id.c_str(), parity.factor, parity.in_godot.summary().c_str());
      // Viewport.scaling_3d_scale 2, as measured (docs/godot.md): Compatibility's bilinear filter
      // averages the encoded bytes (3 levels from that resolve on edges_all, 7 on study_edges:
      // its scaled frame also encodes the darkest values lower), not linear light (tens of levels
      // off at partly covered line pixels).
      ASSERT_TRUE(parity.has_scaling_3d);
      EXPECT_LE(parity.scaling_3d_max_vs_encoded, 8) << lines.id;
      EXPECT_GT(parity.scaling_3d_max_vs_linear, parity.scaling_3d_max_vs_encoded) << lines.id;
      std::printf("[ godot    ] %s scaling_3d_scale 2 vs the CPU resolve of Godot's 2x frame: %s; largest "
                  "difference %d levels to a linear-light resolve, %d to an encoded-bytes one\n",
                  lines.id.c_str(), parity.scaling_3d.summary().c_str(), parity.scaling_3d_max_vs_linear,
                  parity.scaling_3d_max_vs_encoded);
    }
    std::string ignored;
    if (parity.factor > 1) {
      write_png(work + "/" + lines.id + ".godot_resolved.png", parity.godot_resolved, &ignored);
      write_png(work + "/" + lines.id + ".expected_resolved.png", parity.expected_resolved, &ignored);
      write_png(work + "/" + lines.id + ".resolved_in_godot.png", parity.resolved_in_godot, &ignored);
      write_png(work + "/" + lines.id + ".scaling_3d.png", frames[gr::EdgesOverlay::kScaling3dJob].image, &ignored);
    }
    write_png(work + "/" + lines.id + ".godot.png", lines.image, &ignored);
    write_png(work + "/" + lines.id + ".expected.png", parity.expected, &ignored);
    write_png(work + "/" + lines.id + ".screen.png", frames[2].image, &ignored);
    write_png(work + "/" + lines.id + ".depth.png", frames[3].image, &ignored);
    write_png(work + "/" + lines.id + ".plain.png", plain.image, &ignored);
  }
  std::string ex_said;
  for (const auto& d : ex.diagnostics) ex_said += format_diagnostic(d) + "\n";
  EXPECT_TRUE(ex.rendered) << ex_said;
  EXPECT_FALSE(ex.has_errors()) << ex_said;
  // The scene shows: the toon sphere and cube differ from the background color somewhere.
  if (ex.rendered) {
    const uint8_t* corner = ex.image.at(0, 0);
    int differing = 0;
    for (int y = 0; y < ex.image.height; ++y)
      for (int x = 0; x < ex.image.width; ++x)
        if (std::abs(ex.image.at(x, y)[0] - corner[0]) + std::abs(ex.image.at(x, y)[2] - corner[2]) > 30) ++differing;
    EXPECT_GT(differing, ex.image.width * ex.image.height / 20) << "examples/godot/main.tscn rendered nearly empty";
    write_png(work + "/example.main.png", ex.image, &said);
  }
  std::printf("[ godot    ] %s, %s; %zu jobs in %.1f s (one boot, startup %.1f s), pack %zu bytes\n",
              run.godot.engine_version.c_str(), run.godot.webgl.c_str(), builds.size(), run.godot.wall_ms / 1000.0,
              run.godot.startup_ms / 1000.0, run.godot.pack_bytes);
  // TOONC_GODOT_KEEP=1 keeps the pack, the harness output and every frame (as PNG) for a look.
  if (std::getenv("TOONC_GODOT_KEEP")) std::printf("[ godot    ] kept %s\n", work.c_str());
  else fs::remove_all(work);
}

// `toonc render --target godot` on an edge preset: Godot draws its lines (edges_quad.tscn), at
// --aa 4 on a 2x2 supersampled view shown through edges_resolve.gdshader, and --compare holds
// them to the lavapipe edge pass on Godot's own inputs and the CPU detector's coverage.
TEST(GodotRenderCli, AnEdgePresetDrawsAntiAliasedLinesThroughTheEmittedResolve) {
  const std::string png = (fs::temp_directory_path() / ("toonc-godot-cli-aa-" + std::to_string(::getpid()) + ".png")).string();
  std::string out, err;
  int code = test::run_cli("--json render " + test::source_path("style_presets/study_edges.json") + " -o " + png +
                               " --target godot --compare --aa 4 --scene edges --size 64",
                           &out, &err);
  ASSERT_EQ(code, 0) << out << err;
  json j = json::parse(out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << out;
  EXPECT_EQ(j["width"].get<int>(), 64);
  EXPECT_EQ(j["supersampling"]["grid"].get<int>(), 2);
  const json& edges = j["compare"]["edges"];
  EXPECT_TRUE(edges["pass"].get<bool>()) << out;
  EXPECT_TRUE(edges["mask_vs_reference"].get<bool>()) << out;
  EXPECT_TRUE(edges["coverage"]["pass"].get<bool>()) << out;
  EXPECT_GT(edges["coverage"]["partial_pixels"].get<int>(), 50) << out;
  EXPECT_TRUE(edges["edges_resolve_in_godot"]["pass"].get<bool>()) << out;
  ImageRGBA8 image;
  std::string error;
  ASSERT_TRUE(read_png(png, &image, &error)) << error;
  EXPECT_EQ(image.width, 64);
  fs::remove(png);
  // No square grid of 2 samples: refused before Godot starts.
  code = test::run_cli("render " + test::source_path("style_presets/study_edges.json") + " -o " + png +
                           " --target godot --aa 2",
                       &out, &err);
  EXPECT_EQ(code, 2) << out << err;
  EXPECT_NE(err.find("square grid"), std::string::npos) << err;
}

}  // namespace
}  // namespace toonc
