// An independent CPU reference of the hatch layer (docs/shading-model.md#hatching), point by
// point (HatchLayer: the lone sphere's trace and the mesh reference's fragments both read it), in
// double precision: the shadow mask (banded or continuous), the screen-space pattern lookup
// with the GPU sampler's behaviour written out (bilinear, repeat addressing, trilinear mip
// blend over lib/texture's box mip chain, texel centres at +0.5), or the procedural pattern, and
// the ink alpha. It shares no code with lib/emit or templates/.
//
// What a comparison must tolerate: a threshold (texel value against density, N.L against a band
// threshold) flips at pixels where the two sides are within the GPU's filtering precision
// (lavapipe filters with 8-bit weights) or the mesh's normal error; `ambiguous` marks those.
// Only screen space is modelled (triplanar uses derivatives of a mesh's attributes).
#pragma once

#include <string>
#include <vector>

#include "image/image.h"
#include "render/scene.h"
#include "style/style_model.h"

namespace toonc::reference {

struct HatchPixel {
  bool surface = false;    // the ray hits the sphere (otherwise the values are at its closest approach)
  double depth = 0;        // shadow depth in [0, 1]
  double alpha = 0;        // ink alpha
  bool ambiguous = false;  // within epsilon of a threshold: the GPU may land on the other side
  double alpha_per_value = 0;  // d alpha / d (filtered pattern value) here: how filtering error shows
};

struct HatchReference {
  int width = 0, height = 0;
  std::vector<HatchPixel> pixels;  // row-major, top row first
};

// The hatch layer of one style in one scene, evaluated point by point: what the lone sphere's
// trace (render_hatch_reference) and the mesh reference's rasterized fragments both read.
class HatchLayer {
 public:
  // `pattern` is the texture the style names (empty for procedural sources). `epsilon` is the
  // distance to a threshold that counts as ambiguous (pattern value units and N.L units).
  bool init(const StyleModel& style, const render::Scene& scene, const ImageRGBA8& pattern, double epsilon,
            std::string* error);
  // Whether the ink follows light 0's received shadow (the style receives them, a light exists).
  bool reads_shadows() const;
  // The unit vector from view-space point p toward light 0, and the distance a shadow ray runs.
  render::Vec3 toward_key(const render::Vec3& p) const;
  double key_distance(const render::Vec3& p) const;
  // The ink at pixel centre (fx, fy) (gl_FragCoord) of the surface point p with unit normal n,
  // both in view space, where light 0's received shadow is `shadow` (read when reads_shadows()).
  // `surface` is left false: the caller knows.
  HatchPixel at(double fx, double fy, const render::Vec3& p, const render::Vec3& n, double shadow) const;

 private:
  const StyleModel* style_ = nullptr;
  double eps_ = 0;
  bool textured_ = false;
  int pattern_width_ = 0;
  std::vector<ImageRGBA8> chain_;
  std::vector<double> lut_;
  bool has_key_ = false, key_directional_ = true;
  render::Vec3 key_vec_;  // directional: unit vector toward the light; point: its position
  double tile_px_ = 1, angle_ = 0, lod_ = 0;
};

// The layer over the whole image, for the lone sphere or a scene of exact shapes.
bool render_hatch_reference(const StyleModel& style, const render::Scene& scene, const ImageRGBA8& pattern,
                            double epsilon, HatchReference* out, std::string* error);

// The pieces, public so tests can pin them.
// Bilinear, repeat-addressed sample of channel `c` of `level` at uv (tile units), texel centres at +0.5.
double sample_bilinear_repeat(const ImageRGBA8& level, double u, double v, int c);
// Trilinear: the two mip levels around `lod` (clamped to the chain), blended linearly.
double sample_trilinear_repeat(const std::vector<ImageRGBA8>& chain, double u, double v, double lod, int c);

}  // namespace toonc::reference
