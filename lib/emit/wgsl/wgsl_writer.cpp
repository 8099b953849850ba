#include "emit/wgsl/wgsl_writer.h"

#include <algorithm>
#include <map>

#include "emit/edges_emit.h"
#include "emit/shader_context.h"
#include "emit/uniform_blocks.h"

namespace toonc {
namespace {

// The variable a block is read through: `frame.viewport`, `material.band_threshold`,
// `shadow.view_to_shadow`.
std::string block_variable(const std::string& block) {
  if (block == "Frame") return "frame";
  if (block == "Shadow") return "shadow";
  return "material";
}

std::string uniform_spelling(const std::string& name, const Plan& plan) {
  for (const auto& pass : plan.passes)
    for (const auto& r : pass.resources) {
      std::string block = r.id == ResourceId::Frame ? "Frame" : r.block;
      for (const auto& m : r.block_members)
        if (m.name == name) return block_variable(block) + "." + name;
    }
  return plan.baked ? name : "material." + name;  // baked: a module-scope const of that name
}

const TargetTraits kTraits{Target::Wgsl, "wgsl", shading::Language::Wgsl, false, uniform_spelling, "in."};

std::string wgsl_type(const std::string& glsl_type) {
  static const std::map<std::string, std::string> kTypes = {
      {"float", "f32"}, {"vec3", "vec3f"}, {"vec4", "vec4f"}, {"ivec4", "vec4i"}, {"mat4", "mat4x4f"}};
  return kTypes.at(glsl_type);
}

std::string binding(int b) { return "@group(0) @binding(" + std::to_string(b) + ") "; }

// `struct Name { member: type,  // comment }` and the uniform variable that binds it.
std::string uniform_struct(const std::string& name, int b, const std::vector<BlockMemberSpec>& members) {
  std::string out = "struct " + name + " {\n";
  for (const auto& m : members) {
    std::string type = wgsl_type(m.type);
    if (m.array_size) type = "array<" + type + ", " + std::to_string(m.array_size) + ">";
    out += "\t" + m.name + ": " + type + "," + (m.comment.empty() ? "" : "  // " + m.comment) + "\n";
  }
  return out + "};\n" + binding(b) + "var<uniform> " + block_variable(name) + ": " + name + ";";
}

std::string frame_block(const PassPlan& pass) {
  const ResourceSpec* frame = pass.resource(ResourceId::Frame);
  return "// " + frame->comment + "\n" + uniform_struct(frame->name, frame->binding, frame->block_members);
}

std::string vec3_value(const std::vector<double>& v) {
  return "vec3f(" + format_float(v[0]) + ", " + format_float(v[1]) + ", " + format_float(v[2]) + ")";
}

std::string material_block(const PassPlan& pass, bool baked) {
  const ResourceSpec* block = pass.resource(ResourceId::Material);
  if (baked || !block) {
    std::string out = "// The look, baked from the preset (toonc build --bake): constants, not uniforms.\n";
    for (const auto& u : pass.uniforms) {
      std::vector<double> v = u.shader_value();
      bool color = u.type == UniformType::Color;
      out += "const " + u.name + ": " + (color ? "vec3f = " + vec3_value(v) : "f32 = " + format_float(v[0])) +
             ";  // " + uniform_comment(u) + "\n";
    }
    return without_last_newline(out);
  }
  std::vector<BlockMemberSpec> members;
  for (const auto& u : pass.uniforms)
    members.push_back({u.type == UniformType::Color ? "vec3" : "float", u.name, uniform_comment(u), 0});
  return "// " + block->comment + "\n" + uniform_struct(block->name, block->binding, members);
}

// A depth buffer is bound as a depth texture (textureLoad / textureSampleLevel give its f32).
bool is_depth(const ResourceSpec& r) { return r.id == ResourceId::ShadowMap || r.id == ResourceId::SceneDepth; }

std::string texture_line(const ResourceSpec& r) {
  return binding(r.binding) + "var " + r.name + ": " + (is_depth(r) ? "texture_depth_2d" : "texture_2d<f32>") + ";";
}

std::string texture_declarations(const PassPlan& pass) {
  std::string out;
  for (const auto& r : pass.resources) {
    if (r.is_block()) continue;
    out += "// " + r.comment + "\n" + texture_line(r) + "\n";
    if (!r.sampler.empty()) out += binding(r.sampler_binding) + "var " + r.sampler + ": sampler;\n";
    if (!r.block.empty()) out += uniform_struct(r.block, r.block_binding, r.block_members) + "\n";
    out += "\n";
  }
  return without_last_newline(out);
}

// The edge pass's screen textures, read texel by texel (textureLoad), the dilation mask included:
// both programs live in one module.
std::string edge_textures(const PassPlan& pass) {
  std::string out = "// The frame the scene passes left, read texel by texel (textureLoad; no sampler, no filtering).\n";
  for (const auto& r : pass.resources) {
    if (r.is_block()) continue;
    std::string decl = texture_line(r);
    decl.resize(std::max<size_t>(decl.size() + 1, 60), ' ');
    out += decl + "// " + r.comment + "\n";
  }
  return without_last_newline(out);
}

// Positioned messages for what a structural look can tell without a compiler: unbalanced
// brackets and missing entry points (Tint checks the rest: toonc wgsl-check).
std::vector<std::string> lint_wgsl(const EmittedFile& file, const std::string& display) {
  std::vector<std::string> out;
  std::vector<std::pair<char, std::pair<int, int>>> open;
  int line = 1, col = 1;
  bool comment = false;
  for (size_t i = 0; i < file.text.size(); ++i) {
    char c = file.text[i];
    if (c == '\n') {
      ++line, col = 1, comment = false;
      continue;
    }
    if (!comment && c == '/' && i + 1 < file.text.size() && file.text[i + 1] == '/') comment = true;
    if (!comment) {
      if (c == '(' || c == '{' || c == '[') open.push_back({c, {line, col}});
      if (c == ')' || c == '}' || c == ']') {
        char want = c == ')' ? '(' : c == '}' ? '{' : '[';
        if (open.empty() || open.back().first != want) {
          out.push_back(display + ":" + std::to_string(line) + ":" + std::to_string(col) + ": error: unbalanced `" + c + "`");
          return out;
        }
        open.pop_back();
      }
    }
    ++col;
  }
  if (!open.empty())
    out.push_back(display + ":" + std::to_string(open.back().second.first) + ":" +
                  std::to_string(open.back().second.second) + ": error: `" + open.back().first + "` is never closed");
  for (const auto& s : file.stages)
    if (file.text.find("fn " + s.entry + "(") == std::string::npos)
      out.push_back(display + ":1:1: error: no entry point `" + s.entry + "`");
  return out;
}

class WgslBackend final : public Backend {
 public:
  Target target() const override { return Target::Wgsl; }

  std::vector<EmittedFile> generate(const StyleModel&, const Plan& plan) const override {
    TemplateContext ctx = make_shader_context(plan, kTraits);
    shading::Library helpers = add_shading_library(ctx, kTraits, plan);
    // What the skeletons put before a uniform's name: baked, uniforms are module-scope constants.
    ctx.values["mat"] = plan.baked ? "" : "material.";
    ctx.values["hatch_texture"] = render_target_piece(kTraits, "hatch_texture", ctx);
    return emit_module_per_pass(plan, kTraits, ctx, helpers, "fragment", wgsl_entry, [&](const PassPlan& pass) {
      ctx.values["frame_block"] = frame_block(pass);
      ctx.values["material_block"] = material_block(pass, plan.baked);
      std::string textures = pass.kind == PassKind::Edges ? "" : texture_declarations(pass);
      ctx.set_flag("texture_declarations", !textures.empty());
      ctx.values["texture_declarations"] = textures;
      if (pass.kind == PassKind::Edges) ctx.values["edge_textures"] = edge_textures(pass);
    });
  }

  std::vector<std::string> validate(EmittedFile& file, const ValidationContext& ctx) const override {
    std::vector<std::string> messages = lint_wgsl(file, ctx.display_root + file.path);
    file.valid = messages.empty();
    for (auto& s : file.stages) {
      s.valid = file.valid;
      s.messages = messages;
      s.checked_by = "shading-library checker (lib/shading_lang), bracket and entry-point lint; Tint: toonc wgsl-check";
    }
    return messages;
  }
};

}  // namespace

std::string wgsl_entry(const std::string& program, const std::string& stage) {
  return program + (stage == "vertex" ? "_vs" : "_fs");
}

const Backend& wgsl_backend() {
  static const WgslBackend backend;
  return backend;
}

}  // namespace toonc
