#include "emit/edges_emit.h"

#include "plan/plan_edges.h"

namespace toonc {
namespace {

const char* kEdgeFeatures[] = {"edges", "edges.roberts", "edges.combine_sum", "edges.color", "edges.color.lightness",
                               "edges.color.average", "edges.color.bt601", "edges.color.bt709", "edges.normal",
                               "edges.normal.per_channel", "edges.depth", "edges.depth_scaled",
                               "edges.grazing_mask", "edges.dilate"};

std::string source_list(const Plan& plan) {
  std::vector<std::string> names;
  if (plan.has("edges.color")) names.push_back("color");
  if (plan.has("edges.normal")) names.push_back("normals");
  if (plan.has("edges.depth")) names.push_back("depth");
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

void add_edges_flags(TemplateContext& ctx, const Plan& plan) {
  for (const char* f : kEdgeFeatures) {
    std::string flag = f;
    for (char& c : flag)
      if (c == '.') c = '_';
    ctx.set_flag(flag, plan.has(f));
  }
  ctx.set_flag("edges_detector", true);
  ctx.set_flag("edges_one_pass_dilate", false);
  ctx.set_flag("edges_normal_buffer", edges_reads_normal(plan));
}

void set_edges_values(TemplateContext& ctx, const Plan& plan, const TargetTraits& target,
                      const TemplateContext& library_flags) {
  ctx.values["edge_sources"] = source_list(plan);
  ctx.values["edge_thickness"] = std::to_string(thickness(plan));
  ctx.values["edge_math"] = write_common(target, plan, parse_common("edge_math.glsl", library_flags, plan));
}

}  // namespace toonc
