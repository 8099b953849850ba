#include "emit/glsl/glsl_writer.h"

#include <algorithm>

#include "emit/edges_emit.h"
#include "emit/shader_context.h"
#include "emit/uniform_blocks.h"
#include "validate/spirv_stages.h"

namespace toonc {
namespace {

const TargetTraits kTraits{Target::Glsl, "glsl", shading::Language::Glsl, false};

// `layout(set = 0, binding = N) uniform texture2D name;` and its sampler, for one resource.
std::string texture_lines(const ResourceSpec& r) {
  std::string out = "layout(set = 0, binding = " + std::to_string(r.binding) + ") uniform texture2D " + r.name + ";\n";
  if (!r.sampler.empty())
    out += "layout(set = 0, binding = " + std::to_string(r.sampler_binding) + ") uniform sampler " + r.sampler + ";\n";
  return out;
}

// The sampled textures of a geometry pass, each with its comment and its block, a blank line after each.
std::string texture_declarations(const PassPlan& pass) {
  std::string out;
  for (const auto& r : pass.resources) {
    if (r.is_block()) continue;
    out += "// " + r.comment + "\n" + texture_lines(r);
    if (!r.block.empty()) out += print_block(r.block, r.block_binding, r.block_members, glsl_block_syntax()) + "\n";
    out += "\n";
  }
  return without_last_newline(out);
}

// The edge pass's screen textures (texelFetch, no sampler); the dilation program reads only the
// scene color here and declares the mask beside its own source function.
std::string edge_textures(const PassPlan& pass, bool dilate_program) {
  std::string out = "// The frame the scene passes left, read texel by texel (texelFetch; no sampler, no filtering).\n";
  for (const auto& r : pass.resources) {
    if (r.is_block() || r.id == ResourceId::EdgeMask) continue;
    if (dilate_program && r.id != ResourceId::SceneColor) continue;
    std::string decl = texture_lines(r);
    decl.pop_back();
    out += decl + std::string(15 - std::min<size_t>(14, r.name.size() + 1), ' ') + "// " + r.comment + "\n";
  }
  return without_last_newline(out);
}

void set_pass_values(TemplateContext& ctx, const PassPlan& pass, const Plan& plan, const shading::Library& helpers) {
  ctx.values["frame_block"] = frame_block(pass, glsl_block_syntax());
  ctx.values["material_block"] = material_block(pass, glsl_block_syntax(), plan.baked);
  std::string textures = pass.kind == PassKind::Edges ? "" : texture_declarations(pass);
  ctx.set_flag("texture_declarations", !textures.empty());
  ctx.values["texture_declarations"] = textures;
  set_pass_maps(ctx, plan, pass, kTraits, helpers);
}

// The edge pass's values for the detection program (edges.frag) or the dilation program
// (edges_dilate.frag): GLSL splits the work in two programs, so each renders the edge library
// with only its own half.
void set_edge_program_values(TemplateContext& ctx, const Plan& plan, const PassPlan& pass, bool dilate_program) {
  TemplateContext program = ctx;
  program.set_flag("edges_detector", !dilate_program);
  program.set_flag("edges_dilate", dilate_program);
  if (dilate_program) {  // it reads the scene color and the mask only
    program.set_flag("edges_normal_buffer", false);
    program.set_flag("edges_depth", false);
  }
  set_edges_values(ctx, plan, kTraits, program);
  ctx.values["edge_textures"] = edge_textures(pass, dilate_program);
  ctx.values["edge_fetches"] = render_target_piece(kTraits, "edge_fetches", program);
  if (const ResourceSpec* mask = pass.resource(ResourceId::EdgeMask)) {
    std::string decl = texture_lines(*mask);
    ctx.values["edge_mask_declaration"] = without_last_newline(decl);
  }
}

EmittedFile stage_file(const TemplateContext& ctx, PassKind pass, const std::string& program, const char* stage) {
  EmittedFile f;
  f.language = Target::Glsl;
  f.pass = pass;
  std::string name = program + "." + stage;
  f.path = "glsl/" + name;
  std::string path = "templates/glsl/" + name;
  f.text = render_template(embedded_file(path), ctx, path);
  StageResult s;
  s.stage = std::string(stage) == "vert" ? "vertex" : "fragment";
  s.entry = "main";
  s.program = program;
  f.stages.push_back(std::move(s));
  return f;
}

class GlslBackend final : public Backend {
 public:
  Target target() const override { return Target::Glsl; }

  std::vector<EmittedFile> generate(const StyleModel&, const Plan& plan) const override {
    TemplateContext ctx = make_shader_context(plan, kTraits);
    shading::Library helpers = add_shading_library(ctx, kTraits, plan);
    std::vector<EmittedFile> files;
    for (const auto& pass : plan.passes) {
      set_pass_values(ctx, pass, plan, helpers);
      std::string program = pass_name(pass.kind);
      if (pass.kind == PassKind::Edges) set_edge_program_values(ctx, plan, pass, false);
      for (const char* stage : {"vert", "frag"}) files.push_back(stage_file(ctx, pass.kind, program, stage));
      if (pass.kind == PassKind::Edges && plan.has(Feature::EdgesDilate)) {  // the second program
        set_edge_program_values(ctx, plan, pass, true);
        files.push_back(stage_file(ctx, pass.kind, "edges_dilate", "frag"));
      }
    }
    return files;
  }

  std::vector<std::string> validate(EmittedFile& file, const ValidationContext& ctx) const override {
    return validate_spirv_file(file, SourceLanguage::Glsl, ctx);
  }

  void prepare_validation() const override { prepare_compiler(SourceLanguage::Glsl); }
};

}  // namespace

const Backend& glsl_backend() {
  static const GlslBackend backend;
  return backend;
}

}  // namespace toonc
