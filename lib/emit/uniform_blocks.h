// Resource declarations per target: the Frame block (one member list, printed for GLSL and
// HLSL) and each pass's material uniforms (a block for GLSL/HLSL, hinted uniforms for Godot).
#pragma once

#include <string>

#include "plan/plan.h"

namespace toonc {

std::string frame_block(Target target);
std::string material_block(const PassPlan& pass, Target target);
std::string godot_uniforms(const PassPlan& pass);

}  // namespace toonc
