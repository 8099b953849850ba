#include "emit/hlsl/hlsl_writer.h"

#include <algorithm>
#include <map>

#include "emit/edges_emit.h"
#include "emit/shader_context.h"
#include "emit/uniform_blocks.h"
#include "validate/spirv_stages.h"

namespace toonc {
namespace {

const TargetTraits kTraits{Target::Hlsl, "hlsl", shading::Language::Hlsl, false, nullptr, "input."};

std::string block_open(const std::string& name, int binding) {
  std::string b = std::to_string(binding);
  return "[[vk::binding(" + b + ", 0)]] cbuffer " + name + " : register(b" + b + ") {\n";
}

std::string type_name(const std::string& glsl_type) {
  static const std::map<std::string, std::string> kTypes = {
      {"float", "float"}, {"vec3", "float3"}, {"vec4", "float4"}, {"ivec4", "int4"}, {"mat4", "float4x4"}};
  return kTypes.at(glsl_type);
}

std::string vec3_value(const std::vector<double>& v) { return "float3" + format_vec3(v).substr(4); }

const BlockSyntax kSyntax{block_open, type_name, vec3_value, "static const "};

std::string binding_prefix(int binding) { return "[[vk::binding(" + std::to_string(binding) + ", 0)]] "; }

std::string texture_declarations(const PassPlan& pass) {
  std::string out;
  for (const auto& r : pass.resources) {
    if (r.is_block()) continue;
    std::string b = std::to_string(r.binding);
    out += "// " + r.comment + "\n" + binding_prefix(r.binding) + "Texture2D " + r.name + " : register(t" + b + ");\n";
    if (!r.sampler.empty())
      out += binding_prefix(r.sampler_binding) + "SamplerState " + r.sampler + " : register(s" +
             std::to_string(r.sampler_binding) + ");\n";
    if (!r.block.empty()) out += print_block(r.block, r.block_binding, r.block_members, kSyntax) + "\n";
    out += "\n";
  }
  return without_last_newline(out);
}

// The edge pass's screen textures, read with Load (no sampler), the dilation mask included: both
// programs live in one file.
std::string edge_textures(const PassPlan& pass) {
  std::string out = "// The frame the scene passes left, read texel by texel (Load; no sampler, no filtering).\n";
  for (const auto& r : pass.resources) {
    if (r.is_block()) continue;
    std::string decl = r.name + " : register(t" + std::to_string(r.binding) + ");";
    decl.resize(std::max<size_t>(decl.size() + 1, 30), ' ');
    out += binding_prefix(r.binding) + "Texture2D<float4> " + decl + "// " + r.comment + "\n";
  }
  return without_last_newline(out);
}

class HlslBackend final : public Backend {
 public:
  Target target() const override { return Target::Hlsl; }

  std::vector<EmittedFile> generate(const StyleModel&, const Plan& plan) const override {
    TemplateContext ctx = make_shader_context(plan, kTraits);
    shading::Library helpers = add_shading_library(ctx, kTraits, plan);
    return emit_module_per_pass(plan, kTraits, ctx, helpers, "pixel", hlsl_entry, [&](const PassPlan& pass) {
      ctx.values["frame_block"] = frame_block(pass, kSyntax);
      ctx.values["material_block"] = material_block(pass, kSyntax, plan.baked);
      std::string textures = pass.kind == PassKind::Edges ? "" : texture_declarations(pass);
      ctx.set_flag("texture_declarations", !textures.empty());
      ctx.values["texture_declarations"] = textures;
      if (pass.kind == PassKind::Edges) ctx.values["edge_textures"] = edge_textures(pass);
    });
  }

  std::vector<std::string> validate(EmittedFile& file, const ValidationContext& ctx) const override {
    return validate_spirv_file(file, SourceLanguage::Hlsl, ctx);
  }

  void prepare_validation() const override { prepare_compiler(SourceLanguage::Hlsl); }
};

}  // namespace

std::string hlsl_entry(const std::string& program, const std::string& stage) {
  return program + (stage == "vertex" ? "_vs" : "_ps");
}

const Backend& hlsl_backend() {
  static const HlslBackend backend;
  return backend;
}

}  // namespace toonc
