// `toonc render` and `toonc sheet` with an edge pass: the picture is the edge pass, --compare
// also checks it against the CPU edge reference, the sheet gets the edges scene as a third cell.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "image/image.h"
#include "render_test_util.h"
#include "test_support.h"

namespace toonc {
namespace {

std::string out_path(const std::string& name) { return testing::test_output_dir() + "/" + name; }

TEST(EdgesCli, RenderCompareChecksTheEdgePassToo) {
  std::string out, err;
  int code = test::run_cli("--json render " + test::source_path("style_presets/study_edges.json") + " -o " +
                               out_path("cli_edges_sphere.png") + " --size 64 --tess 96 --compare --target hlsl",
                           &out, &err);
  ASSERT_EQ(code, 0) << err << out;
  auto j = nlohmann::json::parse(out);
  EXPECT_TRUE(j["compare"]["edges"]["pass"].get<bool>());
  EXPECT_GT(j["compare"]["edges"]["line_pixels"].get<int>(), 40);
  EXPECT_EQ(j["compare"]["edges"]["unexplained"].get<int>(), 0);
}

TEST(EdgesCli, RenderTheEdgesSceneAntiAliasedOnASquareGridOnly) {
  std::string png = out_path("cli_edges_scene.png"), out, err;
  ASSERT_EQ(test::run_cli("render " + test::source_path("style_presets/comic_ink.json") + " --scene edges --size 48 -o " +
                              png, &out, &err),
            0)
      << err;
  ImageRGBA8 img;
  std::string error;
  ASSERT_TRUE(read_png(png, &img, &error)) << error;
  EXPECT_EQ(img.width, 48);
  // --aa 4: 2x2 supersampling, resolved to the asked size, its coverage checked with --compare.
  ASSERT_EQ(test::run_cli("--json render " + test::source_path("style_presets/comic_ink.json") +
                              " --scene edges --size 32 --aa 4 --compare -o " + png, &out, &err),
            0)
      << err << out;
  auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["width"].get<int>(), 32);
  EXPECT_EQ(j["supersampling"]["drawn_width"].get<int>(), 64);
  EXPECT_TRUE(j["compare"]["edges"]["coverage"]["pass"].get<bool>());
  EXPECT_GT(j["compare"]["edges"]["coverage"]["partial_pixels"].get<int>(), 0);
  ASSERT_TRUE(read_png(png, &img, &error)) << error;
  EXPECT_EQ(img.width, 32);
  // 2 and 8 samples make no square grid.
  for (int samples : {2, 8}) {
    EXPECT_EQ(test::run_cli("render " + test::source_path("style_presets/comic_ink.json") +
                                " --scene edges --size 32 --aa " + std::to_string(samples) + " -o " + png, &out, &err),
              2);
    EXPECT_NE(err.find("square grid"), std::string::npos) << err;
  }
  // 16 samples are supersampling, for edge presets only.
  EXPECT_EQ(test::run_cli("render " + test::source_path("style_presets/study.json") + " --size 32 --aa 16 -o " + png,
                          &out, &err),
            2);
  EXPECT_NE(err.find("MSAA has 1, 2, 4 or 8 samples"), std::string::npos) << err;
}

TEST(EdgesCli, SheetShowsTheEdgesSceneForPresetsWithEdgeLines) {
  std::string with = out_path("sheet_edges.png"), without = out_path("sheet_plain.png");
  ASSERT_EQ(test::run_cli("sheet " + test::source_path("style_presets/study_edges.json") + " --size 32 -o " + with), 0);
  ASSERT_EQ(test::run_cli("sheet " + test::source_path("style_presets/study.json") + " --size 32 -o " + without), 0);
  ImageRGBA8 a, b;
  std::string error;
  ASSERT_TRUE(read_png(with, &a, &error) && read_png(without, &b, &error)) << error;
  EXPECT_EQ(a.width, b.width + 32 + 2) << "one more cell: the edges scene";
}


TEST(EdgesCli, CompareOnTheEdgesSceneChecksTheEdgePassOnly) {
  std::string out, err;
  int code = test::run_cli("--json render " + test::source_path("style_presets/comic_ink.json") +
                               " --scene edges --size 48 --compare -o " + out_path("cli_edges_compare.png"),
                           &out, &err);
  ASSERT_EQ(code, 0) << err << out;
  auto j = nlohmann::json::parse(out);
  EXPECT_NE(j["compare"]["toon"].get<std::string>().find("not compared"), std::string::npos);
  EXPECT_TRUE(j["compare"]["edges"]["pass"].get<bool>());
  // Without an edge pass the same request is still a usage error: nothing would be compared.
  EXPECT_EQ(test::run_cli("render " + test::source_path("style_presets/study.json") + " --scene edges --size 32 " +
                              "--compare -o " + out_path("cli_plain_compare.png"), &out, &err),
            2);
}

}  // namespace
}  // namespace toonc
