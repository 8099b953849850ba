// `toonc render --target wgsl` and `toonc sheet --target wgsl` end to end: the WGSL drawn by
// Chromium's WebGPU (lib/wgsl_render). Needs the harness scripts/install-godot-check.sh
// installs; without it, or without WebGPU, these fail.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "compare/away_from_edges.h"
#include "compare/compare.h"
#include "image/image.h"
#include "render/render_test_util.h"
#include "test_support.h"

namespace toonc {
namespace {

std::string out_path(const std::string& name) { return testing::test_output_dir() + "/" + name; }

TEST(CliWgslRender, RendersTheWgslWithWebGpuAndComparesWithTheReference) {
  std::string png = out_path("cli_wgsl_render.png"), out, err;
  std::filesystem::remove(png);
  int code = test::run_cli("--json render " + test::source_path("style_presets/study_hatch.json") + " -o " + png +
                               " --size 96 --tess 128 --target wgsl --compare",
                           &out, &err);
  ASSERT_EQ(code, 0) << err << out;
  ImageRGBA8 img;
  std::string error;
  ASSERT_TRUE(read_png(png, &img, &error)) << error;
  EXPECT_EQ(img.width, 96);
  auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["target"], "wgsl");
  EXPECT_NE(j["device"].get<std::string>().find("WebGPU"), std::string::npos) << out;
  EXPECT_TRUE(j["compare"]["pass"].get<bool>()) << out;
}

// The edge pass is not drawn by WebGPU yet: an edge preset renders without its lines, and both
// the warning and the JSON report say so.
TEST(CliWgslRender, AnEdgePresetSaysItsEdgePassIsNotDrawn) {
  std::string out, err;
  int code = test::run_cli("--json render " + test::source_path("style_presets/study_edges.json") + " -o " +
                               out_path("cli_wgsl_edges.png") + " --size 64 --target wgsl",
                           &out, &err);
  ASSERT_EQ(code, 0) << err << out;
  EXPECT_NE(err.find("does not draw the edge pass yet"), std::string::npos) << err;
  auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["not_drawn"], nlohmann::json::array({"edges"})) << out;
}

// WebGPU has 1 or 4 samples per pixel: 8 is refused (a usage error), not drawn with fewer.
TEST(CliWgslRender, EightSamplesAreRefused) {
  std::string out, err;
  int code = test::run_cli("render " + test::source_path("style_presets/study.json") + " -o " +
                               out_path("cli_wgsl_aa8.png") + " --target wgsl --aa 8",
                           &out, &err);
  EXPECT_EQ(code, 2) << out << err;
  EXPECT_NE(err.find("1 or 4 samples"), std::string::npos) << err;
}

// The same sheet through WebGPU and through Vulkan (4x MSAA, the sheet's default): the cells
// are the same frames, cast shadows included, so the sheets agree. An edge preset's edges cell is left out of the WebGPU
// sheet, and stderr says so.
TEST(CliWgslSheet, AgreesWithTheVulkanSheet) {
  std::string webgpu = out_path("sheet_wgsl.png"), vulkan = out_path("sheet_glsl.png"), out, err;
  const std::string presets = test::source_path("style_presets/anime_cel.json") + " " +
                              test::source_path("style_presets/painted_cel.json");
  ASSERT_EQ(test::run_cli("sheet " + presets + " -o " + webgpu + " --size 64 --target wgsl", &out, &err), 0) << err;
  ASSERT_EQ(test::run_cli("sheet " + presets + " -o " + vulkan + " --size 64", &out, &err), 0) << err;
  ImageRGBA8 a, b;
  std::string error;
  ASSERT_TRUE(read_png(webgpu, &a, &error)) << error;
  ASSERT_TRUE(read_png(vulkan, &b, &error)) << error;
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  // The sheet's cube and plane receive cast shadows at grazing light, where the boundary of a
  // shadow falls on a pixel or the next between the two implementations (the rasterizer's
  // slope-scaled depth bias is implementation-defined within the Vulkan and WebGPU bounds):
  // measured 0.68% of the pixels over 2 levels, so up to 1% may differ, with 40 dB overall. The
  // lone-sphere renders of every preset hold the 1-level rule (tests/wgsl/wgsl_render_test.cpp).
  compare::CompareOptions options;
  options.max_fraction = 0.01;
  compare::CompareReport r = compare::compare_images(a, b, options);
  EXPECT_TRUE(r.pass) << r.summary();
  EXPECT_GT(r.psnr, 40.0) << r.summary();

  ASSERT_EQ(test::run_cli("sheet " + test::source_path("style_presets/study_edges.json") + " -o " +
                              out_path("sheet_wgsl_edges.png") + " --size 48 --aa 1 --target wgsl",
                          &out, &err),
            0)
      << err;
  EXPECT_NE(err.find("does not draw the edge pass yet"), std::string::npos) << err;
}

}  // namespace
}  // namespace toonc
