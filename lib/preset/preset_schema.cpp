#include "preset/preset_schema.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <string_view>
#include <vector>

#include "io/file_io.h"
#include "preset/preset_reader.h"
#include "style/preset_fields.h"

namespace toonc {
namespace {

using Json = nlohmann::ordered_json;

Json number_value(double v) {
  if (std::floor(v) == v && std::fabs(v) < 1e15) return static_cast<long long>(v);
  return v;
}

// "#rrggbb" when every channel is a whole byte, as artists write it; [r, g, b] otherwise.
Json color_value(const std::array<double, 3>& c) {
  static const char* digits = "0123456789abcdef";
  std::string hex = "#";
  for (double channel : c) {
    double byte = channel * 255;
    if (std::fabs(byte - std::round(byte)) > 1e-9) return Json::array({c[0], c[1], c[2]});
    int b = static_cast<int>(std::round(byte));
    hex += digits[b / 16], hex += digits[b % 16];
  }
  return hex;
}

// A condition's values as JSON: booleans for a Boolean field, strings otherwise.
Json condition_values(const FieldCondition& c) {
  bool boolean = preset_field(c.field).type == FieldType::Boolean;
  Json values = Json::array();
  for (std::string_view v : split_choices(c.values)) {
    if (boolean) values.push_back(v == "true");
    else values.push_back(std::string(v));
  }
  return values;
}

bool default_is_one_of(const FieldCondition& c) { return is_one_of(c.values, default_text(preset_field(c.field))); }

// The reader evaluates a condition on the value given, or on the default when absent; so
// "holds" needs the field present exactly when its default would not hold.
Json condition_holds(const FieldCondition& c) {
  std::string key(field_key(c.field));
  Json s = {{"properties", {{key, {{"enum", condition_values(c)}}}}}};
  if (!default_is_one_of(c)) s["required"] = Json::array({key});
  return s;
}

Json condition_fails(const FieldCondition& c) {
  std::string key(field_key(c.field));
  Json s = {{"properties", {{key, {{"not", {{"enum", condition_values(c)}}}}}}}};
  if (default_is_one_of(c)) s["required"] = Json::array({key});
  return s;
}

// `inner` applied to the object at `path`, seen from the section `anchor` above it.
Json nested(std::string_view anchor, std::string_view path, Json inner) {
  std::vector<std::string> parts;
  for (std::string_view p = path; p.size() > anchor.size(); p = field_parent(p)) parts.emplace_back(field_key(p));
  for (const std::string& part : parts) inner = {{"properties", {{part, std::move(inner)}}}};
  return inner;
}

Json if_then(Json condition, Json then) { return {{"if", std::move(condition)}, {"then", std::move(then)}}; }

// Every rule of `f` tied to a condition, stated at the section that holds the condition's field.
void add_condition_rules(const FieldDef& f, std::string_view anchor, Json& rules) {
  std::string key(field_key(f.path));
  std::string_view parent = field_parent(f.path);
  auto at_field = [&](Json inner) { return nested(anchor, parent, std::move(inner)); };
  for (const FieldCondition* c : {&f.when, &f.when_also}) {
    if (c->empty() || field_parent(c->field) != anchor) continue;
    if (f.variant) {
      Json range = {{"minimum", number_value(f.min)}, {"maximum", number_value(f.max)}};
      rules.push_back(if_then(condition_holds(*c), at_field({{"properties", {{key, range}}}})));
    } else if (!c->only_value.empty()) {
      Json refused = {{"not", {{"const", std::string(c->only_value)}}}};
      rules.push_back(if_then(condition_fails(*c), at_field({{"properties", {{key, refused}}}})));
    } else {
      rules.push_back(if_then(condition_fails(*c), at_field({{"not", {{"required", Json::array({key})}}}})));
      if (f.required) rules.push_back(if_then(condition_holds(*c), at_field({{"required", Json::array({key})}})));
    }
  }
  const FieldCondition& z = f.zero_refused;
  if (!z.empty() && field_parent(z.field) == anchor) {
    Json not_zero = {{"not", {{"const", 0}}}};
    rules.push_back(if_then(condition_holds(z), at_field({{"properties", {{key, not_zero}}}})));
  }
}

// A source object that says it is off.
Json source_off() { return {{"properties", {{"enabled", {{"const", false}}}}}, {"required", {"enabled"}}}; }

// The two rules between edge fields that the reader checks in code (preset/edges_section.cpp).
void add_edges_rules(Json& rules) {
  Json grazing = {{"properties", {{"grazing_mask", {{"const", true}}}}}, {"required", {"grazing_mask"}}};
  Json depth_on = {{"required", {"depth"}}, {"properties", {{"depth", {{"not", source_off()}}}}}};
  rules.push_back(if_then(grazing, {{"properties", {{"sources", depth_on}}}}));
  Json any_on = Json::array();
  for (const FieldDef* source : child_fields("/edges/sources")) {
    std::string key(field_key(source->path));
    any_on.push_back({{"required", {key}}, {"properties", {{key, {{"not", source_off()}}}}}});
  }
  FieldCondition enabled{.field = "/edges/enabled", .values = "true"};
  rules.push_back(if_then(condition_holds(enabled), {{"properties", {{"sources", {{"anyOf", any_on}}}}}}));
}

Json identifier_schema() {
  Json reserved = Json::array();
  for (const std::string& w : reserved_words()) reserved.push_back(w);
  return {{"type", "string"},
          {"pattern", "^[A-Za-z_][A-Za-z0-9_]{0,63}$"},
          {"not", {{"anyOf", {{{"pattern", "^gl_"}}, {{"pattern", "__"}}, {{"enum", reserved}}}}}}};
}

Json section_schema(std::string_view section);

Json points_schema(const FieldDef& f) {
  Json unit = {{"type", "number"}, {"minimum", 0}, {"maximum", 1}};
  Json point = {{"type", "array"}, {"minItems", 2}, {"maxItems", 2}, {"items", unit}};
  // The first x is 0, and some x is 1 (with x increasing, which JSON Schema cannot say, the last).
  return {{"type", "array"},
          {"minItems", number_value(f.min)},
          {"maxItems", number_value(f.max)},
          {"items", point},
          // In an allOf: beside `items`, `prefixItems` would exempt the first point from it.
          {"allOf", {{{"prefixItems", {{{"prefixItems", {{{"const", 0}}}}}}}}}},
          {"contains", {{"prefixItems", {{{"const", 1}}}}}}};
}

Json integer_schema(const FieldDef& f) {
  Json s = {{"type", "integer"}, {"minimum", number_value(f.min)}, {"maximum", number_value(f.max)}};
  if (f.power_of_two) {
    Json powers = Json::array();
    for (long long p = 1; p <= static_cast<long long>(f.max); p *= 2)
      if (p >= f.min) powers.push_back(p);
    s["enum"] = powers;
  }
  s["default"] = number_value(f.number);
  return s;
}

// The schema of the field at `path`; `rows` are its rows (several for a field with variants).
Json field_schema(std::string_view path, const std::vector<const FieldDef*>& rows) {
  const FieldDef& f = *rows.front();
  Json s = {{"description", std::string(f.doc)}};
  switch (f.type) {
    case FieldType::Section: s.update(section_schema(path)); break;
    case FieldType::Number: {
      double lo = f.min, hi = f.max;
      for (const FieldDef* r : rows) lo = std::min(lo, r->min), hi = std::max(hi, r->max);
      s.update(Json{{"type", "number"}, {"minimum", number_value(lo)}, {"maximum", number_value(hi)},
                    {"default", number_value(f.number)}});
      break;
    }
    case FieldType::Integer: s.update(integer_schema(f)); break;
    case FieldType::Boolean: s.update(Json{{"type", "boolean"}, {"default", f.number != 0}}); break;
    case FieldType::Choice: {
      Json choices = Json::array();
      for (std::string_view c : split_choices(f.choices)) choices.push_back(std::string(c));
      s.update(Json{{"enum", choices}, {"default", std::string(f.text)}});
      break;
    }
    case FieldType::Color: s.update(Json{{"$ref", "#/$defs/color"}}); break;
    case FieldType::Text:
      if (path == "/name") {
        s.update(identifier_schema());
      } else {
        s["type"] = "string";
        if (!f.text.empty()) s.update(Json{{"minLength", 1}, {"default", std::string(f.text)}});  // a default names something
      }
      break;
    case FieldType::Bands:
      s.update(Json{{"type", "array"}, {"minItems", number_value(f.min)}, {"maxItems", number_value(f.max)},
                    {"items", section_schema(std::string(path) + "/*")}});
      break;
    case FieldType::Points: s.update(points_schema(f)); break;
  }
  if (f.type == FieldType::Color && f.path.find('*') == std::string_view::npos && !f.required)
    s["default"] = color_value(f.color);
  return s;
}

Json section_schema(std::string_view section) {
  Json s = {{"type", "object"}, {"additionalProperties", false}};
  Json properties = Json::object(), required = Json::array(), rules = Json::array();
  std::vector<const FieldDef*> children = child_fields(section);
  for (size_t i = 0; i < children.size();) {
    std::vector<const FieldDef*> rows;
    for (std::string_view path = children[i]->path; i < children.size() && children[i]->path == path; ++i)
      rows.push_back(children[i]);
    std::string key(field_key(rows.front()->path));
    properties[key] = field_schema(rows.front()->path, rows);
    if (rows.front()->required && rows.front()->when.empty()) required.push_back(key);
  }
  for (const FieldDef& f : preset_fields()) add_condition_rules(f, section, rules);
  if (section == "/edges") add_edges_rules(rules);
  s["properties"] = properties;
  if (!required.empty()) s["required"] = required;
  if (!rules.empty()) s["allOf"] = rules;
  return s;
}

Json color_definition() {
  Json channel = {{"type", "number"}, {"minimum", 0}, {"maximum", 1}};
  return {{"description", "An sRGB color: \"#rrggbb\" or [r, g, b] with channels in [0, 1]."},
          {"oneOf",
           {{{"type", "string"}, {"pattern", "^#[0-9A-Fa-f]{6}$"}},
            {{"type", "array"}, {"items", channel}, {"minItems", 3}, {"maxItems", 3}}}}};
}

}  // namespace

std::string preset_schema_text() {
  Json schema = {{"$schema", "https://json-schema.org/draft/2020-12/schema"},
                 {"$id", kPresetSchemaId},
                 {"title", "toonc style preset"},
                 {"description", std::string(preset_field("").doc)},
                 {"$defs", {{"color", color_definition()}}}};
  schema.update(section_schema(""));
  return schema.dump(2) + "\n";
}

bool is_toonc_schema_file(const std::string& path) {
  std::string text;
  if (!read_file_text(path, &text) || text.find("\"$id\"") == std::string::npos) return false;
  Json doc = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!doc.is_object() || !doc.contains("$id") || !doc["$id"].is_string()) return false;
  std::string id = doc["$id"].get<std::string>();
  return id == kPresetSchemaId || id == kSceneSchemaId;
}

}  // namespace toonc
