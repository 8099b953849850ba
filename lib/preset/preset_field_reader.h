// FieldReader driven by the preset's field table (style/preset_fields.h): a section's key list,
// each field's type, range, default and mode rules come from its rows, so the section readers
// only say where each value goes in the style model.
#pragma once

#include <string>
#include <string_view>

#include "preset/field_reader.h"
#include "style/preset_fields.h"

namespace toonc {

class PresetFieldReader : protected FieldReader {
 public:
  using FieldReader::FieldReader;

 protected:
  // Unknown keys, fields given outside their mode, and required fields that are missing, for
  // the section at `pointer` whose table path is `section` (they differ inside arrays).
  void check_section(const json& obj, const std::string& pointer, std::string_view section) {
    check_keys(obj, pointer, child_keys(section));
    for (const FieldDef* f : child_fields(section)) {
      std::string key(field_key(f->path));
      const json* v = member(obj, key);
      if (!v && f->required && holds(f->when) && holds(f->when_also)) error(pointer, missing_message(*f, pointer));
      if (v && !f->variant) check_applies(*f, *v, json_pointer_append(pointer, key));
    }
  }

  // The value of `path`, range-checked against the row that applies; the table default when absent.
  double number(const json& obj, const std::string& pointer, std::string_view path) {
    const FieldDef& f = applicable_row(path);
    std::string key(field_key(path));
    double v = FieldReader::number(obj, pointer, key, f.number, f.min, f.max);
    if (member(obj, key) && v == 0 && !f.zero_refused.empty() && holds(f.zero_refused))
      error(json_pointer_append(pointer, key), std::string(f.zero_refused.message));
    return v;
  }

  int integer(const json& obj, const std::string& pointer, std::string_view path) {
    const FieldDef& f = applicable_row(path);
    std::string key(field_key(path));
    int v = FieldReader::integer(obj, pointer, key, static_cast<int>(f.number), static_cast<int>(f.min),
                                 static_cast<int>(f.max));
    if (f.power_of_two && member(obj, key) && (v & (v - 1)) != 0)
      error(json_pointer_append(pointer, key), "`" + key + "` must be a power of two, got " + std::to_string(v));
    return v;
  }

  bool boolean(const json& obj, const std::string& pointer, std::string_view path) {
    return FieldReader::boolean(obj, pointer, std::string(field_key(path)), preset_field(path).number != 0);
  }

  // The index of the value among the row's choices: the style model's enum value.
  int choice(const json& obj, const std::string& pointer, std::string_view path) {
    const FieldDef& f = preset_field(path);
    std::vector<std::string> choices;
    for (std::string_view c : split_choices(f.choices)) choices.emplace_back(c);
    int fallback = 0;
    while (choices[static_cast<size_t>(fallback)] != f.text) ++fallback;
    return FieldReader::choice(obj, pointer, std::string(field_key(path)), choices, fallback);
  }

  std::string text(const json& obj, const std::string& pointer, std::string_view path) {
    return string_value(obj, pointer, std::string(field_key(path)), std::string(preset_field(path).text));
  }

  void color(const json& obj, const std::string& pointer, std::string_view path, Color& out) {
    FieldReader::color(obj, pointer, std::string(field_key(path)), out);
  }

  // Whether `c` holds for this document: the field it names, or its default when absent (or
  // not one of its choices, which is reported where that field is read), is one of its values.
  bool holds(const FieldCondition& c) {
    if (c.empty()) return true;
    return is_one_of(c.values, current_value(preset_field(c.field), c.field));
  }

 private:
  // The row's message; "{}" in it is the array index of the object (band rows).
  static std::string missing_message(const FieldDef& f, const std::string& pointer) {
    std::string message(f.required_message);
    size_t at = message.find("{}");
    if (at != std::string::npos) message.replace(at, 2, pointer.substr(pointer.rfind('/') + 1));
    return message;
  }

  void check_applies(const FieldDef& f, const json& value, const std::string& pointer) {
    for (const FieldCondition* c : {&f.when, &f.when_also}) {
      if (holds(*c)) continue;
      if (c->only_value.empty()) {
        key_error(pointer, std::string(c->message));
      } else if (value.is_string() && value.get<std::string>() == c->only_value) {
        error(pointer, std::string(c->message));
      }
      return;  // one rule per field is enough to say it does not belong here
    }
  }

  const FieldDef& applicable_row(std::string_view path) {
    for (const FieldDef& f : preset_fields())
      if (f.path == path && (!f.variant || holds(f.when))) return f;
    return preset_field(path);
  }

  std::string current_value(const FieldDef& f, std::string_view path) {
    json::json_pointer pointer{std::string(path)};
    const json& root = doc_.root();
    if (!root.is_object() || !root.contains(pointer)) return default_text(f);
    const json& v = root.at(pointer);
    if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
    if (!v.is_string()) return default_text(f);
    std::string s = v.get<std::string>();
    if (f.type == FieldType::Choice && !is_one_of(f.choices, s)) return default_text(f);
    return s;
  }
};

}  // namespace toonc
