// Golden files: the emitted text of each preset in tests/golden/inputs/ is checked in under
// tests/golden/expected/<name>/. A change to any emitted byte fails here until the expected
// files are regenerated on purpose:
//   TOONC_UPDATE_GOLDEN=1 build/tests/toonc_tests --gtest_filter='*Golden*'
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include "pipeline/pipeline.h"
#include "test_support.h"

namespace toonc {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> golden_inputs() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(test::source_path("tests/golden/inputs")))
    if (e.path().extension() == ".json") out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// The first line where two texts differ, for a readable failure.
std::string first_difference(const std::string& expected, const std::string& actual) {
  std::istringstream e(expected), a(actual);
  std::string le, la;
  for (int line = 1;; ++line) {
    bool more_e = static_cast<bool>(std::getline(e, le));
    bool more_a = static_cast<bool>(std::getline(a, la));
    if (!more_e && !more_a) return "texts differ only in trailing bytes";
    if (le != la || more_e != more_a)
      return "line " + std::to_string(line) + ":\n  expected: " + (more_e ? le : "<end>") + "\n  actual:   " + (more_a ? la : "<end>");
  }
}

class Golden : public ::testing::TestWithParam<std::string> {};

TEST_P(Golden, EmittedTextMatchesCheckedInFiles) {
  const bool update = std::getenv("TOONC_UPDATE_GOLDEN") != nullptr;
  BuildOptions options;
  options.validate = true;
  BuildResult r = compile_preset_file(test::source_path("tests/golden/inputs/" + GetParam()), options);
  ASSERT_TRUE(r.preset_ok && r.shaders_ok) << r.diagnostics.format();

  fs::path dir = test::source_path("tests/golden/expected/" + r.style.name);
  std::map<std::string, std::string> actual;
  for (const auto& f : r.files) actual[f.path] = f.text;
  actual["manifest.json"] = r.manifest_json;

  if (update) {
    fs::remove_all(dir);
    for (const auto& [path, text] : actual) {
      fs::create_directories((dir / path).parent_path());
      std::ofstream(dir / path, std::ios::binary) << text;
    }
    GTEST_SKIP() << "updated " << dir;  // an update run asserts nothing
  }

  std::set<std::string> expected_files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) expected_files.insert(fs::relative(e.path(), dir).string());
  for (const auto& [path, text] : actual) {
    EXPECT_TRUE(expected_files.count(path)) << path << " is emitted but has no golden file";
    if (!expected_files.count(path)) continue;
    std::string expected = test::read_text((dir / path).string());
    EXPECT_TRUE(expected == text) << r.style.name << "/" << path << " drifted from its golden file, "
                                  << first_difference(expected, text);
    expected_files.erase(path);
  }
  for (const auto& missing : expected_files) ADD_FAILURE() << missing << " has a golden file but is no longer emitted";
}

INSTANTIATE_TEST_SUITE_P(Inputs, Golden, ::testing::ValuesIn(golden_inputs()),
                         [](const auto& info) { return fs::path(info.param).stem().string(); });

}  // namespace
}  // namespace toonc
