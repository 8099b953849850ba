#include "emit/edges_emit.h"

#include "plan/plan_edges.h"

namespace toonc {
namespace {

std::string source_list(const Plan& plan) {
  std::vector<std::string> names;
  if (plan.has(Feature::EdgesColor)) names.push_back("color");
  if (plan.has(Feature::EdgesNormal)) names.push_back("normals");
  if (plan.has(Feature::EdgesDepth)) names.push_back("depth");
  std::string out;
  for (size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return out;
}

int thickness(const Plan& plan) {
  const PassPlan* pass = plan.pass(PassKind::Edges);
  for (const auto& u : pass->uniforms)
    if (u.name == "edge_thickness_px") return static_cast<int>(u.value[0]);
  return 1;
}

}  // namespace

void set_edges_values(TemplateContext& ctx, const Plan& plan, const TargetTraits& target,
                      const TemplateContext& library_flags) {
  ctx.values["edge_sources"] = source_list(plan);
  ctx.values["edge_thickness"] = std::to_string(thickness(plan));
  ctx.values["edge_math"] = write_common(target, plan, parse_common("edge_math.glsl", library_flags, plan));
}

}  // namespace toonc
