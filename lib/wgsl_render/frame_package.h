// One frame of the lavapipe render, described for WebGPU: exactly what the Vulkan renderer
// (lib/render/renderer.cpp) binds for a scene and a RenderInput, in a form a WebGPU page can
// replay (tools/godot-check/lib/wgsl_render_page.html). The uniform-block bytes are packed by
// the renderer's own functions from the GLSL reflection (render/frame_blocks.h): the WGSL
// declares the same structs at the same bindings (docs/shader-interface.md, "WGSL"), so the
// same bytes serve both. The passes are drawn in the renderer's order (toon, hatch, outline),
// each draw naming its resources by binding number.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/pipeline.h"
#include "render/edges_pass.h"
#include "render/renderer.h"
#include "render/scene.h"

namespace toonc::wgsl_render {

// The WGSL module of each pass (`wgsl/<pass>.wgsl`); empty where the preset has no such pass.
struct WgslModules {
  std::string toon, outline, hatch;
};

// The edge pass: the GLSL build's stages for the reflection and values (render/edges_pass.h),
// the WGSL module (edges_fs and, for lines wider than 1 px, edges_dilate_fs) for the code.
struct EdgesModule {
  render::EdgesPassInput input;
  std::string code;
};

struct FramePackage {
  std::string json;           // pipeline state, resources and draws; byte ranges point into `blob`
  std::vector<uint8_t> blob;  // vertex, index, uniform and texel bytes, each range 4-byte aligned
};

// False with *error set when the input cannot be described (an unknown block member, a missing
// texture, a sample count WebGPU does not have: it offers 1 and 4, and 1 only for the float
// target). `options.float_target` draws into rgba32float, as the Vulkan renderer's RGBA32F
// target, and the page returns its floats. With `edges`, the scene's
// passes draw the G-buffer's color (rgba32float) and the edge pass follows, as
// render_gbuffer + render_edges do on Vulkan; the page then returns the G-buffer and both
// edge outputs (webgpu_render.h).
bool make_frame_package(const render::Scene& scene, const render::RenderInput& input, const WgslModules& modules,
                        const render::RenderOptions& options, FramePackage* out, render::RenderError* error,
                        const EdgesModule* edges = nullptr);

// The same for a built preset: its GLSL reflection and values (render/preset_input.h), its WGSL
// modules and, with `with_edge_pass` (the plan must have one), its edge pass. The build must hold
// the GLSL and WGSL targets.
bool make_preset_frame_package(const BuildResult& build, const render::Scene& scene,
                               const render::RenderOptions& options, FramePackage* out, render::RenderError* error,
                               bool with_edge_pass = false);

}  // namespace toonc::wgsl_render
