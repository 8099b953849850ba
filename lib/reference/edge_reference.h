// An independent CPU implementation of the edge pass (docs/shading-model.md, "Edge lines"),
// written from the preset's EdgeStyle and the documented math, not from the shader source. It
// runs on the G-buffer the GPU renderer read back, in double precision, and says for each pixel
// whether its result sits so close to a threshold that float rounding may flip it.
#pragma once

#include <cstdint>
#include <vector>

#include "render/edges_pass.h"
#include "render/vecmath.h"
#include "style/style_model.h"

namespace toonc {

struct EdgeReference {
  int width = 0, height = 0;
  std::vector<double> mask;         // the one-pixel line mask, combined over the sources
  std::vector<double> dilated;      // after the disc dilation (= mask for 1 px lines)
  std::vector<uint8_t> ambiguous;   // 1 where `mask` may differ in float: a response within epsilon of a threshold
  std::vector<uint8_t> ambiguous_dilated;  // the same after dilation: any ambiguous pixel in the disc
  std::vector<double> composite;    // RGB per pixel: mix(scene, line color, dilated * opacity), linear
};

struct EdgeReferenceOptions {
  double epsilon = 1e-3;  // relative closeness to a threshold that counts as ambiguous
};

EdgeReference reference_edges(const EdgeStyle& style, const render::GBuffer& gbuffer, const render::Mat4& projection,
                              const EdgeReferenceOptions& options = {});

}  // namespace toonc
