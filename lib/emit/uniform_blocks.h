// Uniform blocks as C-like shader text, printed from the plan's resources (plan/resources.h):
// the Frame block, the pass's material block (or, baked, its constants) and the blocks textures
// carry (the shadow map's `Shadow`). A target gives its spelling as a BlockSyntax; GLSL's is
// here because it is the shading library's own language (Godot's constants use it too).
#pragma once

#include <string>
#include <vector>

#include "plan/plan.h"

namespace toonc {

struct BlockSyntax {
  // The block's first line, through its `{` and newline.
  std::string (*block_open)(const std::string& name, int binding);
  // A member type, from its GLSL spelling ("mat4", "vec3", "float").
  std::string (*type_name)(const std::string& glsl_type);
  // A color constant's value, e.g. "vec3(1.0, 0.5, 0.25)".
  std::string (*vec3_value)(const std::vector<double>& v);
  const char* constant;  // "const " / "static const "
};

const BlockSyntax& glsl_block_syntax();

// `name { members };` with each member's comment after it; no trailing newline.
std::string print_block(const std::string& name, int binding, const std::vector<BlockMemberSpec>& members,
                        const BlockSyntax& syntax);
// The Frame block of `pass` with its comment line.
std::string frame_block(const PassPlan& pass, const BlockSyntax& syntax);
// The pass's material block; with `baked`, its uniforms as constants holding the preset's (linear)
// values: no block, nothing for the host to bind, and the compiler folds the math.
std::string material_block(const PassPlan& pass, const BlockSyntax& syntax, bool baked);
std::string baked_constants(const PassPlan& pass, const BlockSyntax& syntax);

}  // namespace toonc
