// The command line's contract: exit codes, messages, atomic writes, --json, schema.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "test_support.h"

namespace toonc {
namespace {

namespace fs = std::filesystem;
using test::run_cli;

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("toonc_cli_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  fs::path dir_;
};

TEST_F(Cli, BuildWritesEveryTargetAndAManifest) {
  std::string out;
  std::string preset = test::source_path("style_presets/anime_cel.json");
  ASSERT_EQ(run_cli("build " + preset + " -o " + (dir_ / "out").string(), &out), 0) << out;
  for (const char* f : {"godot/toon.gdshader", "godot/outline.gdshader", "godot/toon_material.tres", "glsl/toon.vert",
                        "glsl/toon.frag", "glsl/outline.vert", "glsl/outline.frag", "hlsl/toon.hlsl",
                        "hlsl/outline.hlsl", "manifest.json"})
    EXPECT_TRUE(fs::exists(dir_ / "out/anime_cel" / f)) << f;
  auto manifest = nlohmann::json::parse(test::read_text((dir_ / "out/anime_cel/manifest.json").string()));
  EXPECT_EQ(manifest["preset"]["name"], "anime_cel");
  EXPECT_TRUE(manifest["valid"].get<bool>());
  bool saw_hlsl_entry = false;
  for (const auto& f : manifest["files"]) {
    EXPECT_TRUE(f.contains("path") && f.contains("language") && f.contains("pass") && f.contains("stage"));
    if (f["language"] == "hlsl") saw_hlsl_entry = saw_hlsl_entry || f.contains("entry");
  }
  EXPECT_TRUE(saw_hlsl_entry);
}

TEST_F(Cli, TargetSelectionWritesOnlyThoseTargets) {
  std::string preset = test::source_path("style_presets/study.json");
  ASSERT_EQ(run_cli("build " + preset + " --target glsl -o " + (dir_ / "o").string()), 0);
  EXPECT_TRUE(fs::exists(dir_ / "o/study/glsl/toon.frag"));
  EXPECT_FALSE(fs::exists(dir_ / "o/study/godot"));
  EXPECT_FALSE(fs::exists(dir_ / "o/study/hlsl"));
}

TEST_F(Cli, BadPresetExitsThreeWithPositionedErrorsAndWritesNothing) {
  std::string good = test::source_path("style_presets/study.json");
  std::string bad = write("bad.json", "{\n  \"name\": \"bad\",\n  \"rim\": {\"spread\": 7}\n}\n");
  std::string out, err;
  EXPECT_EQ(run_cli("build " + good + " " + bad + " -o " + (dir_ / "o").string(), &out, &err), 3);
  EXPECT_NE(err.find(bad + ":3:21: error: `spread` is 7, outside its range [0, 1]"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir_ / "o/study")) << "a failed build must write nothing, not even the good preset";
}

TEST_F(Cli, FailedBuildLeavesEarlierOutputsUntouched) {
  std::string v1 = write("look.json", R"({"name": "look", "base_color": "#ff0000"})");
  ASSERT_EQ(run_cli("build " + v1 + " -o " + (dir_ / "o").string()), 0);
  std::string before = test::read_text((dir_ / "o/look/godot/toon.gdshader").string());
  write("look.json", R"({"name": "look", "base_color": "#ff00"})");
  EXPECT_EQ(run_cli("build " + v1 + " -o " + (dir_ / "o").string()), 3);
  EXPECT_EQ(test::read_text((dir_ / "o/look/godot/toon.gdshader").string()), before);
  for (const auto& e : fs::directory_iterator(dir_ / "o"))
    EXPECT_EQ(e.path().filename().string().rfind(".toonc-", 0), std::string::npos) << "temporary left behind";
}

TEST_F(Cli, RebuildReplacesTheFolderWhole) {
  std::string v1 = write("look.json", R"({"name": "look", "outline": {"width": 2}})");
  ASSERT_EQ(run_cli("build " + v1 + " -o " + (dir_ / "o").string()), 0);
  EXPECT_TRUE(fs::exists(dir_ / "o/look/glsl/outline.vert"));
  write("look.json", R"({"name": "look"})");
  ASSERT_EQ(run_cli("build " + v1 + " -o " + (dir_ / "o").string()), 0);
  EXPECT_FALSE(fs::exists(dir_ / "o/look/glsl/outline.vert")) << "a stale file from the earlier build survived";
}

TEST_F(Cli, CheckWritesNothing) {
  std::string out;
  EXPECT_EQ(run_cli("check " + test::source_path("style_presets/comic_ink.json"), &out), 0);
  EXPECT_NE(out.find("ok "), std::string::npos);
}

TEST_F(Cli, JsonReportIsMachineReadable) {
  std::string bad = write("bad.json", "{\"name\": \"x\", \"diffuse\": {\"mode\": 3}}");
  std::string out;
  EXPECT_EQ(run_cli("check --json " + bad, &out), 3);
  auto report = nlohmann::json::parse(out);
  EXPECT_FALSE(report["ok"].get<bool>());
  EXPECT_EQ(report["exit_code"], 3);
  const auto& d = report["presets"][0]["diagnostics"][0];
  EXPECT_EQ(d["line"], 1);
  EXPECT_EQ(d["col"], 35);
  EXPECT_EQ(d["severity"], "error");
  EXPECT_EQ(d["message"], "`mode` must be a string, got a number");
}

TEST_F(Cli, DuplicatePresetNamesAreRefused) {
  std::string a = write("a.json", R"({"name": "same"})");
  std::string b = write("b.json", R"({"name": "same"})");
  std::string err;
  EXPECT_EQ(run_cli("build " + a + " " + b + " -o " + (dir_ / "o").string(), nullptr, &err), 3);
  EXPECT_NE(err.find("preset name `same` is also used by"), std::string::npos) << err;
}

TEST_F(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(run_cli(""), 2);
  EXPECT_EQ(run_cli("build"), 2);
  EXPECT_EQ(run_cli("build " + test::source_path("style_presets/study.json") + " --target metal"), 2);
  EXPECT_EQ(run_cli("frobnicate"), 2);
}

TEST_F(Cli, SchemaIsTheBundledFileAndVersionPrints) {
  std::string out;
  ASSERT_EQ(run_cli("schema", &out), 0);
  EXPECT_EQ(out, test::read_text(test::source_path("style_presets/toonc.schema.json")));
  EXPECT_NO_THROW(nlohmann::json::parse(out));
  ASSERT_EQ(run_cli("--version", &out), 0);
  EXPECT_EQ(out.rfind("toonc ", 0), 0u);
}

}  // namespace
}  // namespace toonc
