// The preset's JSON Schema (draft 2020-12), generated from the field table
// (style/preset_fields.h): what `toonc schema` prints and style_presets/toonc.schema.json holds
// (a test fails when the committed file drifts). It states every rule of the reader that JSON
// Schema can express; docs/preset.md#editor-completion-schema lists the few it cannot.
#pragma once

#include <string>

namespace toonc {

// The schema as text: two-space indented JSON and a final newline.
std::string preset_schema_text();

// The `$id` of the preset schema and of the scene schema: a JSON file whose `$id` is one of these
// is a toonc schema, not a preset (`toonc build looks/*.json` skips it with a note).
inline constexpr const char* kPresetSchemaId = "https://toonc.dev/schema/preset-1.json";
inline constexpr const char* kSceneSchemaId = "https://toonc.dev/schema/scene-1.json";

// True when the file at `path` is one of toonc's own schemas (by its `$id`).
bool is_toonc_schema_file(const std::string& path);

}  // namespace toonc
