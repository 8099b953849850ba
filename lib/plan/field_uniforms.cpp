#include "plan/field_uniforms.h"

#include <algorithm>

namespace toonc {
namespace {

std::string filled(std::string_view text, const UniformFill& fill) {
  std::string out(text);
  size_t at = out.find("{}");
  if (at != std::string::npos) out.replace(at, 2, fill.band ? std::to_string(fill.band) : fill.unit);
  return out;
}

// The row's path as a pointer into the preset: "*" becomes the band's array index.
std::string preset_pointer(std::string_view path, const UniformFill& fill) {
  std::string out(path);
  size_t star = out.find('*');
  if (star != std::string::npos) out.replace(star, 1, std::to_string(fill.band - 1));
  return out;
}

UniformSpec spec_of(const FieldDef& row, UniformType type, std::vector<double> value, const UniformFill& fill) {
  const FieldUniform& u = row.uniform;
  UniformSpec spec;
  spec.name = filled(u.name, fill);
  spec.type = type;
  spec.value = std::move(value);
  if (type == UniformType::Float) {
    spec.min = u.own_hint ? u.hint_min : row.min;
    spec.max = u.own_hint ? u.hint_max : row.max;
    if (u.hint_grows) spec.max = std::max(spec.max, spec.value[0]);
    spec.whole = row.type == FieldType::Integer;
  }
  spec.comment = filled(u.comment, fill);
  spec.feature = std::string(u.feature);
  spec.preset_field = preset_pointer(row.path, fill);
  return spec;
}

}  // namespace

UniformSpec field_uniform(const FieldDef& row, double value, const UniformFill& fill) {
  return spec_of(row, UniformType::Float, {value}, fill);
}

UniformSpec field_uniform(const FieldDef& row, const Color& value, const UniformFill& fill) {
  return spec_of(row, UniformType::Color, {value.r, value.g, value.b}, fill);
}

UniformSpec field_uniform(std::string_view path, double value, const UniformFill& fill) {
  return field_uniform(preset_field(path), value, fill);
}

UniformSpec field_uniform(std::string_view path, const Color& value, const UniformFill& fill) {
  return field_uniform(preset_field(path), value, fill);
}

const FieldDef& variant_row(std::string_view path, std::string_view value) {
  for (const FieldDef& f : preset_fields())
    if (f.path == path && f.variant && is_one_of(f.when.values, value)) return f;
  return preset_field(path);
}

}  // namespace toonc
