// `toonc build` as a build system sees it: a no-op rebuild compiles nothing and touches no
// file, --force recompiles and still rewrites only what differs, -j gives the same bytes as
// -j1, and a build killed mid-write (TOONC_TEST_KILL_AT) is finished by the next one.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "test_support.h"

namespace toonc {
namespace {

namespace fs = std::filesystem;
using test::run_cli;

std::map<std::string, std::string> files_in(const fs::path& dir) {
  std::map<std::string, std::string> f;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() != ".toonc.lock")
      f[fs::relative(e.path(), dir).generic_string()] = test::read_text(e.path().string());
  return f;
}

std::map<std::string, int64_t> mtimes_in(const fs::path& dir) {
  std::map<std::string, int64_t> m;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    struct stat st;
    if (e.is_regular_file() && ::stat(e.path().c_str(), &st) == 0)
      m[fs::relative(e.path(), dir).generic_string()] = int64_t(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
  }
  return m;
}

class IncrementalCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("toonc_incremental_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(IncrementalCli, NoOpRebuildCompilesNothingAndTouchesNoFile) {
  fs::copy_file(test::source_path("style_presets/study_hatch.json"), dir_ / "study_hatch.json");
  std::string presets = (dir_ / "study_hatch.json").string() + " " + test::source_path("style_presets/flat_minimal.json");
  std::string out_dir = (dir_ / "out").string(), out;
  ASSERT_EQ(run_cli("build " + presets + " -o " + out_dir, &out), 0) << out;
  auto before = mtimes_in(dir_ / "out");
  auto bytes = files_in(dir_ / "out");

  ASSERT_EQ(run_cli("build " + presets + " -o " + out_dir, &out), 0) << out;
  EXPECT_NE(out.find("up to date " + out_dir + "/study_hatch/"), std::string::npos) << out;
  EXPECT_NE(out.find("up to date " + out_dir + "/flat_minimal/"), std::string::npos) << out;
  EXPECT_EQ(mtimes_in(dir_ / "out"), before);

  ASSERT_EQ(run_cli("build --force " + presets + " -o " + out_dir, &out), 0) << out;
  EXPECT_NE(out.find("wrote " + out_dir + "/study_hatch/"), std::string::npos) << out;
  EXPECT_EQ(mtimes_in(dir_ / "out"), before);  // recompiled, same bytes: nothing rewritten
  EXPECT_EQ(files_in(dir_ / "out"), bytes);

  // A changed input rebuilds that preset only.
  std::string text = test::read_text((dir_ / "study_hatch.json").string());
  text.replace(text.find("\"opacity\": 1.0"), 14, "\"opacity\": 0.8");
  std::ofstream(dir_ / "study_hatch.json", std::ios::binary) << text;
  ASSERT_EQ(run_cli("build " + presets + " -o " + out_dir, &out), 0) << out;
  EXPECT_NE(out.find("wrote " + out_dir + "/study_hatch/"), std::string::npos) << out;
  EXPECT_NE(out.find("up to date " + out_dir + "/flat_minimal/"), std::string::npos) << out;
  auto after = mtimes_in(dir_ / "out");
  EXPECT_NE(after["study_hatch/manifest.json"], before["study_hatch/manifest.json"]);
  EXPECT_EQ(after["study_hatch/textures/hatch_pattern.png"], before["study_hatch/textures/hatch_pattern.png"]);
  EXPECT_EQ(after["flat_minimal/manifest.json"], before["flat_minimal/manifest.json"]);

  // An edited output is noticed (its hash no longer matches the manifest) and rewritten.
  std::ofstream(dir_ / "out/flat_minimal/glsl/toon.frag", std::ios::app) << "// edited\n";
  ASSERT_EQ(run_cli("build " + presets + " -o " + out_dir, &out), 0) << out;
  EXPECT_NE(out.find("wrote " + out_dir + "/flat_minimal/"), std::string::npos) << out;
  EXPECT_EQ(test::read_text((dir_ / "out/flat_minimal/glsl/toon.frag").string()), bytes["flat_minimal/glsl/toon.frag"]);
}

TEST_F(IncrementalCli, EveryJobCountGivesTheSameBytes) {
  std::string presets;
  for (const char* p : {"comic_ink", "study_edges", "study_hatch", "flat_minimal"})
    presets += test::source_path(std::string("style_presets/") + p + ".json") + " ";
  std::string out;
  ASSERT_EQ(run_cli("build -j1 --cost " + presets + "-o " + (dir_ / "j1").string(), &out), 0) << out;
  ASSERT_EQ(run_cli("build -j3 --cost " + presets + "-o " + (dir_ / "j3").string(), &out), 0) << out;
  auto one = files_in(dir_ / "j1"), three = files_in(dir_ / "j3");
  EXPECT_GT(one.size(), 40u);
  EXPECT_TRUE(one == three) << "-j3 wrote other bytes than -j1";
  // The cost section is there only when asked for.
  EXPECT_NE(one["comic_ink/manifest.json"].find("\"cost\""), std::string::npos);
  ASSERT_EQ(run_cli("build -j2 " + presets + "-o " + (dir_ / "plain").string(), &out), 0) << out;
  EXPECT_EQ(files_in(dir_ / "plain")["comic_ink/manifest.json"].find("\"cost\""), std::string::npos);
  // One preset at -j2 prepares glslang on a second thread while it emits (validator_warmup.h).
  std::string comic = test::source_path("style_presets/comic_ink.json");
  ASSERT_EQ(run_cli("build -j1 --cost " + comic + " -o " + (dir_ / "one_j1").string(), &out), 0) << out;
  ASSERT_EQ(run_cli("build -j2 --cost " + comic + " -o " + (dir_ / "one_j2").string(), &out), 0) << out;
  EXPECT_TRUE(files_in(dir_ / "one_j1") == files_in(dir_ / "one_j2")) << "one preset at -j2 wrote other bytes";
}

// The no-op check reads the build record, the manifest's last member, without the rest
// (output_writer.cpp); a manifest laid out otherwise must still be read whole, and a "build"
// that is not the document's own must not be taken for its record.
TEST_F(IncrementalCli, AManifestLaidOutOtherwiseIsStillReadWhole) {
  std::string preset = test::source_path("style_presets/flat_minimal.json");
  std::string out_dir = (dir_ / "out").string(), out;
  fs::path manifest = dir_ / "out/flat_minimal/manifest.json";
  ASSERT_EQ(run_cli("build " + preset + " -o " + out_dir, &out), 0) << out;
  std::string original = test::read_text(manifest.string());
  auto doc = nlohmann::ordered_json::parse(original);

  // The record first, four-space indentation: still up to date.
  nlohmann::ordered_json reordered = {{"build", doc["build"]}};
  for (auto it = doc.begin(); it != doc.end(); ++it)
    if (it.key() != "build") reordered[it.key()] = it.value();
  std::ofstream(manifest, std::ios::binary | std::ios::trunc) << reordered.dump(4) << "\n";
  ASSERT_EQ(run_cli("build " + preset + " -o " + out_dir, &out), 0) << out;
  EXPECT_NE(out.find("up to date " + out_dir + "/flat_minimal/"), std::string::npos) << out;

  // The record moved into another member, last in the document and indented as the real one
  // would be: there is no record, so the preset is rebuilt and the manifest rewritten.
  const std::string member = "\n  \"build\": ";
  size_t at = original.rfind(member), close = original.rfind('}');
  ASSERT_NE(at, std::string::npos);
  std::string nested = original.substr(0, at) + "\n  \"notes_by_hand\": {" + member +
                       original.substr(at + member.size(), close - at - member.size()) + "}\n}\n";
  ASSERT_TRUE(nlohmann::json::accept(nested));
  std::ofstream(manifest, std::ios::binary | std::ios::trunc) << nested;
  ASSERT_EQ(run_cli("build " + preset + " -o " + out_dir, &out), 0) << out;
  EXPECT_NE(out.find("wrote " + out_dir + "/flat_minimal/"), std::string::npos) << out;
  EXPECT_EQ(test::read_text(manifest.string()), original);
}

TEST_F(IncrementalCli, TheNextBuildFinishesAKilledOne) {
  std::string preset = test::source_path("style_presets/study_hatch.json");
  std::string out;
  ASSERT_EQ(run_cli("build " + preset + " -o " + (dir_ / "reference").string(), &out), 0) << out;
  for (int step : {2, 16}) {  // while staging; among the renames after the journal
    fs::path target = dir_ / ("killed_" + std::to_string(step));
    ASSERT_EQ(run_cli("build " + preset + " --target glsl -o " + target.string(), &out), 0) << out;
    std::string cmd = "TOONC_TEST_KILL_AT=" + std::to_string(step) + " " + std::string(TOONC_CLI_PATH) + " build " +
                      preset + " -o " + target.string() + " >/dev/null 2>&1";
    int status = std::system(cmd.c_str());
    EXPECT_NE(status, 0) << "step " << step << " was not reached";
    std::string err;
    ASSERT_EQ(run_cli("build " + preset + " -o " + target.string(), &out, &err), 0) << out << err;
    EXPECT_EQ(files_in(target), files_in(dir_ / "reference")) << "step " << step;
  }
}

}  // namespace
}  // namespace toonc
