// Godot resource uids: the text encoding is Godot's own (ResourceUID::id_to_text), every
// emitted reference to a shader or material carries the uid its target declares, and the
// values are stable and distinct across files and presets.
#include <gtest/gtest.h>

#include <regex>
#include <set>

#include "emit/godot/godot_uid.h"
#include "pipeline/pipeline.h"
#include "test_support.h"

namespace toonc {
namespace {

// Godot's text_to_id, written from its definition: base 34 over "a".."y", "0".."8".
int64_t text_to_id(const std::string& text) {
  uint64_t id = 0;
  for (size_t i = 6; i < text.size(); ++i) {
    char c = text[i];
    id = id * 34 + (c >= 'a' && c <= 'z' ? uint64_t(c - 'a') : uint64_t(c - '0' + 25));
  }
  return int64_t(id & 0x7FFFFFFFFFFFFFFFull);
}

TEST(GodotUid, TextEncodingIsGodots) {
  EXPECT_EQ(godot_uid_text(0x7FFFFFFFFFFFFFFFLL), "uid://d4n4ub6itg400");  // the example in Godot's source
  EXPECT_EQ(godot_uid_text(0), "uid://a");
  EXPECT_EQ(godot_uid_text(34), "uid://ba");
  for (int64_t id : {1LL, 33LL, 1234567890123LL, 0x1234567890ABCDELL})
    EXPECT_EQ(text_to_id(godot_uid_text(id)), id) << id;
}

TEST(GodotUid, EveryReferenceCarriesTheUidItsTargetDeclares) {
  BuildOptions options;
  options.validate = false;
  std::set<std::string> all;
  for (const char* preset : {"comic_ink", "study_edges", "anime_cel"}) {
    BuildResult r = compile_preset_file(test::source_path(std::string("style_presets/") + preset + ".json"), options);
    ASSERT_TRUE(r.preset_ok) << r.diagnostics.format();
    std::map<std::string, std::string> declared;  // folder path -> uid text
    for (const auto& f : r.files) {
      if (f.kind == "uid") {
        ASSERT_EQ(f.path.substr(f.path.size() - 4), ".uid");
        declared[f.path.substr(0, f.path.size() - 4)] = f.text.substr(0, f.text.size() - 1);
        EXPECT_EQ(f.text.back(), '\n');
      }
      std::smatch m;
      static const std::regex header(R"re(^\[gd_(?:resource|scene) [^\]]* uid="(uid://[a-y0-8]+)"\]$)re");
      if (f.kind == "material" || f.kind == "scene") {
        std::string first = f.text.substr(0, f.text.find('\n'));
        ASSERT_TRUE(std::regex_match(first, m, header)) << f.path << ": " << first;
        declared[f.path] = m[1];
      }
    }
    for (const auto& f : r.files)
      if (f.is_godot_shader()) {
        EXPECT_TRUE(declared.count(f.path)) << f.path << " has no .uid";
      }
    static const std::regex ext(R"re(\[ext_resource type="(\w+)"(?: uid="([^"]+)")? path="([^"]+)")re");
    int references = 0;
    for (const auto& f : r.files) {
      if (f.kind != "material" && f.kind != "scene") continue;
      for (std::sregex_iterator it(f.text.begin(), f.text.end(), ext), end; it != end; ++it) {
        std::string target = (std::filesystem::path(f.path).parent_path() / (*it)[3].str()).lexically_normal().generic_string();
        if ((*it)[1] == "Texture2D") {  // an imported PNG: its uid is Godot's, in the .import
          EXPECT_FALSE((*it)[2].matched) << f.path;
          continue;
        }
        ASSERT_TRUE(declared.count(target)) << f.path << " names " << target;
        EXPECT_EQ((*it)[2].str(), declared[target]) << f.path << " -> " << target;
        ++references;
      }
    }
    EXPECT_GT(references, 0) << preset;
    for (const auto& [path, uid] : declared) EXPECT_TRUE(all.insert(uid).second) << uid << " used twice";
  }
}

}  // namespace
}  // namespace toonc
