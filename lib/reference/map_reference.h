// The texture maps in the CPU reference (docs/shading-model.md, "Maps"), written from the
// documentation, not from the shaders: the sphere's texture coordinates and tangent from its
// object-space normal (the mesh reference brings its own, interpolated), texel filtering as
// Vulkan defines it (sRGB decoded per texel before filtering, bilinear, repeat or clamp,
// trilinear between the box-filtered mip levels the renderer uploads), and what each map and
// control does to the surface. Both the sphere and the mesh reference read the maps here.
#pragma once

#include <string>
#include <vector>

#include "image/image.h"
#include "render/vecmath.h"
#include "style/style_model.h"

namespace toonc::reference {

// One map, decoded, with its mip chain (lib/texture/box_mip_chain, as the renderer uploads).
struct MapImage {
  bool present = false;
  bool srgb = false;
  const TextureMap* map = nullptr;
  std::vector<ImageRGBA8> levels;
};

struct MapImages {
  MapImage base, shade, normal, control, emission;
};

// Decodes the style's maps (the bytes the preset reader checked). False with *error on failure.
bool load_map_images(const MapsStyle& maps, MapImages* out, std::string* error);

// The filtered texel of `image` at uv, at level of detail `lod` (log2 of texels per pixel); the
// result is linear when the map is sRGB.
std::array<double, 4> sample_map(const MapImage& image, double u, double v, double lod);

// The map's coordinates: uv * scale + offset.
std::array<double, 2> map_uv(const TextureMap& map, double u, double v);

// The uv sphere's coordinates at object-space unit normal n (u: longitude / 2 pi counter-clockwise
// from +X seen from +Y, v: colatitude / pi from +Y) and its tangent there (along +u, w = +1).
std::array<double, 2> sphere_uv(const render::Vec3& n);
render::Vec3 sphere_tangent(const render::Vec3& n);

// What the maps give one point (docs/shading-model.md, "Maps"); colors linear.
struct SurfaceSample {
  render::Vec3 albedo;              // base_color x base map
  render::Vec3 emission;            // emission map x strength
  render::Vec3 shade_tint{1, 1, 1};
  double shading_shift = 0;
  double specular_mask = 1, rim_mask = 1;
  double alpha = 1;                 // the base map's alpha
  render::Vec3 normal;              // view space, after the normal map (unit)
};

// What the maps are read with at one point: the toon shader's interpolated inputs. The sphere
// makes them from its object-space normal (sphere_uv, sphere_tangent, vertex color
// n_object * 0.5 + 0.5 as the procedural meshes paint it); the mesh reference interpolates the
// mesh's own vertex layout (render/mesh.h).
struct SurfacePoint {
  render::Vec3 normal;                      // view space, unit: the interpolated normal
  render::Vec3 tangent;                     // view space, along +u (need not be unit or orthogonal)
  double tangent_w = 1;                     // the bitangent's sign: B = cross(N, T) * w
  std::array<double, 4> color{1, 1, 1, 1};  // the vertex color, linear RGBA
  double u = 0, v = 0;                      // TEXCOORD_0
  double footprint = 0;  // uv units per pixel (the 2x2 quad's), before each map's scale and size
};

// The surface at one point.
SurfaceSample sample_surface(const StyleModel& style, const MapImages& images, const SurfacePoint& point);

// The base map's alpha alone (1 without a base map), what maps.alpha "cutout" compares with the
// threshold: the mesh reference's toon and outline passes decide their discards with it.
double base_alpha(const MapImages& images, double u, double v, double footprint);

}  // namespace toonc::reference
