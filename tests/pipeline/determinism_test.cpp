// The same preset gives byte-identical files, in memory and on disk.
#include <gtest/gtest.h>

#include <filesystem>

#include "pipeline/output_writer.h"
#include "pipeline/pipeline.h"
#include "test_support.h"

namespace toonc {
namespace {

namespace fs = std::filesystem;

std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = test::read_text(e.path().string());
  return out;
}

TEST(Determinism, EveryBundledPresetBuildsIdenticallyTwice) {
  for (const auto& preset : test::bundled_presets()) {
    BuildResult a = compile_preset_file(preset, BuildOptions{});
    BuildResult b = compile_preset_file(preset, BuildOptions{});
    ASSERT_EQ(a.files.size(), b.files.size()) << preset;
    for (size_t i = 0; i < a.files.size(); ++i) {
      EXPECT_EQ(a.files[i].text, b.files[i].text) << preset << " " << a.files[i].path;
      for (size_t s = 0; s < a.files[i].stages.size(); ++s)
        EXPECT_EQ(a.files[i].stages[s].spirv, b.files[i].stages[s].spirv) << a.files[i].path;
    }
    EXPECT_EQ(a.manifest_json, b.manifest_json) << preset;
    ASSERT_EQ(a.binaries.size(), b.binaries.size());
    for (size_t i = 0; i < a.binaries.size(); ++i) EXPECT_EQ(a.binaries[i].bytes, b.binaries[i].bytes);
  }
}

TEST(Determinism, OnDiskOutputIsIdenticalAcrossBuildsAndFolders) {
  fs::path root = fs::temp_directory_path() / ("toonc_det_" + std::to_string(::getpid()));
  fs::remove_all(root);
  std::vector<BuildResult> results;
  for (const auto& preset : test::bundled_presets()) results.push_back(compile_preset_file(preset, BuildOptions{}));
  std::vector<const BuildResult*> ptrs;
  for (const auto& r : results) ptrs.push_back(&r);
  ASSERT_EQ(write_outputs(ptrs, (root / "a").string()), "");
  ASSERT_EQ(write_outputs(ptrs, (root / "b").string()), "");
  EXPECT_EQ(tree(root / "a"), tree(root / "b"));
  // A manifest never records where it was written.
  for (const auto& [path, text] : tree(root / "a")) EXPECT_EQ(text.find(root.string()), std::string::npos) << path;
  fs::remove_all(root);
}

}  // namespace
}  // namespace toonc
