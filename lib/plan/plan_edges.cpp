#include "plan/plan_edges.h"

#include <cmath>

namespace toonc {
namespace {

UniformSpec edge_float(std::string name, double v, double min, double max, std::string comment, std::string feature,
                       std::string field) {
  return {std::move(name), UniformType::Float, {v}, min, max, std::move(comment), std::move(feature), std::move(field)};
}

// weight, tolerance and min_magnitude of one source, named edge_<source>_*.
void source_uniforms(const std::string& source, const EdgeSource& s, double max_magnitude, const std::string& unit,
                     std::vector<UniformSpec>& u) {
  std::string f = "edges." + source, field = "/edges/sources/" + source;
  u.push_back(edge_float("edge_" + source + "_weight", s.weight, 0, 1,
                         "strength of the lines this source draws (combined with the others by the combine rule)", f,
                         field + "/weight"));
  u.push_back(edge_float("edge_" + source + "_tolerance", s.tolerance, 0, max_magnitude,
                         "per-axis " + unit + " response below which an axis counts as no edge", f,
                         field + "/tolerance"));
  u.push_back(edge_float("edge_" + source + "_min_magnitude", s.min_magnitude, 0, max_magnitude,
                         "edge magnitude (" + unit + ") from which a line is drawn", f, field + "/min_magnitude"));
}

const char* gray_feature(EdgeGray g) {
  switch (g) {
    case EdgeGray::Lightness: return "edges.color.lightness";
    case EdgeGray::Average: return "edges.color.average";
    case EdgeGray::Bt601: return "edges.color.bt601";
    case EdgeGray::Bt709: return "edges.color.bt709";
  }
  return "edges.color.bt709";
}

}  // namespace

void plan_edges(const StyleModel& style, Plan& plan) {
  const EdgeStyle& e = style.edges;
  if (!e.enabled || !e.any_source()) return;
  PassPlan pass;
  pass.kind = PassKind::Edges;
  pass.material_block = "EdgesMaterial";
  plan.features.insert("edges");
  if (e.kernel == EdgeKernel::Roberts) plan.features.insert("edges.roberts");
  if (e.combine == EdgeCombine::Sum) plan.features.insert("edges.combine_sum");
  std::vector<UniformSpec> u;
  u.push_back({"edge_line_color", UniformType::Color, {e.line_color.r, e.line_color.g, e.line_color.b}, 0, 1,
               "color of the edge lines", "edges", "/edges/line/color"});
  u.push_back(edge_float("edge_opacity", e.opacity, 0, 1, "how much the line covers the scene (1 = solid ink)",
                         "edges", "/edges/line/opacity"));
  if (e.color.enabled) {
    plan.features.insert("edges.color");
    plan.features.insert(gray_feature(e.color.grayscale));
    source_uniforms("color", e.color, 16, "gray", u);
  }
  if (e.normal.enabled) {
    plan.features.insert("edges.normal");
    if (e.normal.mode == EdgeNormalMode::PerChannel) plan.features.insert("edges.normal.per_channel");
    source_uniforms("normal", e.normal, 32, "normal", u);
  }
  if (e.depth.enabled) {
    plan.features.insert("edges.depth");
    if (e.depth.scale_with_depth) plan.features.insert("edges.depth_scaled");
    if (e.grazing_mask) plan.features.insert("edges.grazing_mask");
    source_uniforms("depth", e.depth, 1000, e.depth.scale_with_depth ? "relative depth" : "view depth", u);
  }
  if (e.thickness_px > 1) {
    plan.features.insert("edges.dilate");
    size_t taps = edge_dilation_offsets(e.thickness_px).size();
    plan.notes.push_back("godot: " + std::to_string(e.thickness_px) + " px edge lines in one pass: the edge detector "
                         "runs at each of the " + std::to_string(taps) + " offsets of the dilation disc (" +
                         std::to_string(taps) + " detections per pixel); GLSL/HLSL use a second pass that reads " +
                         std::to_string(taps) + " mask texels per pixel instead");
    u.push_back(edge_float("edge_thickness_px", e.thickness_px, 1, 16,
                           "line width in pixels: the edge mask is dilated with a disc this wide", "edges.dilate",
                           "/edges/line/thickness_px"));
  }
  pass.uniforms = order_for_block(std::move(u));
  pass.resources.push_back(make_resource(ResourceId::SceneColor));
  if (edges_reads_normal(plan)) pass.resources.push_back(make_resource(ResourceId::SceneNormal));
  if (edges_reads_depth(plan)) pass.resources.push_back(make_resource(ResourceId::SceneDepth));
  if (plan.has("edges.dilate")) pass.resources.push_back(make_resource(ResourceId::EdgeMask));
  plan.passes.push_back(std::move(pass));
}

bool edges_reads_normal(const Plan& plan) { return plan.has("edges.normal") || plan.has("edges.grazing_mask"); }
bool edges_reads_depth(const Plan& plan) { return plan.has("edges.depth"); }

std::vector<std::string> edges_scene_problems(const EdgeStyle& e, const SceneModel& scene) {
  std::vector<std::string> out;
  if (!e.enabled) return out;
  bool needs_normal = e.normal.enabled || (e.depth.enabled && e.grazing_mask);
  if (needs_normal && !scene.normal_buffer)
    out.push_back("edges: the normal source and the grazing mask read the normal buffer, but the scene has none "
                  "(normal_buffer: false); leave them out or give the scene a normal buffer");
  if (e.depth.enabled && !scene.depth_buffer)
    out.push_back("edges: the depth source reads the depth buffer, but the scene has none (depth_buffer: false)");
  return out;
}

std::vector<std::pair<int, int>> edge_dilation_offsets(int thickness) {
  std::vector<std::pair<int, int>> out;
  double c = thickness % 2 == 0 ? 0.5 : 0.0, r = thickness / 2.0;
  int reach = thickness / 2 + 1;
  for (int j = -reach; j <= reach; ++j)
    for (int i = -reach; i <= reach; ++i)
      if ((i - c) * (i - c) + (j - c) * (j - c) <= r * r) out.push_back({i, j});
  return out;
}

}  // namespace toonc
