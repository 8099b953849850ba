// An independent CPU reference renderer, in double precision. It implements
// docs/shading-model.md on its own (it shares no code with lib/emit or templates/): rays through
// pixel centers hit the scene's objects as exact shapes (reference/scene_trace.h: spheres,
// cubes, planes), or, for a scene of one object that is not a sphere (any mesh, a loaded model),
// that object's own triangles are rasterized (the mesh reference: its varyings interpolated
// perspective-correctly, derivatives and the maps' level of detail from the other pixels of the
// 2x2 quad on the fragment's own triangle, as a GPU's helper invocations give them); a shadow
// ray gives light 0's received shadow, and every term of the model is evaluated per pixel. It
// exists to prove the GPU renders right (lib/compare measures the difference).
//
// What it approximates, and so what a comparison must tolerate (docs/rendering.md):
// - The sphere is exact; the GPU's is a tessellated mesh with interpolated normals.
// - |grad x| for feathered edges is from finite differences between the two pixels of the same
//   2x2 quad column/row (as GPU fine derivatives are); where the partner pixel misses the
//   sphere the difference toward the other neighbour is used instead of the GPU's extrapolation.
// - MSAA is modelled as the GPU does it: coverage per sample, shading once per pixel at its
//   center (off the sphere: at the ray's closest approach, like extrapolated attributes).
// - Outlines: `model` units are exact (the hull of radius r extruded by w is a sphere of radius
//   r + w, drawn where the toon sphere is not). `pixels` units draw a ring of the given pixel
//   width around the projected silhouette (distance to the silhouette polygon), which is what
//   moving hull vertices along their projected normals converges to.
// - Shadows: a shadow ray to light 0 (0 or 1), where the GPU reads a depth map with a bias (and
//   optional PCF): the shadow edge may move by about a map texel.
// - Several objects: no outlines and one sample (the hull and MSAA are modelled on a lone
//   sphere); derivatives are taken within one object.
// - Maps: filtered in double where lavapipe filters with 8-bit weights and its own level of
//   detail, so a feathered band edge that a map moves can land a few levels apart: on single
//   pixels, on whole pixel rows of a flat face, or everywhere on a model without uv (every map
//   read at uv (0, 0), a texel corner); the compared presets keep mipmaps off (docs/models.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "image/image.h"
#include "render/scene.h"
#include "style/style_model.h"

namespace toonc::reference {

enum class Region : uint8_t { Background, Surface, Outline };

// What the model computed at one pixel center, for choosing probes (lib/compare/probes.h).
struct PixelInfo {
  Region region = Region::Background;
  double d = 0;       // diffuse intensity of light 0 (accumulate: d_sum)
  int band = 0;       // step / bands: how many thresholds d lies strictly above
  double spec = 0;    // light 0's stepped specular factor, before strength and color
  double rim = 0;     // light 0's rim_b
};

struct ReferenceOptions {
  int samples = 1;  // model MSAA with this many samples (1, 2, 4, 8: Vulkan standard positions)
};

struct ReferenceImage {
  int width = 0, height = 0;
  std::vector<double> linear;  // RGB per pixel, linear, unclamped
  ImageRGBA8 srgb;             // encoded like an R8G8B8A8_SRGB target
  std::vector<PixelInfo> info;
  double ms = 0;               // wall time of render_reference
};

// A scene of one sphere (uvsphere, icosphere) is traced as the exact sphere, with outlines, MSAA
// and texture maps. One object of any other mesh, or a loaded model (SceneObject::model), is the
// mesh reference: its own triangles rasterized in double precision at pixel centers with
// perspective-correct attributes, outlines and shadow rays against its triangles, and the texture
// maps read with the mesh's own uv, tangents and vertex colors, an alpha cutout discarding in the
// toon and the outline pass, and the screen-space hatching layer (one sample per pixel). Several
// objects must be spheres, cubes or planes, with outlines off, samples 1 and no texture maps.
// Every object (the lone sphere with its `model` outline hull) must lie between the camera's near
// and far planes: the GPU clips there and the reference does not. False with *error set
// otherwise.
bool render_reference(const StyleModel& style, const render::Scene& scene, const ReferenceOptions& options,
                      ReferenceImage* out, std::string* error);

// "Ties": every step ramps over at least this width in its own units (2^-10), so a value sitting
// on a threshold within float noise gives one answer. "Feathers": a feather is at most this wide.
constexpr double kTieWidth = 1.0 / 1024;
constexpr double kMaxFeather = 0.125;

// The model's pieces, public so the tests can pin them against the documented formulas.
// feathered_step(edge, 0, x) is the hard step (the tie width's ramp).
double feathered_step(double edge, double w, double x);
double feather_width(double feather_px, double gradient);  // min(px * |grad|, kMaxFeather)
double sample_band_lut(const std::vector<double>& lut, double x);  // linear filter, texel-center clamp
std::vector<double> bake_curve(const std::vector<CurvePoint>& points, int size);

}  // namespace toonc::reference
