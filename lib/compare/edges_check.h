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
  // The same picture in linear RGB, three values per pixel.
  std::vector<double> reference_linear(const EdgeStyle& style, const std::vector<double>& toon_reference) const;
};

// How far the resolved line coverage of a supersampled edge pass may be from the reference's:
// a pixel's coverage is the mean mask of its factor x factor samples, so it may differ by
// 1e-4 plus 1 / factor^2 for each of its samples that the sample rule (MaskAgreement) lets
// differ (ambiguous: within 0.1 % of a threshold); anything more is unexplained.
struct CoverageAgreement {
  int pixels = 0;
  int covered = 0;          // reference pixels with any coverage
  int partial = 0;          // reference pixels with coverage strictly between 0 and 1 (the anti-aliased ones)
  int unexplained = 0;      // pixels whose coverage differs by more than their samples allow
  double max_error = 0;     // the largest |GPU - reference| coverage
  bool pass() const { return unexplained == 0; }
};

// A supersampled edge pass resolved to the picture's pixels (`toonc render --aa 4` and `sheet`
// on an edge preset, render/supersample.h): the check's images are `factor` times the size.
struct ResolvedEdges {
  int factor = 1;
  ImageRGBA8 image;         // the GPU picture: its linear colors box-filtered, then sRGB-encoded
  ImageRGBA8 reference;     // the reference picture, resolved the same way
  CoverageAgreement coverage;
};

ResolvedEdges resolve_supersampled(const EdgesCheck& check, const EdgeStyle& style,
                                   const std::vector<double>& toon_reference, int factor);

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
