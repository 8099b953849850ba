// The feature table (lib/plan/features.cpp) against its enum and the templates that test it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "plan/features.h"

namespace toonc {
namespace {

TEST(FeatureTable, RowsFollowTheEnumWithUniqueNames) {
  const auto& table = all_features();
  ASSERT_EQ(table.size(), static_cast<size_t>(Feature::kCount));
  std::set<std::string> flags;
  for (size_t i = 0; i < table.size(); ++i) {
    EXPECT_EQ(static_cast<size_t>(table[i].feature), i) << table[i].name;
    EXPECT_TRUE(flags.insert(feature_flag(table[i].feature)).second) << "two rows give the flag " << table[i].name;
    EXPECT_EQ(table[i].derived, !table[i].doc.empty()) << table[i].name << ": a derived row says what it means";
  }
}

TEST(FeatureTable, ListedNamesAreSortedAndLeaveDerivedOnesOut) {
  FeatureSet set;
  set.insert(Feature::Specular);
  set.insert(Feature::DiffuseStep);
  set.insert(Feature::AnyHardStep);
  EXPECT_EQ(set.listed_names(), (std::vector<std::string>{"diffuse.step", "specular"}));
}

// A row no template tests is a feature that switches nothing: the table and the templates agree.
TEST(FeatureTable, EveryRowIsTestedByATemplate) {
  std::set<std::string> tested;
  const std::regex section(R"(\{\{[#^/]([a-z0-9_]+)\}\})");
  for (const auto& entry : std::filesystem::recursive_directory_iterator(std::string(TOONC_SOURCE_DIR) + "/templates")) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    for (std::sregex_iterator it(s.begin(), s.end(), section), end; it != end; ++it) tested.insert((*it)[1]);
  }
  // Features that select code in C++ rather than in a template section (a whole pass or file,
  // a uniform set, a manifest entry) are listed here with where.
  const std::set<std::string> selected_in_code = {
      "outline", "hatching_layered", "edges",  // a pass of the plan: its own files (PassPlan)
      "hatching",                              // the hatch library is pasted in (add_shading_library)
      // a map's UV scale/offset: its four uniforms (field table) and its map_uv.glsl instance
      // (set_pass_maps in emit/shader_context.cpp)
      "maps_base_uv", "maps_shade_uv", "maps_normal_uv", "maps_control_uv", "maps_emission_uv",
  };
  for (const FeatureInfo& info : all_features()) {
    std::string flag = feature_flag(info.feature);
    if (selected_in_code.count(flag)) continue;
    EXPECT_TRUE(tested.count(flag)) << "no template tests {{#" << flag << "}} (feature " << info.name << ")";
  }
}

}  // namespace
}  // namespace toonc
