// Reflection: the resources a SPIR-V module declares, read with SPIRV-Cross. Used to check
// that the GLSL and HLSL versions of a shader agree, to fill uniform blocks by name in the
// renderer, and to list bindings in the manifest. The data types are shader_interface/reflection.h.
#pragma once

#include "shader_interface/reflection.h"

namespace toonc {

Reflection reflect_spirv(const std::vector<uint32_t>& spirv);

// Differences between two reflections ("binding 1 `ToonMaterial` member `rim_color`: offset 16
// in glsl, 32 in hlsl"); empty when they agree on names, kinds, sets, bindings, member names,
// types, offsets and array sizes, and stage interface locations and types.
std::vector<std::string> compare_reflections(const Reflection& a, const char* a_name,
                                             const Reflection& b, const char* b_name);

}  // namespace toonc
