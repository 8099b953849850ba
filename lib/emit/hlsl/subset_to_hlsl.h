// Translates toonc's shading library from the GLSL subset it is written in (the part common to
// GLSL 450 and Godot's shading language) to HLSL. It renames types and intrinsics token by token
// and rewrites single-argument vector constructors as casts. Anything outside the subset (matrix
// types, textures, mod, atan, uniform declarations) throws: the library must stay translatable,
// and the message says which token broke that rule.
#pragma once

#include <string>

namespace toonc {

std::string subset_to_hlsl(const std::string& glsl, const std::string& source_name);

}  // namespace toonc
