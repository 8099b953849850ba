// Reads the preset's `maps` section (docs/preset.md#maps) into a MapsStyle. Every texture is
// checked here (preset/texture_file.h), so a map that reaches the plan, the manifest or a .tres
// is always a checked file whose bytes are in memory.
#pragma once

#include <nlohmann/json.hpp>

#include "diag/diagnostics.h"
#include "preset/hatching_section.h"
#include "preset/json_document.h"
#include "style/map_style.h"

namespace toonc {

void read_maps_section(const JsonDocument& doc, const nlohmann::json& root, const PresetReadOptions& options,
                       Diagnostics& diags, MapsStyle& out);

}  // namespace toonc
