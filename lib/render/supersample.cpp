#include "render/supersample.h"

#include "render/renderer.h"

namespace toonc::render {

int supersampling_factor(int samples) {
  for (int side = 1; side * side <= samples; ++side)
    if (side * side == samples) return side;
  return 0;
}

int supersampling_factor_within(int samples) {
  int side = 1;
  while ((side + 1) * (side + 1) <= samples) ++side;
  return side;
}

Scene supersampled_scene(const Scene& scene, int factor) {
  Scene big = scene;
  big.width *= factor;
  big.height *= factor;
  return big;
}

ImageRGBA8 resolved_srgb_image(const std::vector<float>& rgba, int width, int height, int factor) {
  return opaque_srgb_image(width / factor, height / factor, box_resolve(rgba, width, height, 4, factor));
}

}  // namespace toonc::render
