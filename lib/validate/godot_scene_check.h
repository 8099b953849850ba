// Structure check of an emitted Godot text scene (.tscn), e.g. the edge pass's quad, with the
// Godot text reader of godot_text/godot_text_resource.h: syntax, format=3, load_steps, every
// ExtResource / SubResource declared, one root node; and every ext_resource emitted beside it.
// Messages are `path:line:col: error: text`.
#pragma once

#include <string>
#include <vector>

#include "emit/emitted_file.h"

namespace toonc {

// A material (.tres) is checked more lightly: its section headers, and that every ext_resource it
// names is emitted beside it (a shader in godot/, or a texture in textures/).
std::vector<std::string> check_godot_material(const EmittedFile& tres, const std::vector<EmittedFile>& files,
                                              const std::vector<BinaryFile>& binaries, const std::string& display);

std::vector<std::string> check_godot_scene(const EmittedFile& scene, const std::vector<EmittedFile>& files,
                                           const std::string& display);

}  // namespace toonc
