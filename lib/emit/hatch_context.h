// Template flags and values of the hatching layer (templates/common/hatch_math.glsl and the
// hatch skeletons), derived from the plan's hatch features.
#pragma once

#include "emit/template.h"
#include "plan/plan.h"

namespace toonc {

// Sets `hatching_procedural`, `hatching_thresholds`, `hatch_texture`, `hatch_band_curve` and the
// value `hatch_band_lines` (bands mode: one line per band of the banded mask).
void add_hatch_flags(const Plan& plan, TemplateContext& ctx);

}  // namespace toonc
