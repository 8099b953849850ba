// The uniform specs of the plan, made from the field table's rows (style/preset_fields.h): the
// name, inspector range, comment, owning feature and preset pointer of each uniform are the
// row's, so the plan only says which fields become uniforms and with what value.
#pragma once

#include <string>
#include <string_view>

#include "plan/plan.h"
#include "style/preset_fields.h"

namespace toonc {

// What a row's "{}" stands for: the band number (from 1) in band rows, which also picks the
// array element of the preset pointer, or an edge source's response unit.
struct UniformFill {
  int band = 0;
  std::string unit;
};

UniformSpec field_uniform(const FieldDef& row, double value, const UniformFill& fill = {});
UniformSpec field_uniform(const FieldDef& row, const Color& value, const UniformFill& fill = {});
// The same for the first row of `path`.
UniformSpec field_uniform(std::string_view path, double value, const UniformFill& fill = {});
UniformSpec field_uniform(std::string_view path, const Color& value, const UniformFill& fill = {});

// Of the rows of `path` whose range or comment depends on another field, the one for `value`
// of that field (outline width by unit, hatch scale by space).
const FieldDef& variant_row(std::string_view path, std::string_view value);

}  // namespace toonc
