// The field table (style/preset_fields.h) and the files generated from it: the committed JSON
// Schema and the docs' field tables must be what the table generates now. Like the goldens, a
// deliberate change is written back with
//   TOONC_UPDATE_GOLDEN=1 build/tests/toonc_tests --gtest_filter='GeneratedFromFieldTable*'
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <set>

#include "plan/field_uniforms.h"
#include "preset/field_docs.h"
#include "preset/preset_reader.h"
#include "preset/preset_schema.h"
#include "style/preset_fields.h"
#include "test_support.h"

namespace toonc {
namespace {

// Compares `generated` with the committed file, or writes it there in an update run.
void expect_committed(const std::string& relative, const std::string& generated) {
  std::string path = test::source_path(relative);
  if (std::getenv("TOONC_UPDATE_GOLDEN")) {
    std::ofstream(path, std::ios::binary) << generated;
    GTEST_SKIP() << "updated " << relative;
  }
  EXPECT_TRUE(test::read_text(path) == generated)
      << relative << " is not what the field table generates; regenerate it (see the top of this file)";
}

TEST(GeneratedFromFieldTable, SchemaFileIsCurrent) {
  expect_committed("style_presets/toonc.schema.json", preset_schema_text());
}

TEST(GeneratedFromFieldTable, PresetDocTablesAreCurrent) {
  expect_committed("docs/preset.md", refresh_field_tables(test::read_text(test::source_path("docs/preset.md"))));
}

TEST(GeneratedFromFieldTable, HatchingDocTableIsCurrent) {
  expect_committed("docs/hatching.md", refresh_field_tables(test::read_text(test::source_path("docs/hatching.md"))));
}

TEST(FieldTable, EveryDefaultLiesInItsRangeAndChoices) {
  for (const FieldDef& f : preset_fields()) {
    if (f.type == FieldType::Number && !f.variant) {
      EXPECT_LE(f.min, f.number) << f.path;
      EXPECT_LE(f.number, f.max) << f.path;
    }
    if (f.type == FieldType::Choice) EXPECT_TRUE(is_one_of(f.choices, f.text)) << f.path;
    for (const FieldCondition* c : {&f.when, &f.when_also, &f.zero_refused}) {
      if (c->empty()) continue;
      const FieldDef* controller = find_preset_field(c->field);
      ASSERT_NE(controller, nullptr) << f.path << " depends on " << c->field << ", which is not a field";
      for (std::string_view v : split_choices(c->values))
        EXPECT_TRUE(controller->type != FieldType::Choice || is_one_of(controller->choices, v)) << f.path << ": " << v;
    }
  }
}

TEST(FieldTable, EveryFieldHasItsSectionAndADocSentence) {
  for (const FieldDef& f : preset_fields()) {
    EXPECT_FALSE(f.doc.empty()) << f.path;
    if (f.path.empty()) continue;
    std::string_view parent_path = field_parent(f.path);
    if (parent_path.ends_with("/*")) parent_path = field_parent(parent_path);  // an array item: the array's row
    const FieldDef* parent = find_preset_field(parent_path);
    ASSERT_NE(parent, nullptr) << f.path;
    EXPECT_TRUE(parent->type == FieldType::Section || parent->type == FieldType::Bands) << f.path;
  }
}

TEST(FieldTable, UniformNamesAreSafeAndUnique) {
  std::set<std::string> names;
  for (const FieldDef& f : preset_fields()) {
    if (f.uniform.empty() || (f.variant && names.count(std::string(f.uniform.name)))) continue;
    std::string name(f.uniform.name);
    if (name.find("{}") != std::string::npos) name.replace(name.find("{}"), 2, "1");
    EXPECT_TRUE(is_safe_identifier(name)) << name;
    EXPECT_TRUE(names.insert(std::string(f.uniform.name)).second) << name << " is the uniform of two fields";
  }
}

TEST(FieldTable, TheStyleModelTakesItsDefaultsFromTheTable) {
  StyleModel s;
  EXPECT_EQ(s.specular.gloss, preset_field("/specular/gloss").number);
  EXPECT_EQ(s.rim.shape, BandShape::Graded);  // "graded" is the table's default, unlike diffuse.shape
  EXPECT_EQ(s.diffuse.shape, BandShape::Flat);
  EXPECT_EQ(s.edges.normal.tolerance, preset_field("/edges/sources/normal/tolerance").number);
  EXPECT_EQ(s.hatching.source.kind, HatchSourceKind::ThresholdTexture);
  EXPECT_EQ(s.shade_color, (Color{0.35, 0.35, 0.45}));
}

TEST(FieldTable, AUniformTakesNameRangeAndCommentFromItsRow) {
  UniformSpec gloss = field_uniform("/specular/gloss", 300);
  EXPECT_EQ(gloss.name, "specular_gloss");
  EXPECT_EQ(gloss.max, 300);  // the inspector range grows to the value
  EXPECT_EQ(gloss.preset_field, "/specular/gloss");
  UniformSpec band = field_uniform("/diffuse/bands/*/threshold", 0.4, {.band = 2});
  EXPECT_EQ(band.name, "band_2_threshold");
  EXPECT_EQ(band.comment, "N.L where band 2 starts");
  EXPECT_EQ(band.preset_field, "/diffuse/bands/1/threshold");
  EXPECT_EQ(field_uniform(variant_row("/outline/width", "model"), 0.02).max, 1);
  EXPECT_EQ(field_uniform(variant_row("/outline/width", "pixels"), 2).max, 64);
}

TEST(FieldTable, ATableRowIsOneBlockOfTheGeneratedDocs) {
  std::string table = field_table_markdown("/specular");
  EXPECT_NE(table.find("| `gloss` |"), std::string::npos) << table;
  EXPECT_NE(table.find("number [0, 1000]"), std::string::npos) << table;
  EXPECT_NE(table.find("`specular_gloss` (inspector [0, max(256, value)])"), std::string::npos) << table;
  EXPECT_NE(field_table_markdown("/diffuse").find("`mode` is `\"step\"`"), std::string::npos);
}

TEST(PresetSchemaFile, IsRecognizedAndSkippedByBuild) {
  EXPECT_TRUE(is_toonc_schema_file(test::source_path("style_presets/toonc.schema.json")));
  EXPECT_TRUE(is_toonc_schema_file(test::source_path("style_presets/toonc.scene.schema.json")));
  EXPECT_FALSE(is_toonc_schema_file(test::source_path("style_presets/anime_cel.json")));
  // `toonc build looks/*.json` with the schema kept beside the presets, as docs/preset.md advises.
  std::string out, err;
  std::string dir = testing::TempDir() + "toonc_schema_skip";
  int code = test::run_cli("build " + test::source_path("style_presets/toonc.schema.json") + " " +
                               test::source_path("style_presets/flat_minimal.json") + " -o " + dir,
                           &out, &err);
  EXPECT_EQ(code, 0) << err;
  EXPECT_NE(err.find("toonc.schema.json is a toonc JSON Schema, not a preset; skipped"), std::string::npos) << err;
  EXPECT_NE(out.find("flat_minimal"), std::string::npos) << out;
}

}  // namespace
}  // namespace toonc
