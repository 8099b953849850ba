// Resource declarations per target: the Frame block (one member list, printed for GLSL and
// HLSL) and each pass's material uniforms (a block for GLSL/HLSL, hinted uniforms for Godot).
#pragma once

#include <string>

#include "plan/plan.h"

namespace toonc {

std::string frame_block(Target target);
// With `baked`, the uniforms become constants holding the preset's (linear) values: no block,
// nothing for the host to bind, and the compiler folds the math.
std::string material_block(const PassPlan& pass, Target target, bool baked);
std::string godot_uniforms(const PassPlan& pass, bool baked);

}  // namespace toonc
