// The edge lines in Godot: a preset's edges_quad.tscn instanced under the camera of the edges
// scene, in the same pack as the parity jobs. The web export has only the Compatibility
// renderer, where hint_normal_roughness_texture does not compile, so an edge shader that reads
// the normal buffer is replaced in the pack by its Compatibility variant (the same preset with
// the normal source and grazing mask left out, godot_engine/edges_variant.h); the lavapipe
// picture it is compared with is that variant's GLSL edge pass on the same scene.
#pragma once

#include <deque>
#include <string>

#include "godot_render/godot_project.h"

namespace toonc::godot_render {

struct EdgesOverlay {
  GodotRenderJob job;           // the edges scene, the toon material, edges_quad.tscn on the camera
  const BuildResult* compared = nullptr;  // the build whose GLSL edge pass is the lavapipe side
  bool variant = false;         // the pack holds the Compatibility variant of edges.gdshader
};

// False with *error when the preset has no edge pass, or only normal-buffer sources (nothing
// the Compatibility renderer can draw). `variants` owns the variant builds; `project` gets the
// replacement of <preset>/godot/edges.gdshader.
bool edges_overlay_job(const BuildResult& build, const render::Scene& scene, std::deque<BuildResult>* variants,
                       ProjectOptions* project, EdgesOverlay* out, std::string* error);

}  // namespace toonc::godot_render
