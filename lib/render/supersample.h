// Supersampling: a picture drawn `factor` times wider and taller, then box-filtered back to its
// own pixels, factor x factor samples each (docs/rendering.md, "Anti-aliased edge lines"). How
// the edge pass anti-aliases its lines on every renderer: each sample is one pixel of an
// ordinary single-sample edge pass, so the line's coverage of a pixel is the fraction of its
// samples on a line, and the CPU edge reference resolves the same way.
#pragma once

#include <vector>

#include "image/image.h"
#include "render/scene.h"

namespace toonc::render {

// The samples per side of the supersampling grid for `samples` per pixel: its square root when
// that is a whole number (1, 4, 9, 16), else 0 (2 and 8 samples make no square grid).
int supersampling_factor(int samples);

// The largest grid that fits `samples` per pixel (4 and 8: 2, 16: 4): what the contact sheet's
// edge cell uses for its --aa.
int supersampling_factor_within(int samples);

// `scene` drawn `factor` times wider and taller: the same camera, lights and objects.
Scene supersampled_scene(const Scene& scene, int factor);

// The mean of each factor x factor block of `values` (width x height pixels of `channels`
// values, top row first): one value per channel of each of the (width / factor) x
// (height / factor) pixels. Averages linear values only (sRGB-encoded bytes do not average).
template <typename T>
std::vector<T> box_resolve(const std::vector<T>& values, int width, int height, int channels, int factor) {
  const int w = width / factor, h = height / factor;
  std::vector<T> out(size_t(w) * h * channels, T(0));
  const double weight = 1.0 / (double(factor) * factor);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c) {
        double sum = 0;
        for (int j = 0; j < factor; ++j)
          for (int i = 0; i < factor; ++i)
            sum += double(values[(size_t(y * factor + j) * width + (x * factor + i)) * channels + c]);
        out[(size_t(y) * w + x) * channels + c] = T(sum * weight);
      }
  return out;
}

// A supersampled RGBA float picture (linear, as the edge pass writes it) resolved to its own
// pixels and sRGB-encoded, opaque.
ImageRGBA8 resolved_srgb_image(const std::vector<float>& rgba, int width, int height, int factor);

}  // namespace toonc::render
