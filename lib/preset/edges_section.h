// Reads the preset's `edges` section (docs/preset.md, "edges") into an EdgeStyle.
#pragma once

#include <nlohmann/json.hpp>

#include "diag/diagnostics.h"
#include "preset/json_document.h"
#include "style/style_model.h"

namespace toonc {

// Reads root["edges"] when present; problems are reported at their position in `doc`.
void read_edges_section(const JsonDocument& doc, Diagnostics& diags, const nlohmann::json& root, EdgeStyle& out);

}  // namespace toonc
