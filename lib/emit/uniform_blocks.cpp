#include "emit/uniform_blocks.h"

#include "emit/shader_context.h"

namespace toonc {
namespace {

std::string glsl_block_open(const std::string& name, int binding) {
  return "layout(std140, set = 0, binding = " + std::to_string(binding) + ") uniform " + name + " {\n";
}

std::string glsl_type_name(const std::string& glsl_type) { return glsl_type; }

}  // namespace

const BlockSyntax& glsl_block_syntax() {
  static const BlockSyntax syntax{glsl_block_open, glsl_type_name, format_vec3, "const "};
  return syntax;
}

std::string print_block(const std::string& name, int binding, const std::vector<BlockMemberSpec>& members,
                        const BlockSyntax& syntax) {
  std::string out = syntax.block_open(name, binding);
  for (const auto& m : members) {
    std::string decl = syntax.type_name(m.type) + " " + m.name;
    if (m.array_size) decl += "[" + std::to_string(m.array_size) + "]";
    out += "\t" + decl + ";" + (m.comment.empty() ? "" : "  // " + m.comment) + "\n";
  }
  return out + "};";
}

std::string frame_block(const PassPlan& pass, const BlockSyntax& syntax) {
  const ResourceSpec* frame = pass.resource(ResourceId::Frame);
  return "// " + frame->comment + "\n" + print_block(frame->name, frame->binding, frame->block_members, syntax);
}

// `const vec3 name = vec3(...);  // comment` in the target's spelling, with the linear value.
std::string baked_constants(const PassPlan& pass, const BlockSyntax& syntax) {
  std::string out = "// The look, baked from the preset (toonc build --bake): constants, not uniforms.\n";
  for (const auto& u : pass.uniforms) {
    std::vector<double> v = u.shader_value();
    bool color = u.type == UniformType::Color;
    std::string value = color ? syntax.vec3_value(v) : format_float(v[0]);
    out += std::string(syntax.constant) + syntax.type_name(color ? "vec3" : "float") + " " + u.name + " = " + value +
           ";  // " + uniform_comment(u) + "\n";
  }
  return without_last_newline(out);
}

std::string material_block(const PassPlan& pass, const BlockSyntax& syntax, bool baked) {
  const ResourceSpec* block = pass.resource(ResourceId::Material);
  if (baked || !block) return baked_constants(pass, syntax);
  std::vector<BlockMemberSpec> members;
  for (const auto& u : pass.uniforms)
    members.push_back({u.type == UniformType::Color ? "vec3" : "float", u.name, uniform_comment(u), 0});
  return "// " + block->comment + "\n" + print_block(block->name, block->binding, members, syntax);
}

}  // namespace toonc
