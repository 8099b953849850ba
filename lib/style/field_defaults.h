// The style model's defaults, looked up in the preset's field table (style/preset_fields.h) when
// a style is made: the table is the one place a default is written. A run-time lookup (a few
// microseconds per style) keeps the table out of every header, so editing a field's row or
// its doc sentence rebuilds the table's few users, not the whole library.
#pragma once

#include <array>
#include <string_view>

namespace toonc {

double field_default(std::string_view path);                      // Number, Integer, Boolean (0/1)
std::array<double, 3> field_default_color(std::string_view path);  // Color
int field_default_choice(std::string_view path);                  // Choice: the index among its choices

}  // namespace toonc
