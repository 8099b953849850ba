// HLSL (Shader Model 5.0+) backend: one file per pass with a vertex and a pixel entry point
// (hlsl_entry), declaring the same resources as the GLSL version. The shading library reaches it
// through subset_to_hlsl, so the math is never written twice.
#pragma once

#include <string>

#include "emit/backend.h"

namespace toonc {

const Backend& hlsl_backend();

// The entry point of one program's stage: "<program>_vs" / "<program>_ps" (toon_vs, edges_dilate_ps).
std::string hlsl_entry(const std::string& program, const std::string& stage);

}  // namespace toonc
