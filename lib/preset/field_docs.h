// The field tables of the docs (docs/preset.md, docs/hatching.md), generated from the field
// table (style/preset_fields.h). A table sits between
//   <!-- toonc:fields SECTION -->  and  <!-- toonc:end -->
// where SECTION is a table path such as /specular or /diffuse/bands/*; a test regenerates every
// such block and fails when a committed doc drifts (TOONC_UPDATE_GOLDEN=1 rewrites it).
#pragma once

#include <string>
#include <string_view>

namespace toonc {

// The markdown table of the fields under `section` (sections with a table of their own are one
// row that points to it).
std::string field_table_markdown(std::string_view section);

// `markdown` with every generated block replaced by its current table.
std::string refresh_field_tables(const std::string& markdown);

}  // namespace toonc
