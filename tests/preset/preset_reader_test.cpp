// The preset reader: values, defaults, and every diagnostic with its position.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "preset/preset_reader.h"
#include "test_support.h"

namespace toonc {
namespace {

struct ReadResult {
  std::optional<StyleModel> model;
  Diagnostics diags;
  std::string text() const { return diags.format(); }
};

ReadResult read(const std::string& json) {
  ReadResult r;
  r.model = read_preset_text(json, "p.json", r.diags);
  return r;
}

TEST(PresetReader, MinimalPresetTakesDefaults) {
  auto r = read(R"({"name": "plain"})");
  ASSERT_TRUE(r.model) << r.text();
  EXPECT_EQ(r.model->name, "plain");
  EXPECT_EQ(r.model->diffuse.mode, BandMode::Step);
  EXPECT_DOUBLE_EQ(r.model->diffuse.threshold, 0.5);
  EXPECT_FALSE(r.model->specular.enabled);  // an absent section is off
  EXPECT_FALSE(r.model->rim.enabled);
  EXPECT_FALSE(r.model->outline.enabled);
  EXPECT_EQ(r.model->shadows, ShadowMode::After);
}

TEST(PresetReader, PresentSectionIsOnUnlessDisabled) {
  auto r = read(R"({"name": "a", "specular": {}, "rim": {"enabled": false}, "outline": {"width": 3}})");
  ASSERT_TRUE(r.model) << r.text();
  EXPECT_TRUE(r.model->specular.enabled);
  EXPECT_FALSE(r.model->rim.enabled);
  EXPECT_TRUE(r.model->outline.enabled);
  EXPECT_DOUBLE_EQ(r.model->outline.width, 3);
}

TEST(PresetReader, ColorsAsHexAndArrays) {
  auto r = read(R"({"name": "c", "base_color": "#FF8000", "shade_color": [0.25, 0.5, 1]})");
  ASSERT_TRUE(r.model) << r.text();
  EXPECT_DOUBLE_EQ(r.model->base_color.r, 1.0);
  EXPECT_NEAR(r.model->base_color.g, 128 / 255.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.model->base_color.b, 0.0);
  EXPECT_EQ(r.model->shade_color, (Color{0.25, 0.5, 1}));
}

TEST(PresetReader, BandsAndCurve) {
  auto bands = read(R"({"name": "b", "diffuse": {"mode": "bands", "bands": [
      {"threshold": 0.1, "color": "#101010"}, {"threshold": 0.6, "color": "#ffffff"}]}})");
  ASSERT_TRUE(bands.model) << bands.text();
  ASSERT_EQ(bands.model->diffuse.bands.size(), 2u);
  EXPECT_DOUBLE_EQ(bands.model->diffuse.bands[1].threshold, 0.6);

  auto curve = read(R"({"name": "k", "diffuse": {"mode": "curve", "curve": {
      "points": [[0, 0], [0.5, 0.2], [1, 1]], "log2_remap": true, "lut_size": 64}}})");
  ASSERT_TRUE(curve.model) << curve.text();
  EXPECT_TRUE(curve.model->diffuse.log2_remap);
  EXPECT_EQ(curve.model->diffuse.lut_size, 64);
  EXPECT_EQ(curve.model->diffuse.curve.size(), 3u);
}

TEST(PresetReader, SyntaxErrorIsPositioned) {
  auto r = read("{\n  \"name\": \"x\",\n  \"base_color\": #fff\n}");
  EXPECT_FALSE(r.model);
  ASSERT_EQ(r.diags.error_count(), 1);
  const auto& d = r.diags.all()[0];
  EXPECT_EQ(d.file, "p.json");
  EXPECT_EQ(d.pos.line, 3);
  EXPECT_EQ(d.pos.col, 17);
  EXPECT_NE(d.message.find("invalid JSON"), std::string::npos) << d.message;
}

TEST(PresetReader, UnknownFieldSuggestsTheNearName) {
  auto r = read("{\n  \"name\": \"x\",\n  \"specular\": {\"glos\": 3}\n}");
  EXPECT_FALSE(r.model);
  EXPECT_EQ(r.text(), "p.json:3:16: error: unknown field `glos` in `specular`; did you mean `gloss`?\n");
}

TEST(PresetReader, FarOffUnknownFieldGetsNoSuggestion) {
  auto r = read(R"({"name": "x", "$id": 1})");
  EXPECT_EQ(r.text(), "p.json:1:15: error: unknown field `$id` in the preset\n");
}

TEST(PresetReader, EveryErrorAtOnceInFileOrder) {
  auto r = read(
      "{\n"
      "  \"name\": \"bad name\",\n"
      "  \"base_color\": \"red\",\n"
      "  \"diffuse\": {\"mode\": \"stepped\", \"threshold\": 1.5},\n"
      "  \"rim\": {\"spread\": \"wide\"}\n"
      "}\n");
  EXPECT_FALSE(r.model);
  EXPECT_EQ(r.text(),
            "p.json:2:11: error: `name` must be an identifier ([A-Za-z_][A-Za-z0-9_]*, at most 64 characters, no `gl_` "
            "prefix or `__`, not a reserved word), got \"bad name\"\n"
            "p.json:3:17: error: `base_color` must be a color as \"#rrggbb\" or [r, g, b], got \"red\"\n"
            "p.json:4:23: error: `mode` is `stepped`; expected one of `step`, `bands`, `curve`\n"
            "p.json:4:47: error: `threshold` is 1.5, outside its range [0, 1]\n"
            "p.json:5:21: error: `spread` must be a number, got a string\n");
}

TEST(PresetReader, DuplicateKeyIsAnError) {
  auto r = read("{\"name\": \"a\", \"name\": \"b\"}");
  EXPECT_FALSE(r.model);
  EXPECT_EQ(r.text(), "p.json:1:15: error: key `name` is given twice in this object\n");
}

TEST(PresetReader, MissingNameAndNonObjectRoot) {
  EXPECT_EQ(read("{}").text(), "p.json:1:1: error: the preset has no `name` (an identifier such as \"anime_cel\")\n");
  EXPECT_EQ(read("[1]").text(), "p.json:1:1: error: a preset must be a JSON object, got an array\n");
}

TEST(PresetReader, NamesThatCouldInjectCodeAreRefused) {
  for (const char* name : {"a;b", "x\\ny", "void", "gl_Position", "a__b", "9lives", "fragment", ""}) {
    std::string json = std::string(R"({"name": ")") + name + "\"}";
    EXPECT_FALSE(read(json).model) << name;
  }
  EXPECT_TRUE(is_safe_identifier("anime_cel_2"));
  EXPECT_FALSE(is_safe_identifier(std::string(65, 'a')));
}

TEST(PresetReader, SchemaRefusesTheSameReservedNames) {
  auto schema = nlohmann::json::parse(test::read_text(test::source_path("style_presets/toonc.schema.json")));
  const auto& reserved = schema["properties"]["name"]["not"]["anyOf"][2]["enum"];
  ASSERT_GT(reserved.size(), 10u);
  for (const auto& word : reserved) EXPECT_FALSE(is_safe_identifier(word.get<std::string>())) << word;
}

TEST(PresetReader, BandThresholdsMustIncrease) {
  auto r = read(R"({"name": "b", "diffuse": {"mode": "bands", "bands": [
      {"threshold": 0.5, "color": "#101010"}, {"threshold": 0.5, "color": "#ffffff"}]}})");
  EXPECT_FALSE(r.model);
  EXPECT_NE(r.text().find("band thresholds must increase: 0.5 does not exceed the previous band's 0.5"),
            std::string::npos)
      << r.text();
}

TEST(PresetReader, BandsNeedBandsAndColors) {
  EXPECT_NE(read(R"({"name": "b", "diffuse": {"mode": "bands"}})").text().find("`bands` mode needs `bands`"),
            std::string::npos);
  auto r = read(R"({"name": "b", "diffuse": {"mode": "bands", "bands": [{"threshold": 0.2}]}})");
  EXPECT_NE(r.text().find("band 0 has no `color`"), std::string::npos) << r.text();
}

TEST(PresetReader, CurveMustCoverZeroToOneAndIncrease) {
  auto gap = read(R"({"name": "k", "diffuse": {"mode": "curve", "curve": {"points": [[0.1, 0], [1, 1]]}}})");
  EXPECT_NE(gap.text().find("the curve must cover [0, 1]"), std::string::npos) << gap.text();
  auto back = read(R"({"name": "k", "diffuse": {"mode": "curve", "curve": {"points": [[0, 0], [0.6, 1], [0.4, 1], [1, 1]]}}})");
  EXPECT_NE(back.text().find("curve x values must increase: 0.4 follows 0.6"), std::string::npos) << back.text();
  auto high = read(R"({"name": "k", "diffuse": {"mode": "curve", "curve": {"points": [[0, 0], [1, 2]]}}})");
  EXPECT_NE(high.text().find("curve y 2 is outside [0, 1]"), std::string::npos) << high.text();
}

TEST(PresetReader, FieldsOfAnotherModeAreErrors) {
  auto r = read(R"({"name": "m", "diffuse": {"mode": "curve", "threshold": 0.3,
      "curve": {"points": [[0, 0], [1, 1]]}, "feather_px": 2}})");
  EXPECT_FALSE(r.model);
  EXPECT_NE(r.text().find("`threshold` is used only when `mode` is \"step\""), std::string::npos) << r.text();
  EXPECT_NE(r.text().find("`feather_px` applies to the step and bands modes"), std::string::npos) << r.text();
  auto fade = read(R"({"name": "m", "outline": {"unit": "model", "width": 0.1, "fade_distance": 3}})");
  EXPECT_NE(fade.text().find("`fade_distance` applies only when `unit` is \"pixels\""), std::string::npos);
}

TEST(PresetReader, OutlineWidthRangeDependsOnUnit) {
  EXPECT_TRUE(read(R"({"name": "o", "outline": {"unit": "pixels", "width": 12}})").model);
  auto r = read(R"({"name": "o", "outline": {"unit": "model", "width": 12}})");
  EXPECT_NE(r.text().find("`width` is 12, outside its range [0, 1]"), std::string::npos) << r.text();
}

TEST(PresetReader, MissingFileIsReported) {
  Diagnostics d;
  EXPECT_FALSE(read_preset_file("/nonexistent/preset.json", d));
  EXPECT_EQ(d.format(), "/nonexistent/preset.json: error: the preset file does not exist\n");
}

}  // namespace
}  // namespace toonc
