// What a shader costs, read off its SPIR-V after `spirv-opt -O` (SPIRV-Tools' performance
// passes, in process): instruction counts, arithmetic and texture samples. `toonc cost` and the
// manifest's `cost` section print these; docs/scene.md explains the comparison.
#pragma once

#include "shader_interface/shader_cost.h"
#include <vector>

namespace toonc {

ShaderCost measure_cost(const std::vector<uint32_t>& spirv);

}  // namespace toonc
