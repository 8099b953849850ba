#include "godot_render/godot_edges.h"

namespace toonc::godot_render {

bool edges_overlay_job(const BuildResult& build, const render::Scene& scene, std::deque<BuildResult>* variants,
                       ProjectOptions* project, EdgesOverlay* out, std::string* error) {
  if (!build.plan.pass(PassKind::Edges)) {
    *error = build.style.name + " has no edge pass";
    return false;
  }
  out->job.id = build.style.name + "." + scene.name + ".edges";
  out->job.build = &build;
  out->job.scene = scene;
  out->job.overlay = "godot/edges_quad.tscn";
  out->compared = &build;
  out->variant = build.style.edges.normal.enabled || build.style.edges.grazing_mask;
  if (!out->variant) return true;
  StyleModel variant = build.style;
  variant.edges.normal.enabled = false;
  variant.edges.grazing_mask = false;
  if (!variant.edges.any_source()) {
    *error = build.style.name + ": its edge lines read only the normal buffer, which needs Forward+";
    return false;
  }
  BuildOptions options;
  options.targets = {Target::Glsl, Target::Hlsl, Target::Godot};
  options.plan.scene = build.plan.scene;
  variants->push_back(compile_style(variant, build.style.name + " (Compatibility variant)", options));
  const BuildResult& v = variants->back();
  if (!v.shaders_ok) {
    *error = build.style.name + ": the Compatibility variant of its edge shaders did not validate";
    return false;
  }
  for (const auto& f : v.files) {
    if (f.language == Target::Godot && f.kind == "shader" && f.pass == PassKind::Edges)
      project->replacements.push_back({pack_path(build, f.path), f.text});
  }
  out->compared = &v;
  return true;
}

}  // namespace toonc::godot_render
