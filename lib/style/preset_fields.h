// The preset's field table: one row per field of a style preset, the single place where a
// field's JSON path, type, range, default, the mode it belongs to, the uniform it becomes and its
// documentation are written down. Everything else is derived from it:
//   - the style model's defaults (style/style_model.h, through style/field_defaults.h),
//   - the reader's key lists, type and range checks, defaults and mode rules (lib/preset/),
//   - the JSON Schema (`toonc schema`, style_presets/toonc.schema.json; lib/preset/preset_schema.cpp),
//   - the field tables of docs/preset.md and docs/hatching.md (lib/preset/field_docs.cpp),
//   - the plan's uniform specs: name, inspector range, comment, feature (lib/plan/plan.cpp).
// A drift test fails when a committed generated file no longer matches (tests/preset/).
//
// The rows (style/preset_fields.cpp) are in the order the preset and the docs present them;
// Godot's inspector follows it.
// What it does not hold: rules between fields that are not "this field applies only when that
// one has one of these values" (increasing band thresholds, a curve covering [0, 1], the grazing
// mask needing the depth source, at least one edge source on). Those stay in the reader's code,
// and the schema writer states the ones JSON Schema can express (preset_schema.cpp).
#pragma once

#include <array>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace toonc {

enum class FieldType {
  Section,  // an object of further fields
  Number,
  Integer,  // a number with no fractional part (256 and 256.0 alike, as JSON Schema's "integer")
  Boolean,
  Choice,   // one of `choices`
  Color,    // "#rrggbb" or [r, g, b], sRGB-encoded
  Text,
  Bands,    // diffuse.bands: an array of `min` to `max` objects, rows "<path>/*/..."
  Points,   // diffuse.curve.points: an array of `min` to `max` [x, y] pairs in [0, 1]
};

// "Holds while `field` (or its default, when absent) is one of `values`". `field` is an absolute
// path without wildcards; `values` is "a|b|c", in the spelling of the preset ("true"/"false" for
// booleans).
struct FieldCondition {
  std::string_view field;
  std::string_view values;
  std::string_view message;     // the reader's error when the rule is broken
  std::string_view only_value;  // when set, the rule restricts this one value of the field, not the field

  constexpr bool empty() const { return field.empty(); }
};

// The uniform a field becomes. "{}" in `name` and `comment` is filled by the plan: the band
// number in band rows, the response unit in edge source rows.
struct FieldUniform {
  std::string_view name;
  std::string_view feature;     // the plan feature that owns it (and that groups it in Godot's inspector)
  std::string_view comment;     // the one line printed above the uniform in every target
  bool own_hint = false;        // the inspector range is [hint_min, hint_max], not the field's range
  double hint_min = 0, hint_max = 0;
  bool hint_grows = false;      // ... and its upper end grows to the value when the value lies above it

  constexpr bool empty() const { return name.empty(); }
};

struct FieldDef {
  std::string_view path;           // JSON pointer; "*" stands for an array index
  FieldType type = FieldType::Number;
  std::string_view doc;            // the docs' and the schema's description
  double min = 0, max = 0;         // Number/Integer range (inclusive); Bands/Points item counts
  double number = 0;               // default of Number, Integer and Boolean (0 or 1)
  std::array<double, 3> color{};   // default of Color
  std::string_view text;           // default of Choice and Text
  std::string_view choices;        // Choice: "step|bands|curve", in the order of the style model's enum
  FieldCondition when{};           // the field applies only while this holds (mode-specific fields)
  FieldCondition when_also{};      // a second condition; both must hold
  bool variant = false;            // rows of one path: `when` picks the row (a range that depends on a unit)
  bool required = false;           // must be given (while `when` holds)
  std::string_view required_message;
  FieldCondition zero_refused{};   // 0 is refused while this holds: say "enabled": false instead
  bool power_of_two = false;       // Integer
  FieldUniform uniform{};
  bool doc_table = false;          // Section: the docs give it its own table
  std::string_view doc_default;    // the docs' default column, where the value alone would mislead
  std::string_view doc_becomes;    // the docs' "becomes" column, after the uniform's name
};

// Every row, in the table's order (style/preset_fields.cpp).
std::span<const FieldDef> preset_fields();

// The row of `path` (the first, for a field with variants); throws std::out_of_range for a path
// that is not in the table.
const FieldDef& preset_field(std::string_view path);

std::string_view field_key(std::string_view path);     // "/specular/gloss" -> "gloss"
std::string_view field_parent(std::string_view path);  // "/specular/gloss" -> "/specular"
std::vector<const FieldDef*> child_fields(std::string_view section);  // direct children, in table order
std::vector<std::string> child_keys(std::string_view section);        // their keys, each once
std::vector<std::string_view> split_choices(std::string_view choices);
bool is_one_of(std::string_view values, std::string_view value);      // `value` among "a|b|c"
// A document pointer with array indices as "*": "/diffuse/bands/2/color" -> "/diffuse/bands/*/color".
std::string table_path(std::string_view pointer);
const FieldDef* find_preset_field(std::string_view pointer);  // the first row for it, or nullptr
size_t field_order(const FieldDef& f);                        // its row number: the preset's order
// A Boolean, Choice or Text default as the preset spells it ("true", "step"); "" for others.
std::string default_text(const FieldDef& f);

}  // namespace toonc
