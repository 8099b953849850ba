// Stable Godot resource UIDs (Godot 4.4+): every emitted .gdshader gets a `<file>.uid` sidecar,
// every .tres/.tscn a `uid=` in its header, and every ext_resource that names one of them
// carries that uid, so a folder moved or renamed inside a project keeps its references and
// Godot neither regenerates the uids nor rewrites the files.
//
// The values are deterministic (a hash of the preset name and the file's path in the preset
// folder), written the way Godot's ResourceUID::id_to_text writes them: "uid://" and the
// 63-bit id in base 34, digits "abcdefghijklmnopqrstuvwxy012345678", most significant first;
// a sidecar holds that text and a newline (FileAccess::store_line). The hatch pattern's PNG gets
// none: an imported file's uid lives in the `.png.import` Godot writes, which toonc never touches,
// so its ext_resource is found by its (relative) path.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "emit/emitted_file.h"

namespace toonc {

// Godot's text form of a resource id (id >= 0).
std::string godot_uid_text(int64_t id);
// The id toonc gives `path` (relative to the preset folder) of preset `preset_name`.
int64_t godot_uid_for(const std::string& preset_name, const std::string& path);

// Adds the uids to the Godot files of one preset (headers, ext_resources) and appends the
// .gdshader.uid sidecars (kind "uid").
void add_godot_uids(const std::string& preset_name, std::vector<EmittedFile>& files);

// Problems with a sidecar's text (empty when it is one line "uid://..." that Godot reads back).
std::vector<std::string> check_godot_uid_file(const EmittedFile& sidecar, const std::string& display);

}  // namespace toonc
