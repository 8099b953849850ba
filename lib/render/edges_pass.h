// The edge pass on the lavapipe renderer (docs/rendering.md, "Edge pass"): a G-buffer of the
// scene (the toon/outline color, view-space normals from a renderer-owned prepass, the depth
// buffer), then the emitted edge shaders as full-screen passes over it, read back.
#pragma once

#include <string>
#include <vector>

#include "image/image.h"
#include "pipeline/pipeline.h"
#include "render/renderer.h"
#include "render/scene.h"

namespace toonc::render {

struct GBuffer {
  int width = 0, height = 0;
  std::vector<float> color;   // RGBA, linear, as the toon and outline passes wrote it (HDR kept)
  std::vector<float> normal;  // RGBA: view-space normal * 0.5 + 0.5, rounded to 8 bits as Godot's buffer; a = 1
  std::vector<float> depth;   // one per pixel: the depth buffer (NDC z; 1 = far, or 0 with reversed Z)
};

struct EdgesPassInput {
  ShaderModuleInput vertex, fragment;  // edges.vert + edges.frag, or HLSL edges_vs + edges_ps
  ShaderModuleInput dilate;            // edges_dilate.frag / edges_dilate_ps; empty SPIR-V: one pass
  std::vector<BlockValue> material;    // EdgesMaterial (empty when baked)
};

struct EdgesOutput {
  std::vector<float> first_pass;  // RGBA of the detection pass: lines over the scene, a = 1-px line mask
  std::vector<float> final_rgba;  // RGBA of the last pass (the dilation pass when there is one)
  ImageRGBA8 image;               // final_rgba, sRGB-encoded
  double gpu_ms = 0;              // both screen passes
};

// Renders the scene's passes into an RGBA32F target and the normal/depth prepass (single sample).
bool render_gbuffer(Renderer& renderer, const Scene& scene, const RenderInput& passes, GBuffer* gbuffer,
                    RenderError* error);

// Runs the edge shaders over `gbuffer`; the Frame block gets the scene's projection and viewport.
bool render_edges(Renderer& renderer, const Scene& scene, const GBuffer& gbuffer, const EdgesPassInput& input,
                  EdgesOutput* output, RenderError* error);

// The edge stages of one target out of a build; false with *error when the plan has no edge
// pass or its shaders did not compile.
bool make_edges_input(const BuildResult& build, Target target, EdgesPassInput* input, std::string* error);

// The G-buffer prepass shaders (GLSL), compiled once per process.
const ShaderModuleInput& gbuffer_prepass_vertex();
const ShaderModuleInput& gbuffer_prepass_fragment();

// The prepass drawn after the scene's passes: the same scene and camera with the sky's normal
// as its background, the renderer's own normal/depth shader as the only pass (no outline hull).
// The WebGPU render (lib/wgsl_render) draws the same prepass from these.
Scene gbuffer_prepass_scene(const Scene& scene);
RenderInput gbuffer_prepass_input();

// The uniform blocks of the edge screen passes: Frame gets the scene's projection and viewport
// (object and light members identity / zero: the pass draws no object and no light),
// EdgesMaterial the preset's values. False with *error for a member they do not know.
bool fill_screen_frame(const Scene& scene, const ResourceBinding& block, uint8_t* data, RenderError* error);
bool fill_edges_material(const std::vector<BlockValue>& values, const ResourceBinding& block, uint8_t* data,
                         RenderError* error);

}  // namespace toonc::render
