// Reads a preset (JSON) into a StyleModel. Every problem in the file is reported at once, each
// at the position of the offending value, as `file:line:col: error: message`. Unknown fields
// are errors (with a suggestion), so a typo never silently falls back to a default.
#pragma once

#include <optional>
#include <set>
#include <string>

#include "diag/diagnostics.h"
#include "preset/hatching_section.h"
#include "style/style_model.h"

namespace toonc {

// `display_path` is what diagnostics print as the file name.
// `display_path` is also the folder a hatch texture path is resolved against.
std::optional<StyleModel> read_preset_text(const std::string& text, const std::string& display_path,
                                           Diagnostics& diags, const PresetReadOptions& options = {});
std::optional<StyleModel> read_preset_file(const std::string& path, Diagnostics& diags,
                                           const PresetReadOptions& options = {});

// True for [A-Za-z_][A-Za-z0-9_]{0,63} that is not a reserved word of GLSL, HLSL or Godot's
// shading language: the only preset strings that may reach shader code.
bool is_safe_identifier(const std::string& name);

// The words `name` may not take: keywords and built-ins of the three languages that a preset
// name could plausibly collide with (the JSON Schema lists them too).
const std::set<std::string>& reserved_words();

}  // namespace toonc
