// `toonc cost`: what each emitted GLSL/HLSL stage costs after spirv-opt -O, beside the same
// preset with every feature on (what an uber-shader would carry) and the study's hand-written
// shader (lib/pipeline/study_handwritten.frag). docs/scene.md shows a table.
#pragma once

#include <string>
#include <vector>

#include "pipeline/pipeline.h"

namespace toonc {

struct StageCostRow {
  std::string label;        // "glsl toon fragment"
  ShaderCost cost;
  uint32_t uniforms = 0;    // members of the stage's material block (0 when baked)
  uint32_t samplers = 0;    // textures the stage samples
};

std::vector<StageCostRow> stage_costs(const BuildResult& result);

// The preset with every optional feature switched on and no no-op parameters, the hatching
// layer and the edge pass (every source, dilated lines) included: the cost an uber-shader
// carries for this look.
StyleModel everything_on(const StyleModel& style);

// The hand-written study shader, compiled and measured the same way; throws std::runtime_error
// when it does not compile (it is the library's own data).
StageCostRow handwritten_study_cost();

std::string cost_table(const std::vector<StageCostRow>& preset, const std::vector<StageCostRow>& full,
                       const StageCostRow& study);

}  // namespace toonc
