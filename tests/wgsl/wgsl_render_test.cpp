// The WGSL drawn by a real WebGPU (Chromium's Dawn, headless, on SwiftShader) from the frame the
// Vulkan renderer draws (lib/wgsl_render), held against the lavapipe GLSL render with the
// GLSL-vs-HLSL rule and against the CPU reference with the GLSL tolerances
// (tests/render/preset_render_test.cpp). Same scene: 96 px, a 128-segment sphere. Needs the
// harness scripts/install-godot-check.sh installs; without it, or without WebGPU, these fail.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <nlohmann/json.hpp>

#include "compare/away_from_edges.h"
#include "compare/edges_check.h"
#include "compare/render_check.h"
#include "render/preset_input.h"
#include "render/preset_render_util.h"
#include "render/render_test_util.h"
#include "test_support.h"
#include "wgsl_render/frame_package.h"
#include "wgsl_render/webgpu_render.h"

namespace toonc {
namespace {
namespace fs = std::filesystem;
namespace ge = toonc::godot_engine;

using testing::preset_name;
render::Scene test_scene() { return testing::preset_scene(); }

std::string temp_dir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("toonc_wgsl_render_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

bool locate_harness(ge::EngineLocation* engine, std::string* missing) {
  std::vector<std::string> dirs = {(fs::path(TOONC_CLI_PATH).parent_path() / "godot-check").string()};
  for (const auto& d : ge::harness_search_dirs("")) dirs.push_back(d);
  return ge::locate_engine(dirs, engine, missing);
}

BuildResult build_for_wgsl_render(const std::string& preset) {
  BuildOptions options;
  options.targets = {Target::Glsl, Target::Wgsl};
  return compile_preset_file(preset, options);
}

std::string maps_all_input() { return test::source_path("tests/golden/inputs/maps_all.json"); }

render::RenderOptions float_target() {
  render::RenderOptions options;
  options.float_target = true;
  return options;
}

// Every bundled preset (and maps_all) drawn once by WebGPU, one browser boot for all, and once by
// lavapipe.
struct PresetFrames {
  compare::RenderCheck webgpu;  // the WebGPU picture against the CPU reference
  render::RenderOutput lavapipe;
  render::RenderOutput lavapipe_float;  // into RGBA32F: blended in float, encoded once on the CPU
  ImageRGBA8 webgpu_float;               // hatching: WebGPU's rgba32float target, encoded the same way
  bool hatching = false;        // a pass samples the hatch pattern (trilinear, with mips)
  // A preset with edge lines: both edge pictures, and WebGPU's masks against the CPU edge
  // reference on WebGPU's own G-buffer (compare/edges_check.h), as the GLSL edge tests do.
  bool edges = false;
  compare::EdgesCheck webgpu_edges;
  ImageRGBA8 lavapipe_edges;
};
struct AllFrames {
  std::string error;  // why there are none
  std::string adapter;
  int wall_ms = 0;
  std::map<std::string, PresetFrames> presets;  // by preset path
  compare::EdgesCheck misregistered_edges;      // study_edges with its lines moved by one pixel
};

// study_edges's edge package with the detection pass reading one pixel to the left of the
// fragment: lines one pixel off, which the comparison with the CPU edge reference must catch.
bool misregistered_edge_package(const BuildResult& build, wgsl_render::FramePackage* package,
                                render::RenderError* error) {
  if (!wgsl_render::make_preset_frame_package(build, test_scene(), {}, package, error, true)) return false;
  nlohmann::json j = nlohmann::json::parse(package->json);
  std::string& code = j["edges"]["screen_passes"][0]["code"].get_ref<std::string&>();
  const std::string fragment = "fn edges_fs(@builtin(position) frag_coord: vec4f) -> @location(0) vec4f {\n"
                               "\tlet p = vec2i(frag_coord.xy);";
  size_t at = code.find(fragment);
  if (at == std::string::npos) {
    *error = {render::RenderErrorKind::BadInput, "edges_fs no longer starts with `let p = vec2i(frag_coord.xy);`"};
    return false;
  }
  code.insert(at + fragment.size() - 1, " - vec2i(1, 0)");
  package->json = j.dump();
  return true;
}

const AllFrames& all_frames() {
  static AllFrames all = [] {
    AllFrames a;
    std::string missing;
    ge::EngineLocation engine;
    if (!locate_harness(&engine, &missing)) {
      a.error = missing + "\nthe WebGPU render is not installed: run `bash scripts/install-godot-check.sh`";
      return a;
    }
    render::Renderer* renderer = testing::shared_renderer(&missing);
    if (!renderer) {
      a.error = missing;
      return a;
    }
    std::vector<std::string> presets = test::bundled_presets();
    presets.push_back(maps_all_input());  // every map and control: tangents, vertex colors, cutout
    std::vector<BuildResult> builds;
    std::vector<wgsl_render::FramePackage> packages(presets.size());
    render::RenderError error;
    for (size_t i = 0; i < presets.size(); ++i) {
      builds.push_back(build_for_wgsl_render(presets[i]));
      if (!builds.back().shaders_ok) {
        a.error = presets[i] + ": shaders did not validate:\n" + builds.back().diagnostics.format();
        return a;
      }
      const bool edges = builds.back().plan.pass(PassKind::Edges) != nullptr;
      if (!wgsl_render::make_preset_frame_package(builds.back(), test_scene(), {}, &packages[i], &error, edges)) {
        a.error = presets[i] + ": " + error.message;
        return a;
      }
    }
    // The presets that blend (hatching) once more into the float target, blended in float.
    std::vector<size_t> float_frames;  // preset index of each
    for (size_t i = 0; i < presets.size(); ++i) {
      if (!builds[i].plan.has(Feature::Hatching)) continue;
      packages.emplace_back();
      if (!wgsl_render::make_preset_frame_package(builds[i], test_scene(), float_target(), &packages.back(), &error)) {
        a.error = presets[i] + ", float target: " + error.message;
        return a;
      }
      float_frames.push_back(i);
    }
    const BuildResult study_edges = build_for_wgsl_render(test::source_path("style_presets/study_edges.json"));
    packages.emplace_back();
    if (!misregistered_edge_package(study_edges, &packages.back(), &error)) {
      a.error = "study_edges, misregistered: " + error.message;
      return a;
    }
    std::string work = temp_dir("presets");
    wgsl_render::WebGpuRun run;
    if (!wgsl_render::render_frames(engine, packages, work, wgsl_render::default_timeout_s(packages.size()), &run,
                                    &error)) {
      a.error = error.message;
      return a;
    }
    fs::remove_all(work);
    a.adapter = run.adapter;
    a.wall_ms = run.wall_ms;
    for (size_t i = 0; i < presets.size(); ++i) {
      PresetFrames& f = a.presets[presets[i]];
      f.hatching = builds[i].plan.has(Feature::Hatching);
      f.edges = run.frames[i].has_edges;
      // The toon picture (under the edge pass: the G-buffer's color) against the toon reference.
      f.webgpu.gpu.image = f.edges ? run.frames[i].toon_image : run.frames[i].image;
      if (!compare::check_output_against_reference(builds[i].style, test_scene(), {}, {}, compare::kProbeTolerance,
                                                   &f.webgpu, &error)) {
        a.error = presets[i] + ": " + error.message;
        return a;
      }
      render::RenderInput input;
      std::string why;
      if (!render::make_render_input(builds[i], Target::Glsl, &input, &why) ||
          !renderer->render(test_scene(), input, {}, &f.lavapipe, &error) ||
          !renderer->render(test_scene(), input, float_target(), &f.lavapipe_float, &error)) {
        a.error = presets[i] + ": " + why + error.message;
        return a;
      }
      std::string base = testing::test_output_dir() + "/" + preset_name(presets[i]) + "-webgpu";
      write_png(base + ".png", f.webgpu.gpu.image, nullptr);
      write_png(base + "-vs-lavapipe-diff.png", compare::diff_image(f.webgpu.gpu.image, f.lavapipe.image, {}), nullptr);
      if (!f.edges) continue;
      f.webgpu_edges.gbuffer = run.frames[i].gbuffer;
      f.webgpu_edges.gpu = run.frames[i].edges;
      compare::compare_with_edge_reference(builds[i].style.edges, test_scene(), &f.webgpu_edges);
      compare::EdgesCheck vulkan_edges;
      if (!compare::check_edges(*renderer, builds[i], Target::Glsl, test_scene(), &vulkan_edges, &error)) {
        a.error = presets[i] + ": lavapipe's edge pass: " + error.message;
        return a;
      }
      f.lavapipe_edges = vulkan_edges.gpu.image;
      write_png(base + "-edges.png", f.webgpu_edges.gpu.image, nullptr);
    }
    for (size_t k = 0; k < float_frames.size(); ++k)
      a.presets[presets[float_frames[k]]].webgpu_float = run.frames[presets.size() + k].image;
    const wgsl_render::WebGpuFrame& misregistered = run.frames.back();
    a.misregistered_edges.gbuffer = misregistered.gbuffer;
    a.misregistered_edges.gpu = misregistered.edges;
    compare::compare_with_edge_reference(study_edges.style.edges, test_scene(), &a.misregistered_edges);
    std::printf("WebGPU (%s): %zu presets drawn in one browser boot, %d ms\n", a.adapter.c_str(), presets.size(),
                a.wall_ms);
    return a;
  }();
  return all;
}

// The rule: within one 8-bit level away from band edges (compare/away_from_edges.h); at
// the edges themselves the two GPUs may break a coverage or threshold tie the other way, so
// there the pictures must pass the comparison's OR of criteria (an edge moved by at most a
// pixel) with band edges where the other puts them.
//
// The level is held against lavapipe's render into its float target, blended in float and
// encoded once on the CPU, and lavapipe's own 8-bit sRGB render is held to the same. An sRGB
// target rounds twice where the hatch pass blends: the toon color is stored in 8 bits, then
// decoded, blended and encoded again, each GPU to its own precision. Measured: study_hatch's
// WebGPU and lavapipe 8-bit renders are each within 1 level of the float render, on opposite
// sides on a few dozen pixels inside the strokes (30 of 9216 differ by 2 from each other). With
// every sampling tried on both sides (trilinear, one mip level, nearest, nearest with one level)
// those 2 levels stayed, and with the strokes' soft edges masked (the hatch reference's gain)
// too; with both GPUs blending into their float targets they agree within a level: the blend's
// rounding is the cause, so the two 8-bit renders may differ by 2 there.
void expect_agrees_with_lavapipe(const PresetFrames& f, const std::string& preset) {
  compare::AwayFromEdges away = compare::compare_away_from_edges(f.webgpu.gpu.image, f.lavapipe_float.image);
  compare::AwayFromEdges lavapipe_8bit = compare::compare_away_from_edges(f.lavapipe.image, f.lavapipe_float.image);
  compare::AwayFromEdges both_8bit = compare::compare_away_from_edges(f.webgpu.gpu.image, f.lavapipe.image);
  compare::CompareReport r = compare::compare_images(f.webgpu.gpu.image, f.lavapipe.image, {});
  std::printf("%s webgpu vs lavapipe glsl (float target): max %d levels away from band edges (%.1f%% of the pixels "
              "near one); lavapipe's 8-bit render vs its float one %d, webgpu vs it %d; everywhere: %s\n",
              preset_name(preset).c_str(), away.max_abs, away.near_edge_fraction * 100, lavapipe_8bit.max_abs,
              both_8bit.max_abs, r.summary().c_str());
  EXPECT_LE(away.max_abs, 1) << preset << ": the WebGPU and lavapipe renders differ away from band edges";
  EXPECT_LE(lavapipe_8bit.max_abs, 1) << preset << ": lavapipe's 8-bit target rounds by more than a level";
  EXPECT_LE(both_8bit.max_abs, f.hatching ? 2 : 1) << preset << ": the two 8-bit renders differ by more than "
                                                            "their two roundings";
  if (f.hatching) {
    compare::AwayFromEdges floats = compare::compare_away_from_edges(f.webgpu_float, f.lavapipe_float.image);
    std::printf("%s webgpu vs lavapipe, both float targets: max %d levels away from band edges\n",
                preset_name(preset).c_str(), floats.max_abs);
    EXPECT_LE(floats.max_abs, 1) << preset << ": blended in float, the two GPUs still differ by more than a level";
  }
  EXPECT_TRUE(r.pass) << preset << ": the WebGPU and lavapipe renders differ at band edges: " << r.summary();
  EXPECT_LT(r.edge_mean_px, 0.25) << preset << ": " << r.summary();
}

// The edge pass drawn by WebGPU from its own G-buffer: its masks (the detection pass and, for
// lines wider than a pixel, the dilation) agree with the CPU edge reference on that G-buffer
// under the GLSL edge tests' rule (no unexplained pixel, at most 0.5% flipped at a threshold),
// and its picture agrees with lavapipe's edge picture by the rule of the toon pictures above.
void expect_edges_agree(const PresetFrames& f, const std::string& preset) {
  const compare::EdgesCheck& e = f.webgpu_edges;
  std::printf("%s webgpu edges: %d line pixels, %d unexplained, %d near-threshold\n", preset_name(preset).c_str(),
              e.final.line_pixels, e.detection.unexplained + e.final.unexplained,
              e.detection.near_threshold + e.final.near_threshold);
  EXPECT_GT(e.final.line_pixels, 100) << preset << ": the WebGPU edge pass drew no lines";
  EXPECT_TRUE(e.pass()) << preset << ": the WebGPU edge masks differ from the CPU edge reference";
  compare::AwayFromEdges away = compare::compare_away_from_edges(e.gpu.image, f.lavapipe_edges);
  compare::CompareReport r = compare::compare_images(e.gpu.image, f.lavapipe_edges, {});
  std::printf("%s webgpu vs lavapipe edge picture: max %d levels away from edges, everywhere: %s\n",
              preset_name(preset).c_str(), away.max_abs, r.summary().c_str());
  EXPECT_LE(away.max_abs, 1) << preset << ": the WebGPU and lavapipe edge pictures differ away from edges";
  EXPECT_TRUE(r.pass) << preset << ": " << r.summary();
  EXPECT_LT(r.edge_mean_px, 0.25) << preset << ": " << r.summary();
}

// Every texture map and control at once (normal map with tangents, vertex colors, cutout in
// every pass): the vertex inputs at locations 2 to 4 and bindings 9 to 18 as on Vulkan. The CPU
// reference does not model all of them; lavapipe is the measure here. Within 1 level away from
// band edges; at the edges the cutout's discard ties (alpha against the threshold, per pixel)
// fall the other way on 0.6% of the pixels (measured), over the OR's 0.5%: the edges are held by
// their displacement and the picture by its PSNR instead.
void expect_maps_all_agrees_with_lavapipe(const PresetFrames& f) {
  compare::AwayFromEdges away = compare::compare_away_from_edges(f.webgpu.gpu.image, f.lavapipe.image);
  compare::CompareReport r = compare::compare_images(f.webgpu.gpu.image, f.lavapipe.image, {});
  std::printf("maps_all webgpu vs lavapipe glsl: max %d levels away from band edges, everywhere: %s\n", away.max_abs,
              r.summary().c_str());
  EXPECT_LE(away.max_abs, 1) << "maps_all: " << r.summary();
  EXPECT_LT(r.edge_mean_px, 0.25) << "maps_all: " << r.summary();
  EXPECT_LT(r.fraction_over, 0.01) << "maps_all: " << r.summary();
  EXPECT_GT(r.psnr, 45.0) << "maps_all: " << r.summary();
}

// One test, so one process and one browser boot for every preset (CTest runs each test of the
// binary in a process of its own): each bundled preset against lavapipe and, with the GLSL
// tolerances, against the CPU reference (tests/render/preset_render_test.cpp); then maps_all.
TEST(WgslRender, EveryBundledPresetAgreesWithLavapipeAndTheReference) {
  const AllFrames& all = all_frames();
  ASSERT_TRUE(all.error.empty()) << all.error;
  for (const std::string& preset : test::bundled_presets()) {
    const PresetFrames& f = all.presets.at(preset);
    expect_agrees_with_lavapipe(f, preset);
    testing::expect_matches_reference(f.webgpu, preset + " webgpu");
    if (f.edges) expect_edges_agree(f, preset);
  }
  expect_maps_all_agrees_with_lavapipe(all.presets.at(maps_all_input()));
  // The comparison can fail: lines one pixel off do not pass for the reference's.
  const compare::EdgesCheck& wrong = all.misregistered_edges;
  EXPECT_FALSE(wrong.pass()) << "lines moved by a pixel passed the edge comparison";
  EXPECT_GT(wrong.detection.unexplained, 50) << "lines moved by a pixel: " << wrong.detection.unexplained
                                             << " unexplained pixels";
}

// With the edge pass, the package draws the scene into the G-buffer's float color, then the
// renderer's prepass, then the edge shaders (detection, and dilation for wide lines) with the
// bindings of the GLSL reflection.
TEST(WgslFramePackage, DescribesTheEdgePass) {
  BuildResult build = build_for_wgsl_render(test::source_path("style_presets/comic_ink.json"));
  ASSERT_TRUE(build.shaders_ok) << build.diagnostics.format();
  wgsl_render::FramePackage package;
  render::RenderError error;
  ASSERT_TRUE(wgsl_render::make_preset_frame_package(build, test_scene(), {}, &package, &error, true)) << error.message;
  nlohmann::json j = nlohmann::json::parse(package.json);
  EXPECT_EQ(j["color_format"], "rgba32float");
  ASSERT_TRUE(j.contains("edges"));
  EXPECT_EQ(j["edges"]["prepass"]["draws"].size(), 1u);
  ASSERT_EQ(j["edges"]["screen_passes"].size(), 2u);  // comic_ink's lines are wider than a pixel
  EXPECT_EQ(j["edges"]["screen_passes"][0]["fragment_entry"], "edges_fs");
  EXPECT_EQ(j["edges"]["screen_passes"][1]["fragment_entry"], "edges_dilate_fs");
  std::set<std::string> textures;
  for (const auto& e : j["edges"]["screen_passes"][1]["entries"])
    if (e.contains("texture")) textures.insert(e["texture"].get<std::string>());
  EXPECT_TRUE(textures.count("edge_mask")) << "the dilation pass reads the detection pass's output";
  // Without it the same build draws the toon frame only, into the sRGB picture.
  ASSERT_TRUE(wgsl_render::make_preset_frame_package(build, test_scene(), {}, &package, &error)) << error.message;
  j = nlohmann::json::parse(package.json);
  EXPECT_EQ(j["color_format"], "rgba8unorm-srgb");
  EXPECT_FALSE(j.contains("edges"));
  // The edge pass has one sample (as on Vulkan): 4x MSAA is refused, not drawn single-sampled.
  render::RenderOptions msaa4;
  msaa4.samples = 4;
  EXPECT_FALSE(wgsl_render::make_preset_frame_package(build, test_scene(), msaa4, &package, &error, true));
  EXPECT_EQ(error.kind, render::RenderErrorKind::Unsupported);
  // Nor has the float target (WebGPU has no multisampled rgba32float).
  render::RenderOptions float4 = msaa4;
  float4.float_target = true;
  EXPECT_FALSE(wgsl_render::make_preset_frame_package(build, test_scene(), float4, &package, &error));
  EXPECT_EQ(error.kind, render::RenderErrorKind::Unsupported);
}

// The package is the renderer's frame: the passes in the renderer's order with its pipeline
// state, and every binding the GLSL reflection declares, by number.
TEST(WgslFramePackage, DescribesTheRenderersPassesAndBindings) {
  BuildResult build = build_for_wgsl_render(test::source_path("style_presets/comic_ink.json"));
  ASSERT_TRUE(build.shaders_ok) << build.diagnostics.format();
  wgsl_render::FramePackage package;
  render::RenderError error;
  ASSERT_TRUE(wgsl_render::make_preset_frame_package(build, test_scene(), {}, &package, &error)) << error.message;
  nlohmann::json j = nlohmann::json::parse(package.json);
  ASSERT_EQ(j["passes"].size(), 3u);
  EXPECT_EQ(j["passes"][0]["name"], "toon");
  EXPECT_EQ(j["passes"][1]["name"], "hatch");
  EXPECT_EQ(j["passes"][1]["blend_over"], true);
  EXPECT_EQ(j["passes"][2]["name"], "outline");
  EXPECT_EQ(j["passes"][2]["cull"], "front");
  EXPECT_EQ(j["passes"][2]["draws"][0]["hull"], true);
  const PassPlan* toon = build.plan.pass(PassKind::Toon);
  ASSERT_NE(toon, nullptr);
  std::set<int> bound;
  for (const auto& e : j["passes"][0]["draws"][0]["entries"]) bound.insert(e["binding"].get<int>());
  for (const ResourceSpec& r : toon->resources)
    for (int b : {r.binding, r.sampler_binding, r.block_binding})
      if (b >= 0) EXPECT_TRUE(bound.count(b)) << r.name << " at binding " << b << " is not bound";
  // 8x MSAA has no WebGPU equivalent: refused, not drawn single-sampled.
  render::RenderOptions msaa8;
  msaa8.samples = 8;
  EXPECT_FALSE(wgsl_render::make_preset_frame_package(build, test_scene(), msaa8, &package, &error));
  EXPECT_EQ(error.kind, render::RenderErrorKind::Unsupported);
}

// Without WebGPU the render fails loudly: the browser is started without it and the run says so.
TEST(WgslRender, NoWebGpuIsAFailureNotASkip) {
  ge::EngineLocation engine;
  std::string missing;
  ASSERT_TRUE(locate_harness(&engine, &missing)) << missing;
  BuildResult build = build_for_wgsl_render(test::source_path("style_presets/study_step.json"));
  ASSERT_TRUE(build.shaders_ok) << build.diagnostics.format();
  wgsl_render::FramePackage package;
  render::RenderError error;
  ASSERT_TRUE(wgsl_render::make_preset_frame_package(build, test_scene(), {}, &package, &error)) << error.message;
  std::string work = temp_dir("nogpu");
  std::ofstream(work + "/f.json", std::ios::binary) << package.json;
  std::ofstream(work + "/f.bin", std::ios::binary)
      .write(reinterpret_cast<const char*>(package.blob.data()), std::streamsize(package.blob.size()));
  // --without-webgpu (tools/godot-check/lib/wgsl_render.js) launches Chromium without WebGPU.
  ge::HarnessProcess p = ge::run_harness_process(
      engine, {engine.harness_dir + "/wgsl-render", "--json", "--without-webgpu", work + "/f.json"}, work + "/out",
      work + "/err", 60);
  EXPECT_EQ(p.exit_status, 3);
  std::string out = test::read_text(work + "/out");
  EXPECT_NE(out.find("\"ok\":false"), std::string::npos) << out;
  EXPECT_NE(out.find("WebGPU unavailable"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(work + "/f.rgba"));
  fs::remove_all(work);
}

}  // namespace
}  // namespace toonc
