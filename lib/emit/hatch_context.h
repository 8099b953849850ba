// Template values of the hatching layer (templates/common/hatch_math.glsl and the hatch
// skeletons); its flags are the plan's features (plan/features.h).
#pragma once

#include "emit/template.h"
#include "plan/plan.h"

namespace toonc {

// Sets `hatch_band_lines` (bands mode: one line per band of the banded mask).
void add_hatch_values(const Plan& plan, TemplateContext& ctx);

}  // namespace toonc
