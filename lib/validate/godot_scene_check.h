// Structure check of an emitted Godot text scene (.tscn), e.g. the edge pass's quad: section
// headers, load_steps, every ExtResource / SubResource reference declared, every ext_resource
// emitted beside it, exactly one root node. Messages are `path:line:col: error: text`.
#pragma once

#include <string>
#include <vector>

#include "emit/emitted_file.h"

namespace toonc {

std::vector<std::string> check_godot_scene(const EmittedFile& scene, const std::vector<EmittedFile>& files,
                                           const std::string& display);

}  // namespace toonc
