// The hatching layer's part of the plan (docs/preset.md#hatching, docs/shading-model.md#hatching):
// which hatch features a style needs, the hatch pass with its `HatchMaterial` uniforms, and the
// hatch texture. Called from make_plan.
#pragma once

#include <string>
#include <vector>

#include "plan/plan.h"

namespace toonc {

// Where the build writes the pattern (generated, or the preset's own PNG copied as is).
inline const char* const kHatchTexturePath = "textures/hatch_pattern.png";

// Whether the layer draws anything: ink with no opacity anywhere is a no-op.
bool hatching_draws(const HatchStyle& h);

// With hatching on, the hatch layer owns the received shadows (the study removed attenuation from
// its toon pass for this): returns `style` with the toon pass's shadows off, noting why.
StyleModel toon_style_under_hatching(const StyleModel& style, std::vector<std::string>& notes);

// Adds the hatch features and, for the layered mode, the hatch pass; for the folded mode, the hatch
// uniforms, pattern and received shadows join the toon pass instead. `received_shadows` is the
// style's shadow mode before the toon pass gave it up.
void plan_hatching(const StyleModel& style, ShadowMode received_shadows, Plan& plan);

// True when the plan's hatch pattern comes from a texture (generated or the preset's PNG).
bool hatch_uses_texture(const Plan& plan);

}  // namespace toonc
