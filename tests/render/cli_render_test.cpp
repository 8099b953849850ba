// The render, bench and sheet commands end to end: exit codes, files written, JSON report;
// and every bundled preset under three lights (two directional, one colored point light) from a
// scene file against the reference, which exercises both multi-light policies.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "compare/bench.h"
#include "image/compose.h"
#include "image/image.h"
#include "render_test_util.h"
#include "test_support.h"

namespace toonc {
namespace {

std::string out_path(const std::string& name) { return testing::test_output_dir() + "/" + name; }

TEST(CliRender, WritesAPngAndReportsTheComparisonAsJson) {
  std::string png = out_path("cli_render.png"), diff = out_path("cli_diff.png"), out, err;
  std::filesystem::remove(png);
  int code = test::run_cli("--json render " + test::source_path("style_presets/study.json") + " -o " + png +
                               " --size 96 --tess 128 --target hlsl --compare --diff " + diff,
                           &out, &err);
  ASSERT_EQ(code, 0) << err << out;
  ImageRGBA8 img;
  std::string error;
  ASSERT_TRUE(read_png(png, &img, &error)) << error;
  EXPECT_EQ(img.width, 96);
  EXPECT_TRUE(std::filesystem::exists(diff));
  auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["target"], "hlsl");
  EXPECT_TRUE(j["compare"]["pass"].get<bool>());
  EXPECT_GT(j["compare"]["psnr_db"].get<double>(), 30);
  EXPECT_NE(j["device"].get<std::string>().find("llvmpipe"), std::string::npos);
}

TEST(CliRender, CoarseSphereFailsTheComparisonWithExitSix) {
  std::string out, err;
  int code = test::run_cli("render " + test::source_path("style_presets/study.json") + " -o " +
                               out_path("cli_coarse.png") + " --size 96 --tess 8 --compare",
                           &out, &err);
  EXPECT_EQ(code, 6) << out << err;
  EXPECT_NE(out.find("does NOT match"), std::string::npos) << out;
}

TEST(CliRender, UsageErrors) {
  std::string out, err;
  EXPECT_EQ(test::run_cli("render " + test::source_path("style_presets/study.json") + " -o " +
                              out_path("x.png") + " --mesh teapot",
                          &out, &err),
            2);
  // The reference has no exact torus: the objects scene cannot be compared.
  EXPECT_EQ(test::run_cli("render " + test::source_path("style_presets/study.json") + " -o " + out_path("x.png") +
                              " --scene objects --size 32 --compare",
                          &out, &err),
            2)
      << err;
}

TEST(CliRender, ObjectsSceneAndEveryMeshRender) {
  for (const char* mesh : {"uvsphere", "icosphere", "torus", "cube", "plane"}) {
    std::string out, err;
    EXPECT_EQ(test::run_cli("render " + test::source_path("style_presets/comic_ink.json") + " -o " +
                                out_path(std::string("mesh_") + mesh + ".png") + " --size 48 --tess 4 --mesh " + mesh +
                                " --eye 0 2 3",
                            &out, &err),
              0)
        << mesh << ": " << err;
  }
  std::string out, err;
  EXPECT_EQ(test::run_cli("render " + test::source_path("style_presets/anime_cel.json") + " -o " +
                              out_path("objects.png") + " --scene objects --size 64 --aa 4",
                          &out, &err),
            0)
      << err;
}

class ThreeLights : public ::testing::TestWithParam<std::string> {};

TEST_P(ThreeLights, MatchesReference) {
  std::string out, err;
  int code = test::run_cli("render " + GetParam() + " -o " + out_path("three_lights.png") + " --scene " +
                               test::source_path("tests/render/scenes/three_lights.json") + " --compare",
                           &out, &err);
  EXPECT_EQ(code, 0) << out << err;
}

INSTANTIATE_TEST_SUITE_P(Bundled, ThreeLights, ::testing::ValuesIn(test::bundled_presets()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return std::filesystem::path(info.param).stem().string();
                         });

// The front is taken per image size over passing rows (before, a failing row or one of another
// size could sit on it and hide the setting to pick).
TEST(BenchPareto, PerSizeOverPassingRows) {
  auto row = [](int size, double ms, double err, bool pass) {
    compare::BenchRow r;
    r.config.size = size;
    r.gpu_ms = ms;
    r.mean_abs = err;
    r.pass = pass;
    return r;
  };
  std::vector<compare::BenchRow> rows = {row(64, 1, 0.1, false),  row(64, 2, 0.5, true), row(64, 3, 0.3, true),
                                         row(64, 4, 0.6, true),   row(256, 9, 0.4, true)};
  compare::mark_pareto(&rows);
  EXPECT_FALSE(rows[0].pareto);  // fails: picks nothing, dominates nothing
  EXPECT_TRUE(rows[1].pareto);
  EXPECT_TRUE(rows[2].pareto);
  EXPECT_FALSE(rows[3].pareto);  // slower and worse than row 1
  EXPECT_TRUE(rows[4].pareto);   // alone at its size, though slower and worse than 64 px rows
}

TEST(BenchPlot, TitleAndLegendGlyphsExist) {
  for (char c : std::string("X: GPU MS, MEDIAN (LOG) Y: P99.5 PIXEL ERROR, 8-BIT LEVELS; TOLERANCE = 2 <> * %"))
    EXPECT_TRUE(font_has_glyph(c)) << "no glyph for '" << c << "'";
}

TEST(CliBench, QuickSweepWritesCsvJsonAndPlot) {
  std::string csv = out_path("bench.csv"), json = out_path("bench.json"), plot = out_path("bench.png"), out, err;
  int code = test::run_cli("bench " + test::source_path("style_presets/study.json") + " --quick --runs 1 --csv " +
                               csv + " --json-out " + json + " --plot " + plot,
                           &out, &err);
  ASSERT_EQ(code, 0) << err;
  EXPECT_NE(err.find("bench [1/"), std::string::npos) << "no progress on stderr";
  auto j = nlohmann::json::parse(test::read_text(json));
  ASSERT_GE(j["rows"].size(), 4u);
  int pareto = 0;
  for (auto& r : j["rows"]) pareto += r["pareto"].get<bool>() ? 1 : 0;
  EXPECT_GE(pareto, 1);
  // A coarser sphere is never more accurate than a finer one (error falls with tessellation).
  double coarse = -1, fine = -1;
  for (auto& r : j["rows"]) {
    if (r["tess"] == 16) coarse = r["mean_abs"];
    if (r["tess"] == 64 && r["axis"] == "base") fine = r["mean_abs"];
  }
  EXPECT_GT(coarse, fine);
  EXPECT_NE(test::read_text(csv).find("axis,shader,tess,segments_per_radius_px,size"), std::string::npos);
  // Spread, percentiles, the interior/silhouette split and the cost counts are in every row.
  int density = 0;
  for (auto& r : j["rows"]) {
    EXPECT_LE(r["gpu_ms_min"].get<double>(), r["gpu_ms"].get<double>());
    EXPECT_LE(r["gpu_ms"].get<double>(), r["gpu_ms_max"].get<double>());
    EXPECT_LE(r["p99_abs"].get<double>(), r["max_abs"].get<double>());
    EXPECT_LE(r["max_interior"].get<int>(), r["max_abs"].get<int>());
    EXPECT_GT(r["alu"].get<int>(), 0) << "no toonc cost counts";
    if (r["axis"] == "density") {
      ++density;
      EXPECT_NEAR(r["segments_per_radius_px"].get<double>(), 1.0, 0.05);
    }
    // The front holds passing rows only.
    if (r["pareto"].get<bool>()) EXPECT_TRUE(r["pass"].get<bool>());
  }
  EXPECT_EQ(density, 1);
  // The baked and stripped shaders draw the uniform one's picture: the same error.
  double base_err = -1;
  int variants = 0;
  for (auto& r : j["rows"])
    if (r["axis"] == "base") base_err = r["mean_abs"];
  for (auto& r : j["rows"]) {
    if (r["axis"] != "shader") continue;
    ++variants;
    EXPECT_NEAR(r["mean_abs"].get<double>(), base_err, 0.01) << r["shader"];
  }
  EXPECT_EQ(variants, 2);
  ImageRGBA8 img;
  std::string error;
  EXPECT_TRUE(read_png(plot, &img, &error)) << error;
}

TEST(CliSheet, OneLabelledRowPerPreset) {
  std::string sheet = out_path("sheet.png"), out, err;
  int code = test::run_cli("sheet " + test::source_path("style_presets/study.json") + " " +
                               test::source_path("style_presets/comic_ink.json") + " -o " + sheet + " --size 48 --aa 1",
                           &out, &err);
  ASSERT_EQ(code, 0) << err;
  ImageRGBA8 img;
  std::string error;
  ASSERT_TRUE(read_png(sheet, &img, &error)) << error;
  EXPECT_GT(img.height, 2 * 48);  // two rows
  EXPECT_GT(img.width, 2 * 48);   // sphere and cube
}

}  // namespace
}  // namespace toonc

namespace toonc {
namespace {

TEST(CliSheet, GodotShotsAddTheOtherLanguageAndGodotsRender) {
  // A stand-in for `godot-check --screenshot-dir`: one 64 px red image named after the preset.
  std::filesystem::path shots = std::filesystem::path(testing::test_output_dir()) / "godot_shots";
  std::filesystem::create_directories(shots);
  ImageRGBA8 red(64, 64);
  for (size_t i = 0; i < red.pixels.size(); i += 4) red.pixels[i] = 255, red.pixels[i + 3] = 255;
  std::string error;
  ASSERT_TRUE(write_png((shots / "study.png").string(), red, &error)) << error;
  std::string preset = test::source_path("style_presets/study.json");
  std::string plain = testing::test_output_dir() + "/sheet_plain.png", with = testing::test_output_dir() + "/sheet_godot.png";
  std::string err;
  ASSERT_EQ(test::run_cli("sheet " + preset + " -o " + plain + " --size 32 --aa 1", nullptr, &err), 0) << err;
  ASSERT_EQ(test::run_cli("sheet " + preset + " -o " + with + " --size 32 --aa 1 --godot-shots " + shots.string(),
                          nullptr, &err), 0)
      << err;
  ImageRGBA8 a, b;
  ASSERT_TRUE(read_png(plain, &a, &error) && read_png(with, &b, &error)) << error;
  EXPECT_EQ(a.height, b.height);
  EXPECT_GT(b.width, a.width + 2 * 32);  // two more cells: HLSL and Godot
  // The Godot cell (third) shows the screenshot's red.
  const uint8_t* p = b.at(2 * (32 + 2) + 16, b.height - 16);
  EXPECT_GT(p[0], 200);
  EXPECT_LT(p[1], 40);
  // A missing screenshot is a usage error that says how to make one.
  std::filesystem::remove(shots / "study.png");
  EXPECT_EQ(test::run_cli("sheet " + preset + " -o " + with + " --godot-shots " + shots.string(), nullptr, &err), 2);
  EXPECT_NE(err.find("godot-check --screenshot-dir"), std::string::npos) << err;
}

}  // namespace
}  // namespace toonc

namespace toonc {
namespace {

TEST(CliRender, MeshAndTessflagsOnlyShapeTheBuiltInSphere) {
  std::string err;
  EXPECT_EQ(test::run_cli("render " + test::source_path("style_presets/study.json") + " -o " +
                              testing::test_output_dir() + "/ignored.png --scene objects --tess 4",
                          nullptr, &err),
            2);
  EXPECT_NE(err.find("--mesh and --tess shape the built-in sphere scene"), std::string::npos) << err;
}

}  // namespace
}  // namespace toonc
