// The edge pass's screen textures in manifest.json's `textures` (docs/shader-interface.md,
// "Edge pass"): the host binds them, toonc only reads them.
#include <nlohmann/json.hpp>

#include "pipeline/pipeline.h"

namespace toonc {

void add_edge_texture_entries(const BuildResult& result, nlohmann::ordered_json& out) {
  const PassPlan* pass = result.plan.pass(PassKind::Edges);
  if (!pass) return;
  auto add = [&](ResourceId id, const char* what, const char* godot) {
    const ResourceSpec* r = pass->resource(id);
    if (!r) return;
    out.push_back({{"name", r->name}, {"pass", pass_name(pass->kind)}, {"binding", r->binding},
                   {"supplied_by", source_name(r->source)}, {"content", what},
                   {"read", "texelFetch / Load at clamped pixels, no sampler"}, {"godot", godot}});
  };
  add(ResourceId::SceneColor, "the frame's linear color (float target keeps HDR)", "hint_screen_texture");
  add(ResourceId::SceneNormal, "view-space normal * 0.5 + 0.5", "hint_normal_roughness_texture (Forward+ only)");
  add(ResourceId::SceneDepth, "the depth buffer, NDC z in [0, 1]", "hint_depth_texture");
  add(ResourceId::EdgeMask, "the detection pass's output, alpha = line mask (dilation pass only)",
      "none: Godot widens the lines in one pass");
}

}  // namespace toonc
