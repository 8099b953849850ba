#include "reference/map_reference.h"

#include <algorithm>
#include <cmath>

#include "texture/hatch_texture.h"

namespace toonc::reference {

using render::Vec3;

namespace {

constexpr double kPi = 3.14159265358979323846;

double decode_srgb(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

bool load(const TextureMap& map, bool srgb, MapImage* out, std::string* error) {
  if (!map.present) return true;
  ImageRGBA8 image;
  std::string why;
  if (!decode_png(map.png, &image, &why)) {
    *error = "map \"" + map.texture_path + "\" does not decode: " + why;
    return false;
  }
  out->present = true;
  out->srgb = srgb;
  out->map = &map;
  bool mipmaps = map.mipmaps;
  out->levels = mipmaps ? box_mip_chain(image) : std::vector<ImageRGBA8>{image};
  return true;
}

// Texel (x, y) of `level`, addressed by the map's mode, each channel in [0, 1], decoded.
std::array<double, 4> texel(const MapImage& m, const ImageRGBA8& level, int x, int y) {
  auto address = [&](int i, int size) {
    if (m.map->repeat) return ((i % size) + size) % size;
    return std::clamp(i, 0, size - 1);
  };
  const uint8_t* p = level.at(address(x, level.width), address(y, level.height));
  std::array<double, 4> out;
  for (int c = 0; c < 4; ++c) out[c] = p[c] / 255.0;
  if (m.srgb)
    for (int c = 0; c < 3; ++c) out[c] = decode_srgb(out[c]);
  return out;
}

// One level, filtered (Vulkan: texel space u * width - 0.5, bilinear between the four nearest).
std::array<double, 4> sample_level(const MapImage& m, const ImageRGBA8& level, double u, double v) {
  double x = u * level.width, y = v * level.height;
  if (m.map->filter == MapFilter::Nearest) return texel(m, level, int(std::floor(x)), int(std::floor(y)));
  double fx = x - 0.5, fy = y - 0.5;
  int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
  double ax = fx - x0, ay = fy - y0;
  auto t00 = texel(m, level, x0, y0), t10 = texel(m, level, x0 + 1, y0);
  auto t01 = texel(m, level, x0, y0 + 1), t11 = texel(m, level, x0 + 1, y0 + 1);
  std::array<double, 4> out;
  for (int c = 0; c < 4; ++c)
    out[c] = (t00[c] * (1 - ax) + t10[c] * ax) * (1 - ay) + (t01[c] * (1 - ax) + t11[c] * ax) * ay;
  return out;
}

Vec3 lin(const Color& c) {
  Color l = to_linear(c);
  return {l.r, l.g, l.b};
}

// The channel a control reads, or 1 when it is off.
double control_value(ControlSource s, const std::array<double, 4>& control, const std::array<double, 4>& color) {
  int channel = control_channel(s);
  if (channel < 0) return 1;
  return reads_map(s) ? control[size_t(channel)] : color[size_t(channel)];
}

// `image` at uv for a pixel of the given uv footprint. Level of detail: log2 of texels per pixel
// along the larger side (Vulkan's rho, isotropic).
std::array<double, 4> sample_at_footprint(const MapImage& image, double u, double v, double footprint) {
  if (!image.present) return {1, 1, 1, 1};
  auto uv = map_uv(*image.map, u, v);
  double texels = footprint * std::max(std::fabs(image.map->scale_u) * image.levels[0].width,
                                       std::fabs(image.map->scale_v) * image.levels[0].height);
  double lod = image.map->mipmaps ? std::log2(std::max(texels, 1e-12)) : 0.0;
  return sample_map(image, uv[0], uv[1], lod);
}

}  // namespace

bool load_map_images(const MapsStyle& maps, MapImages* out, std::string* error) {
  return load(maps.base, true, &out->base, error) && load(maps.shade, true, &out->shade, error) &&
         load(maps.normal, false, &out->normal, error) && load(maps.control, false, &out->control, error) &&
         load(maps.emission, true, &out->emission, error);
}

std::array<double, 4> sample_map(const MapImage& m, double u, double v, double lod) {
  if (!m.present) return {1, 1, 1, 1};
  double top = double(m.levels.size() - 1);
  lod = std::clamp(lod, 0.0, top);
  int l0 = int(std::floor(lod));
  int l1 = std::min(l0 + 1, int(top));
  double f = lod - l0;
  auto a = sample_level(m, m.levels[size_t(l0)], u, v);
  if (f == 0 || l1 == l0) return a;
  auto b = sample_level(m, m.levels[size_t(l1)], u, v);
  for (int c = 0; c < 4; ++c) a[c] = a[c] * (1 - f) + b[c] * f;
  return a;
}

std::array<double, 2> map_uv(const TextureMap& map, double u, double v) {
  return {u * map.scale_u + map.offset_u, v * map.scale_v + map.offset_v};
}

std::array<double, 2> sphere_uv(const Vec3& n) {
  double phi = std::atan2(-n.z, n.x);
  if (phi < 0) phi += 2 * kPi;
  return {phi / (2 * kPi), std::acos(std::clamp(n.y, -1.0, 1.0)) / kPi};
}

Vec3 sphere_tangent(const Vec3& n) {
  double phi = std::atan2(-n.z, n.x);
  return {-std::sin(phi), 0, -std::cos(phi)};
}

double base_alpha(const MapImages& images, double u, double v, double footprint) {
  return sample_at_footprint(images.base, u, v, footprint)[3];
}

SurfaceSample sample_surface(const StyleModel& style, const MapImages& im, const SurfacePoint& point) {
  const MapsStyle& m = style.maps;
  SurfaceSample s;
  s.normal = point.normal;
  auto at = [&](const MapImage& image) { return sample_at_footprint(image, point.u, point.v, point.footprint); };
  auto base = at(im.base);
  s.albedo = lin(style.base_color);
  if (im.base.present) s.albedo = {s.albedo.x * base[0], s.albedo.y * base[1], s.albedo.z * base[2]};
  s.alpha = im.base.present ? base[3] : 1;
  if (im.emission.present) {
    auto e = at(im.emission);
    s.emission = Vec3{e[0], e[1], e[2]} * m.emission_strength;
  }
  if (im.shade.present) {
    auto t = at(im.shade);
    s.shade_tint = {t[0], t[1], t[2]};
  }
  auto control = at(im.control);
  s.shading_shift = m.shading_shift == ControlSource::None
                        ? 0
                        : (control_value(m.shading_shift, control, point.color) * 2 - 1) * m.shading_shift_strength;
  s.specular_mask = control_value(m.specular_mask, control, point.color);
  s.rim_mask = control_value(m.rim_mask, control, point.color);
  if (im.normal.present) {
    // Tangent space (docs/shading-model.md, "Normal map"): T made orthogonal to N,
    // B = cross(N, T) * tangent.w, z rebuilt from x and y, blended by strength.
    auto t = at(im.normal);
    Vec3 N = normalize(point.normal);
    Vec3 T = normalize(point.tangent - N * dot(N, point.tangent));
    Vec3 B = cross(N, T) * point.tangent_w;
    double x = t[0] * 2 - 1, y = t[1] * 2 - 1;
    double z = std::sqrt(std::max(1 - x * x - y * y, 0.0));
    Vec3 mapped = T * x + B * y + N * z;
    s.normal = normalize(N + (mapped - N) * m.normal_strength);
  }
  return s;
}

}  // namespace toonc::reference
