// Checks a Godot 4 `.gdshader` without a Godot engine:
//  - built-ins are used only in the stage functions that have them (no light-only built-in in
//    fragment(), no built-in at all in a helper function, where Godot does not expose them);
//  - the file starts with `shader_type spatial;` and uses only known render modes;
//  - everything outside the stage functions (uniforms and the shading library) compiles through
//    glslang as GLSL 450, with messages at the .gdshader's own line numbers.
// The real engine check is tools/godot-check (see docs/godot.md); this is the always-on part.
#pragma once

#include <string>
#include <vector>

namespace toonc {

std::vector<std::string> lint_godot_shader(const std::string& text, const std::string& display_path);

}  // namespace toonc
