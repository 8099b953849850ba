// What every target's skeleton shares: the feature flags, the shading library rendered for this
// plan, the header line, number formatting. The per-target writers add only their own pieces
// (resource declarations, texture access) and never decide which features exist.
#pragma once

#include <string>

#include "emit/template.h"
#include "plan/plan.h"

namespace toonc {

// Flags for templates: each plan feature with '.' turned to '_' (e.g. "diffuse_curve"), plus
// `shadow`, `any_feather`, `any_hard_step`, and the target's name (`godot`, `glsl`, `hlsl`).
// Target adaptations (Godot has no accumulate policy) are applied here, once.
TemplateContext make_shader_context(const Plan& plan, Target target);

// The common library pieces, rendered for `ctx`, in the GLSL subset (HLSL translates them).
std::string render_common(const std::string& file, const TemplateContext& ctx);

// Sets ctx's `helpers`, `lighting`, `host`, `outline_math` (the shading library, translated to
// HLSL for that target) and `frame_block`, the values every skeleton may use.
void add_shading_library(TemplateContext& ctx, Target target);

// A float as shader source: shortest round-trip, fixed notation, always with a '.'.
std::string format_float(double v);
// Three floats as "vec3(r, g, b)" (GLSL/Godot spelling).
std::string format_vec3(const std::vector<double>& v);

}  // namespace toonc
