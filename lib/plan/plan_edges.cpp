#include "plan/plan_edges.h"

#include <algorithm>
#include <cmath>

#include "plan/field_uniforms.h"

namespace toonc {
namespace {

// weight, tolerance and min_magnitude of one source, named edge_<source>_*.
// `unit` names what the source's response measures, in the uniforms' comments.
void source_uniforms(const std::string& source, const EdgeSource& s, const std::string& unit,
                     std::vector<UniformSpec>& u) {
  std::string field = "/edges/sources/" + source;
  UniformFill fill{.unit = unit};
  u.push_back(field_uniform(field + "/weight", s.weight, fill));
  u.push_back(field_uniform(field + "/tolerance", s.tolerance, fill));
  u.push_back(field_uniform(field + "/min_magnitude", s.min_magnitude, fill));
}

Feature gray_feature(EdgeGray g) {
  switch (g) {
    case EdgeGray::Lightness: return Feature::EdgesColorLightness;
    case EdgeGray::Average: return Feature::EdgesColorAverage;
    case EdgeGray::Bt601: return Feature::EdgesColorBt601;
    case EdgeGray::Bt709: return Feature::EdgesColorBt709;
  }
  return Feature::EdgesColorBt709;
}

// Not from the preset: the frame's supersampling (EdgeStyle::supersampling), which the host sets
// and the shaders need so that their taps and lines keep their size in the picture's pixels.
UniformSpec supersampling_uniform(int samples) {
  UniformSpec u;
  u.name = "edge_supersampling";
  u.value = {double(samples)};
  u.min = 1;
  u.max = std::max(4, samples);
  u.whole = true;
  u.comment = "samples per pixel along each axis of the frame this pass reads: 1, or N for a frame drawn N times "
              "larger and filtered down (anti-aliased lines); set by the host, not the preset";
  u.feature = "edges";
  return u;
}

}  // namespace

void plan_edges(const StyleModel& style, Plan& plan) {
  const EdgeStyle& e = style.edges;
  if (!e.has_pass()) return;
  PassPlan pass;
  pass.kind = PassKind::Edges;
  pass.material_block = "EdgesMaterial";
  plan.features.insert(Feature::Edges);
  if (e.kernel == EdgeKernel::Roberts) plan.features.insert(Feature::EdgesRoberts);
  if (e.combine == EdgeCombine::Sum) plan.features.insert(Feature::EdgesCombineSum);
  std::vector<UniformSpec> u;
  u.push_back(field_uniform("/edges/line/color", e.line_color));
  u.push_back(field_uniform("/edges/line/opacity", e.opacity));
  u.push_back(supersampling_uniform(e.supersampling));
  if (e.color.enabled) {
    plan.features.insert(Feature::EdgesColor);
    plan.features.insert(gray_feature(e.color.grayscale));
    source_uniforms("color", e.color, "gray", u);
  }
  if (e.normal.enabled) {
    plan.features.insert(Feature::EdgesNormal);
    if (e.normal.mode == EdgeNormalMode::PerChannel) plan.features.insert(Feature::EdgesNormalPerChannel);
    source_uniforms("normal", e.normal, "normal", u);
  }
  if (e.depth.enabled) {
    plan.features.insert(Feature::EdgesDepth);
    if (e.depth.scale_with_depth) plan.features.insert(Feature::EdgesDepthScaled);
    if (e.grazing_mask) plan.features.insert(Feature::EdgesGrazingMask);
    source_uniforms("depth", e.depth, e.depth.scale_with_depth ? "relative depth" : "view depth", u);
  }
  if (e.thickness_px > 1) {
    plan.features.insert(Feature::EdgesDilate);
    size_t taps = edge_dilation_offsets(e.thickness_px).size();
    plan.notes.push_back("godot: " + std::to_string(e.thickness_px) + " px edge lines in one pass: the edge detector "
                         "runs at each of the " + std::to_string(taps) + " offsets of the dilation disc (" +
                         std::to_string(taps) + " detections per pixel); GLSL/HLSL use a second pass that reads " +
                         std::to_string(taps) + " mask texels per pixel instead");
    u.push_back(field_uniform("/edges/line/thickness_px", e.thickness_px));
  }
  pass.uniforms = order_for_block(std::move(u));
  pass.resources.push_back(make_resource(ResourceId::SceneColor));
  if (edges_reads_normal(plan)) pass.resources.push_back(make_resource(ResourceId::SceneNormal));
  if (edges_reads_depth(plan)) pass.resources.push_back(make_resource(ResourceId::SceneDepth));
  if (plan.has(Feature::EdgesDilate)) pass.resources.push_back(make_resource(ResourceId::EdgeMask));
  plan.passes.push_back(std::move(pass));
}

bool edges_reads_normal(const Plan& plan) { return plan.has(Feature::EdgesNormal) || plan.has(Feature::EdgesGrazingMask); }
bool edges_reads_depth(const Plan& plan) { return plan.has(Feature::EdgesDepth); }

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
