// The edge pass's screen textures in manifest.json's `textures` (docs/shader-interface.md,
// "Edge pass"): the host binds them, toonc only reads them.
#include <nlohmann/json.hpp>

#include "pipeline/pipeline.h"
#include "plan/plan_edges.h"

namespace toonc {

void add_edge_texture_entries(const BuildResult& result, nlohmann::ordered_json& out) {
  const Plan& plan = result.plan;
  if (!plan.pass(PassKind::Edges)) return;
  auto add = [&](const char* name, int binding, const char* what, const char* godot) {
    out.push_back({{"name", name}, {"pass", "edges"}, {"binding", binding}, {"supplied_by", "host"},
                   {"content", what}, {"read", "texelFetch / Load at clamped pixels, no sampler"}, {"godot", godot}});
  };
  add("scene_color", 2, "the frame's linear color (float target keeps HDR)", "hint_screen_texture");
  if (edges_reads_normal(plan))
    add("scene_normal", 3, "view-space normal * 0.5 + 0.5", "hint_normal_roughness_texture (Forward+ only)");
  if (edges_reads_depth(plan)) add("scene_depth", 4, "the depth buffer, NDC z in [0, 1]", "hint_depth_texture");
  if (plan.has("edges.dilate"))
    add("edge_mask", 5, "the detection pass's output, alpha = line mask (dilation pass only)",
        "none: Godot widens the lines in one pass");
}

}  // namespace toonc
