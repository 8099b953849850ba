// The texture maps in the CPU reference (docs/shading-model.md, "Maps"), written from the
// documentation, not from the shaders: the sphere's texture coordinates and tangent from its
// object-space normal, texel filtering as Vulkan defines it (sRGB decoded per texel before
// filtering, bilinear, repeat or clamp, trilinear between the box-filtered mip levels the
// renderer uploads), and what each map and control does to the surface.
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

// The surface at a point with view-space unit normal `n_view`, tangent `t_view` (unit), object
// normal `n_object` (vertex color = n_object * 0.5 + 0.5 on the procedural meshes), texture
// coordinates uv and level of detail per map (`lod` is log2 of the uv footprint in uv units per
// pixel, before the map's scale and size).
SurfaceSample sample_surface(const StyleModel& style, const MapImages& images, const render::Vec3& n_view,
                             const render::Vec3& t_view, const render::Vec3& n_object, double u, double v,
                             double footprint);

}  // namespace toonc::reference
