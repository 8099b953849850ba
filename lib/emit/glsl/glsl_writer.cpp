#include "emit/glsl/glsl_writer.h"

#include "emit/edges_emit.h"
#include "emit/shader_context.h"
#include "emit/uniform_blocks.h"

namespace toonc {

std::vector<EmittedFile> write_glsl(const Plan& plan) {
  TemplateContext ctx = make_shader_context(plan, Target::Glsl);
  add_shading_library(ctx, Target::Glsl);

  std::vector<EmittedFile> files;
  for (const auto& pass : plan.passes) {
    ctx.values["material_block"] = material_block(pass, Target::Glsl, plan.baked);
    if (pass.kind == PassKind::Edges) set_edges_values(ctx, plan, Target::Glsl, false);
    for (const char* stage : {"vert", "frag"}) {
      EmittedFile f;
      f.language = Target::Glsl;
      f.pass = pass.kind;
      std::string name = std::string(pass_name(pass.kind)) + "." + stage;
      f.path = "glsl/" + name;
      std::string path = "templates/glsl/" + name;
      f.text = render_template(embedded_file(path), ctx, path);
      StageResult s;
      s.stage = std::string(stage) == "vert" ? "vertex" : "fragment";
      s.entry = "main";
      f.stages.push_back(std::move(s));
      files.push_back(std::move(f));
    }
    if (pass.kind == PassKind::Edges)
      for (auto& f : glsl_edges_extra_files(ctx, plan)) files.push_back(std::move(f));  // the dilation pass
  }
  return files;
}

}  // namespace toonc
