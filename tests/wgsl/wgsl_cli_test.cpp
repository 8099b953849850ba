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

// An edge preset is drawn with its edge pass, over WebGPU's own G-buffer, and its masks are
// compared with the CPU edge reference, on the edges scene as on Vulkan.
TEST(CliWgslRender, AnEdgePresetIsDrawnWithItsEdgePassAndCompared) {
  std::string out, err;
  int code = test::run_cli("--json render " + test::source_path("style_presets/comic_ink.json") + " -o " +
                               out_path("cli_wgsl_edges.png") + " --size 64 --scene edges --target wgsl --compare",
                           &out, &err);
  ASSERT_EQ(code, 0) << err << out;
  auto j = nlohmann::json::parse(out);
  EXPECT_FALSE(j.contains("not_drawn")) << out;
  EXPECT_TRUE(j["compare"]["edges"]["pass"].get<bool>()) << out;
  EXPECT_GT(j["compare"]["edges"]["line_pixels"].get<int>(), 100) << out;
  EXPECT_EQ(j["compare"]["edges"]["unexplained"].get<int>(), 0) << out;
  // Like the Vulkan edge pass, --aa 4 anti-aliases its lines by 2x2 supersampling, and the
  // resolved coverage matches the CPU reference's.
  code = test::run_cli("--json render " + test::source_path("style_presets/comic_ink.json") + " -o " +
                           out_path("cli_wgsl_edges_aa.png") + " --size 48 --scene edges --target wgsl --aa 4 --compare",
                       &out, &err);
  ASSERT_EQ(code, 0) << out << err;
  j = nlohmann::json::parse(out);
  EXPECT_EQ(j["width"].get<int>(), 48);
  EXPECT_TRUE(j["compare"]["edges"]["coverage"]["pass"].get<bool>()) << out;
  EXPECT_GT(j["compare"]["edges"]["coverage"]["partial_pixels"].get<int>(), 50) << out;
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
// are the same frames, cast shadows included, so the sheets agree, edges cells included.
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

  // An edge preset's sheet has its edges cell from WebGPU's edge pass: the same as Vulkan's by
  // the same rule. Single-sampled (--aa 1), its silhouettes break coverage ties the other way at
  // full contrast on a few pixels (measured 37.2 dB), so 35 dB here.
  const std::string edges_wgsl = out_path("sheet_wgsl_edges.png"), edges_vulkan = out_path("sheet_glsl_edges.png");
  const std::string edges_preset = test::source_path("style_presets/study_edges.json");
  ASSERT_EQ(test::run_cli("sheet " + edges_preset + " -o " + edges_wgsl + " --size 48 --aa 1 --target wgsl", &out, &err),
            0)
      << err;
  ASSERT_EQ(test::run_cli("sheet " + edges_preset + " -o " + edges_vulkan + " --size 48 --aa 1", &out, &err), 0) << err;
  ASSERT_TRUE(read_png(edges_wgsl, &a, &error)) << error;
  ASSERT_TRUE(read_png(edges_vulkan, &b, &error)) << error;
  ASSERT_EQ(a.width, b.width);
  EXPECT_GE(a.width, 3 * 48) << "the sheet has no edges cell";
  compare::CompareReport edges = compare::compare_images(a, b, options);
  EXPECT_TRUE(edges.pass) << edges.summary();
  EXPECT_GT(edges.psnr, 35.0) << edges.summary();
}

}  // namespace
}  // namespace toonc
