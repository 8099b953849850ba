// Renders a preset with its edge pass and checks the GPU line mask against the CPU edge
// reference on the same read-back G-buffer (docs/rendering.md, "Edge pass"). Shared by
// `toonc render`, `toonc sheet` and the tests.
#pragma once

#include <string>
#include <vector>

#include "pipeline/pipeline.h"
#include "reference/edge_reference.h"
#include "render/edges_pass.h"

namespace toonc::compare {

struct MaskAgreement {
  int pixels = 0;
  int line_pixels = 0;     // reference pixels with a line
  int unexplained = 0;     // GPU != reference (by more than 1e-4) where the reference is unambiguous
  int near_threshold = 0;  // GPU != reference at a pixel whose response is within epsilon of a threshold

  // The stated tolerance: no unexplained difference, and at most 0.5 % of the pixels (at least
  // 1) flipped at a threshold.
  bool pass() const { return unexplained == 0 && near_threshold <= std::max(1, pixels / 200); }
};

// Compares the alpha of `rgba` (the shaders' mask output) with the reference mask.
MaskAgreement compare_mask(const std::vector<float>& rgba, const std::vector<double>& mask,
                           const std::vector<uint8_t>& ambiguous);

struct EdgesCheck {
  render::GBuffer gbuffer;
  render::EdgesOutput gpu;
  EdgeReference reference;
  MaskAgreement detection;  // the one-pixel mask of the first pass
  MaskAgreement final;      // after the dilation pass (= detection for 1 px lines)
  bool pass() const { return detection.pass() && final.pass(); }

  // The CPU reference of the edge picture, sRGB-encoded like `gpu.image`: the reference lines
  // (`reference.dilated`) over `toon_reference` (the CPU toon reference, linear RGB, where the
  // scene has one) or else over the G-buffer's own color (`reference.composite`). What
  // `toonc render --compare --reference-out/--diff` write and diff for an edge preset.
  ImageRGBA8 reference_image(const EdgeStyle& style, const std::vector<double>& toon_reference) const;
};

// Renders the G-buffer and the edge passes of `target`, then the reference. False with *error
// when something cannot run (no edge pass, a shader that did not compile, a Vulkan failure).
bool check_edges(render::Renderer& renderer, const BuildResult& build, Target target, const render::Scene& scene,
                 EdgesCheck* check, render::RenderError* error);

// The same on a G-buffer already made (synthetic buffers in the tests).
bool check_edges_on(render::Renderer& renderer, const BuildResult& build, Target target, const render::Scene& scene,
                    EdgesCheck* check, render::RenderError* error);

// The CPU edge reference on `check->gbuffer` and its masks against `check->gpu`, both already
// filled (by check_edges_on, or by the WebGPU render, which draws both itself).
void compare_with_edge_reference(const EdgeStyle& style, const render::Scene& scene, EdgesCheck* check);

}  // namespace toonc::compare
