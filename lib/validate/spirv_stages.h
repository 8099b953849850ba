// The check of a target that compiles to SPIR-V (GLSL, HLSL): each stage of a file through
// glslang, spirv-val and SPIRV-Cross reflection; the material block each stage sees must hold
// exactly the plan's uniforms, in order; with ValidationContext::measure_cost, its cost after
// spirv-opt -O. The cross-check between targets is pipeline's (it needs every target's stages).
#pragma once

#include <string>
#include <vector>

#include "emit/backend.h"
#include "validate/glslang_compiler.h"

namespace toonc {

// Fills `file`'s stages (SPIR-V, reflection, validity, messages, cost) and returns every stage's
// messages, positioned at the file as it will be written.
std::vector<std::string> validate_spirv_file(EmittedFile& file, SourceLanguage language, const ValidationContext& ctx);

}  // namespace toonc
