// The edge lines in Godot: a preset's edges_quad.tscn instanced under the camera of the edges
// scene, in the same pack as the parity jobs. The web export has only the Compatibility
// renderer, where hint_normal_roughness_texture does not compile, so an edge shader that reads
// the normal buffer is replaced in the pack by its Compatibility variant (the same preset with
// the normal source and grazing mask left out, godot_engine/edges_variant.h).
//
// The comparison is fair by construction: Godot's edge shader reads the screen and depth
// textures Godot made (8-bit sRGB color and a 24-bit depth copy taken after the opaque pass,
// the outline hull's depth included), not lavapipe's float G-buffer. Two probe quads read those
// very textures back (same scene, same quad setup), the lavapipe edge pass of the same (variant)
// shaders runs on a G-buffer built from them, and its lines, drawn over Godot's frame without
// the quad, are the picture Godot's lines must match under toonc's rule (docs/godot.md).
//
// Anti-aliased lines (supersampled_edges_overlay_job): the same four pictures drawn `factor`
// times wider and taller by the preset scaled for it (scale_for_supersampling: the material's
// edge_supersampling, feathers and pixel outlines), compared there and box-filtered on the CPU
// to the picture's pixels, as `toonc render --aa` resolves its lavapipe and WebGPU frames; a
// fifth, the lines resolved in Godot by the emitted edges_resolve.gdshader, against that CPU
// resolve; and at factor 2 a sixth, measured: Godot's own scaling_3d_scale 2 (docs/godot.md).
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "compare/compare.h"
#include "compare/edges_check.h"
#include "godot_render/godot_project.h"
#include "godot_render/godot_render.h"

namespace toonc::godot_render {

// The most Viewport.scaling_3d_scale supersamples in Godot (its property's range ends there).
inline constexpr int kMaxGodotScaling3d = 2;

struct EdgesOverlay {
  GodotRenderJob job;           // the edges scene, the toon material, edges_quad.tscn on the camera
  const BuildResult* compared = nullptr;  // the build whose GLSL edge pass is the lavapipe side
  bool variant = false;         // the pack holds the Compatibility variant of edges.gdshader
  int supersampling = 1;        // `job` is drawn this many times wider and taller than the picture

  // The pictures of one comparison, in this order: the lines, the same scene without the quad,
  // and the two probes (the screen texture and the depth texture the quad reads); when
  // supersampled, the lines shown through edges_resolve.gdshader at the picture's size; and
  // where Godot's scaling reaches the factor, last the lines at the picture's size under
  // scaling_3d_scale = factor.
  std::vector<GodotRenderJob> jobs() const;
  static constexpr size_t kResolvedJob = 4, kScaling3dJob = 5;  // their places in jobs()
  bool has_scaling_3d() const { return supersampling > 1 && supersampling <= kMaxGodotScaling3d; }
  // The picture a user sees: the lines, or when supersampled the lines through the resolve.
  size_t picture_job() const { return supersampling == 1 ? 0 : kResolvedJob; }
};

// False with *error when the preset has no edge pass, or only normal-buffer sources (nothing
// the Compatibility renderer can draw). `variants` owns the variant builds; `project` gets the
// replacement of <preset>/godot/edges.gdshader and the probe scenes.
bool edges_overlay_job(const BuildResult& build, const render::Scene& scene, std::deque<BuildResult>* variants,
                       ProjectOptions* project, EdgesOverlay* out, std::string* error);

// The same for anti-aliased lines: `build`'s style scaled for `factor` x `factor` samples per
// pixel (compiled into `variants`, under the name "<preset>_aa<factor>" so its files do not
// replace the preset's own in the pack) on `scene` drawn `factor` times larger.
bool supersampled_edges_overlay_job(const BuildResult& build, const render::Scene& scene, int factor,
                                    std::deque<BuildResult>* variants, ProjectOptions* project, EdgesOverlay* out,
                                    std::string* error);

// What Godot's edge quad can see, read back by the probes, as a G-buffer for the lavapipe edge
// pass: the color decoded as Godot encoded it, the depth turned from Godot's (window depth of its
// reversed-Z OpenGL projection) into the lavapipe scene's NDC z at the same view distance.
// `normals` keeps lavapipe's (the Compatibility variant has no normal source).
render::GBuffer gbuffer_from_godot(const render::Scene& scene, const ImageRGBA8& screen, const ImageRGBA8& depth,
                                   const render::GBuffer& normals);

struct EdgesParity {
  compare::EdgesCheck lavapipe;    // the lavapipe edge pass on gbuffer_from_godot
  ImageRGBA8 expected;             // its lines over Godot's frame without the quad
  compare::CompareReport report;   // Godot's lines against `expected`, by toonc's rule
  compare::CompareReport screen;   // the screen probe against the frame without the quad
  // Why Godot's lines are not lavapipe's own (measured, not asserted): the pixels where Godot's
  // depth copy and lavapipe's G-buffer depth give view distances more than 0.1% apart, and
  // where the lavapipe line mask on its own G-buffer differs from the one on Godot's inputs.
  size_t depth_differs = 0;
  size_t mask_differs = 0;

  // A supersampled overlay (factor > 1): the pictures above are at the samples; resolved to the
  // picture's pixels (linear light box filter, Godot's own encoding) they are compared again.
  int factor = 1;
  ImageRGBA8 godot_resolved;            // Godot's lines, resolved on the CPU
  ImageRGBA8 expected_resolved;         // `expected`, resolved the same way
  compare::CompareReport resolved;      // the two, by toonc's rule
  compare::CoverageAgreement coverage;  // the lavapipe pass's resolved line coverage vs the CPU detector's
  ImageRGBA8 resolved_in_godot;         // Godot's lines through edges_resolve.gdshader
  compare::CompareReport in_godot;      // that against `godot_resolved`, by toonc's rule
  // Measured, not part of pass() (EdgesOverlay::has_scaling_3d): Godot's scaling_3d_scale 2
  // frame against `godot_resolved`, and the largest channel difference to it and to a resolve
  // that averages the encoded bytes instead of linear light (Compatibility's filter does the
  // latter, and its scaled frame encodes dark values differently; docs/godot.md).
  bool has_scaling_3d = false;
  compare::CompareReport scaling_3d;
  int scaling_3d_max_vs_linear = 0;
  int scaling_3d_max_vs_encoded = 0;

  bool pass() const {
    return report.pass && lavapipe.pass() && (factor == 1 || (resolved.pass && coverage.pass() && in_godot.pass));
  }
};

// `frames` are the overlay's jobs() frames, in order. False with *error when a frame is missing
// or the lavapipe pass cannot run.
bool compare_edges_with_lavapipe(render::Renderer& renderer, const EdgesOverlay& overlay, const GodotFrame* frames,
                                 EdgesParity* out, std::string* error);

}  // namespace toonc::godot_render
