#include "emit/hlsl/hlsl_writer.h"

#include "emit/edges_emit.h"
#include "emit/shader_context.h"
#include "emit/uniform_blocks.h"

namespace toonc {
std::vector<EmittedFile> write_hlsl(const Plan& plan) {
  TemplateContext ctx = make_shader_context(plan, Target::Hlsl);
  add_shading_library(ctx, Target::Hlsl);

  std::vector<EmittedFile> files;
  for (const auto& pass : plan.passes) {
    ctx.values["material_block"] = material_block(pass, Target::Hlsl, plan.baked);
    if (pass.kind == PassKind::Edges) set_edges_values(ctx, plan, Target::Hlsl, false);
    std::string name = pass_name(pass.kind);
    EmittedFile f;
    f.language = Target::Hlsl;
    f.pass = pass.kind;
    f.path = "hlsl/" + name + ".hlsl";
    std::string path = "templates/hlsl/" + name + ".hlsl";
    f.text = render_template(embedded_file(path), ctx, path);
    f.stages.push_back({"vertex", name + "_vs", {}, {}, false, {}});
    f.stages.push_back({"pixel", name + "_ps", {}, {}, false, {}});
    if (pass.kind == PassKind::Edges && plan.has("edges.dilate"))
      f.stages.push_back({"pixel", "edges_dilate_ps", {}, {}, false, {}});  // the dilation pass
    files.push_back(std::move(f));
  }
  return files;
}

}  // namespace toonc
