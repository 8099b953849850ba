// Reads the preset's `hatching` section (docs/preset.md#hatching) into a HatchStyle. A texture
// path is resolved against the preset's folder and checked here (exists, decodes as PNG, a sane
// size), so a path that reaches the pipeline, the manifest or a .tres is always a checked one.
#pragma once

#include <nlohmann/json.hpp>

#include "diag/diagnostics.h"
#include "preset/json_document.h"
#include "style/hatch_style.h"

namespace toonc {

struct PresetReadOptions {
  // A hatch texture path may leave the preset's folder (`..`, absolute) only when this is set
  // (toonc build --allow-outside-paths).
  bool allow_outside_paths = false;
};

// `root` is the preset object; reports at the offending value's position in `doc`.
void read_hatching_section(const JsonDocument& doc, const nlohmann::json& root, const PresetReadOptions& options,
                           Diagnostics& diags, HatchStyle& out);

// Smallest and largest side a hatch texture may have, in texels.
constexpr int kMinHatchTextureSize = 8;
constexpr int kMaxHatchTextureSize = 4096;

}  // namespace toonc
