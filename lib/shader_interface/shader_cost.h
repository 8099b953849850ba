// What a shader costs, read off its SPIR-V after `spirv-opt -O` (validate/cost.h measures it).
#pragma once

#include <cstdint>

namespace toonc {

struct ShaderCost {
  uint32_t module_instructions = 0;  // every instruction of the optimized module
  uint32_t code_instructions = 0;    // instructions inside function bodies
  uint32_t arithmetic = 0;           // float/int math, dot, matrix products, GLSL.std.450 calls, derivatives
  uint32_t texture_samples = 0;      // OpImageSample*, OpImageFetch, OpImageGather
  uint32_t branches = 0;             // conditional branches and switches
  bool optimized = false;            // spirv-opt succeeded (otherwise counts are of the input)
};

}  // namespace toonc
