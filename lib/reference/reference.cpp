// The reference's shading follows docs/shading-model.md section by section; comments name the
// section. Everything is double precision and in view space (camera at the origin, looking
// down -Z), like the shaders.
#include "reference/reference.h"

#include "plan/plan_hatch.h"
#include "reference/hatch_reference.h"
#include "reference/map_reference.h"
#include "reference/scene_trace.h"
#include "texture/hatch_texture.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <limits>
#include <optional>

namespace toonc::reference {

using render::Vec3;

namespace {

constexpr double kPi = 3.14159265358979323846;

double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }
Vec3 mul(const Vec3& a, const Vec3& b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
Vec3 lerp(const Vec3& a, const Vec3& b, double t) { return a + (b - a) * t; }
Vec3 clamp01(const Vec3& v) { return {clamp01(v.x), clamp01(v.y), clamp01(v.z)}; }
Vec3 lin(const Color& c) {
  Color l = to_linear(c);
  return {l.r, l.g, l.b};
}
double luminance(const Vec3& c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; }

// "safe_normalize": a zero vector stays zero.
Vec3 safe_normalize(const Vec3& v) { return v * (1.0 / std::sqrt(std::max(dot(v, v), 1e-12))); }

double smoothstep(double e0, double e1, double x) {
  double t = clamp01((x - e0) / (e1 - e0));
  return t * t * (3 - 2 * t);
}

struct LightView {
  bool directional = true;
  Vec3 vec;    // directional: unit vector toward the light; point: position
  Vec3 color;  // linear radiance
  double range = 1;
  bool spot = false;     // "Spot lights": a point light with a cone
  Vec3 spot_axis;        // unit, where the cone points
  double cone_cos = -1;  // cos of the cone's half angle
  double cone_exponent = 1;
};

// "Spot lights" (Godot's SpotLight3D): 1 - rim^exponent, rim = (1 - cos) / (1 - cos(angle))
// with cos the angle between the axis and the way to the point, clamped to the cone.
double spot_cone(const LightView& l, const Vec3& toward_light) {
  if (!l.spot) return 1;
  double c = std::max(dot(-toward_light, l.spot_axis), l.cone_cos);
  double rim = std::max((1 - c) / std::max(1 - l.cone_cos, 1e-4), 1e-4);
  return 1 - std::pow(rim, l.cone_exponent);
}

// The per-light quantities that are stepped, before stepping: what fwidth() is taken of.
struct Raw {
  bool hit = false;
  size_t object = 0;      // which scene object (derivatives are taken within one)
  double shadow = 1;      // light 0's received shadow ("Received shadows")
  SurfaceSample surface;  // what the maps give the point (docs/shading-model.md, "Maps")
  Vec3 n, v;
  std::vector<double> ndotl, d, s, rim;  // per light
  std::vector<Vec3> radiance;            // per light: color x attenuation
  double d_sum = 0, rim_sum = 0;         // accumulate policy
};

struct Context {
  const StyleModel* style = nullptr;
  int width = 0, height = 0;
  double tan_half = 0, aspect = 1;
  TracedScene scene;             // every object, exact (reference/scene_trace.h)
  bool lone = false;             // the scene is one sphere: outlines and MSAA edges are modelled
  Vec3 center;                   // the lone sphere's center and radius (its object's scale)
  double radius = 1;
  bool outline = true;           // the scene draws this object's outline pass
  ShadowMode toon_shadows = ShadowMode::None;  // the toon pass's (none when the hatch layer owns them)
  bool hatch_shadows = false;    // the hatch layer reads received shadows
  std::vector<LightView> lights;
  std::vector<double> lut;
  Vec3 base, shade, ambient, spec_color, rim_color, outline_color, background;
  std::vector<Vec3> band_colors;
  std::vector<std::array<double, 3>> silhouette;  // pixel x, pixel y, view depth
  // Maps: the decoded images, and view -> object directions (the inverse of model_view's rotation).
  bool maps = false;
  MapImages images;
  render::Mat4 model_view;
};

// Where a ray meets the scene, with what the maps need there (the lone sphere's uv).
struct Geometry {
  bool hit = false;
  size_t object = 0;
  Vec3 dir, p, n, n_object, t_view;
  double u = 0, v = 0;
};

Vec3 ray_direction(const Context& c, double px, double py) {
  double ndc_x = 2 * px / c.width - 1, ndc_y = 2 * py / c.height - 1;
  return normalize(Vec3{ndc_x * c.tan_half * c.aspect, -ndc_y * c.tan_half, -1});
}

// Light 0's received shadow at view-space point p with normal n (1 when nothing receives it).
double key_shadow(const Context& c, const Vec3& p, const Vec3& n) {
  if ((c.toon_shadows == ShadowMode::None && !c.hatch_shadows) || c.lights.empty()) return 1;
  const LightView& key = c.lights[0];
  if (key.directional) return c.scene.received_shadow(p, n, key.vec, std::numeric_limits<double>::infinity());
  return c.scene.received_shadow(p, n, safe_normalize(key.vec - p), length(key.vec - p));
}

// Nearest intersection of the ray from the origin along unit `dir` with a sphere.
std::optional<double> intersect(const Vec3& dir, const Vec3& center, double radius) {
  double b = dot(dir, center);
  double disc = b * b - (dot(center, center) - radius * radius);
  if (disc < 0) return std::nullopt;
  double t = b - std::sqrt(disc);
  if (t <= 0) return std::nullopt;
  return t;
}

// "Per light", "Specular" and "Rim light": the unstepped terms at one point.
// With `extend`, a ray that misses the sphere still gets terms: at its point of closest
// approach, whose normal is perpendicular to the ray. That stands in for what a GPU does at an
// MSAA edge pixel whose center lies off the mesh: it shades there with interpolated attributes
// extrapolated past the silhouette (no `centroid` qualifier), so N.V <= 0 and the rim is full.
Geometry geometry(const Context& c, double px, double py, bool extend) {
  Geometry g;
  g.dir = ray_direction(c, px, py);
  auto hit = c.scene.trace({0, 0, 0}, g.dir);
  if (!hit && !(extend && c.lone)) return g;
  g.hit = true;
  g.p = hit ? hit->p : g.dir * dot(g.dir, c.center);
  g.n = hit ? hit->n : normalize(g.p - c.center);
  g.object = hit ? hit->object : 0;
  if (c.maps) {
    // model_view's upper 3x3 is scale x rotation: its transpose takes view directions to object ones.
    g.n_object = normalize(transform_direction(transpose(c.model_view), g.n));
    auto uv = sphere_uv(g.n_object);
    g.u = uv[0], g.v = uv[1];
    g.t_view = normalize(transform_direction(c.model_view, sphere_tangent(g.n_object)));
  }
  return g;
}

Raw raw_at(const Context& c, const Vec3& p, const Vec3& n, double shadow, const SurfaceSample& surface);

// The unstepped terms at view-space point p, with what the maps give `point` there when the preset
// has maps (their normal shades; the shadow ray, `shadow`, left the geometric surface).
Raw raw_with_maps(const Context& c, const Vec3& p, const SurfacePoint& point, double shadow) {
  if (!c.maps) return raw_at(c, p, point.normal, shadow, {});
  SurfaceSample surface = sample_surface(*c.style, c.images, point);
  return raw_at(c, p, surface.normal, shadow, surface);
}

// The sphere's: uv, tangent and vertex color (the procedural meshes' n_object * 0.5 + 0.5) from
// its object-space normal (reference/map_reference.h).
Raw raw_terms(const Context& c, const Geometry& g, double footprint) {
  if (!g.hit) return Raw{};
  SurfacePoint point;
  point.normal = g.n;
  point.tangent = g.t_view;
  point.color = {g.n_object.x * 0.5 + 0.5, g.n_object.y * 0.5 + 0.5, g.n_object.z * 0.5 + 0.5, 1};
  point.u = g.u, point.v = g.v;
  point.footprint = footprint;
  Raw r = raw_with_maps(c, g.p, point, key_shadow(c, g.p, g.n));
  r.object = g.object;
  return r;
}

// The unstepped terms at view-space point p with unit normal n (the sphere's, or a triangle's
// interpolated and renormalized normal), light 0's received shadow and what the maps give there.
Raw raw_at(const Context& c, const Vec3& p, const Vec3& n, double shadow, const SurfaceSample& surface) {
  Raw r;
  const StyleModel& s = *c.style;
  r.hit = true;
  r.n = n;
  r.v = safe_normalize(-p);
  r.shadow = shadow;
  r.surface = surface;
  double r0 = clamp01(1 - clamp01(dot(r.v, r.n)) + s.rim.lift);
  double rim_power = std::max(1 - s.rim.spread, 1e-3);
  double exponent = std::max(s.specular.gloss * s.specular.gloss, 1e-3);
  double weighted = 0;
  for (const LightView& l : c.lights) {
    Vec3 L;
    double attenuation = 1;
    if (l.directional) {
      L = l.vec;
    } else {
      Vec3 to = l.vec - p;
      double dist = length(to);
      L = safe_normalize(to);
      attenuation = std::pow(clamp01(1 - (dist / l.range) * (dist / l.range)), 2) * spot_cone(l, L);
    }
    double ndotl = dot(r.n, L) + r.surface.shading_shift;  // "Maps": the shift moves N.L before banding
    double d = clamp01(ndotl);
    Vec3 radiance = l.color * attenuation;
    // "Received shadows", light 0 only: "fold" scales d before banding (the highlight follows
    // d), "after" scales the light's whole result, the same as scaling its radiance.
    const bool key = &l == &c.lights.front();
    if (key && c.toon_shadows == ShadowMode::Fold) d *= r.shadow;
    if (key && c.toon_shadows == ShadowMode::After) radiance = radiance * r.shadow;
    Vec3 h = safe_normalize(r.v + L);
    double ndoth = clamp01(dot(r.n, h));
    double spec = std::pow(ndoth, exponent) * (d > 0 ? 1 : 0);
    double rim = r0 * std::pow(clamp01(ndotl), rim_power);
    r.ndotl.push_back(ndotl);
    r.d.push_back(d);
    r.s.push_back(spec);
    r.rim.push_back(rim);
    r.radiance.push_back(radiance);
    weighted += d * luminance(radiance);
  }
  r.d_sum = clamp01(weighted);
  r.rim_sum = r0 * std::pow(r.d_sum, rim_power);
  return r;
}

// Screen gradients per stepped quantity, |grad| = sqrt(dFdx^2 + dFdy^2) ("Feathers").
struct Widths {
  std::vector<double> d, s, rim;
  double d_sum = 0, rim_sum = 0;
};

// "Band tone": the tone color for diffuse intensity x with feather width w; the shade map's
// tint multiplies every tone below the top band ("Maps").
Vec3 band_tone(const Context& c, double x, double w, const Vec3& tint) {
  const DiffuseStyle& ds = c.style->diffuse;
  if (ds.mode == BandMode::Bands) {
    Vec3 tone = mul(c.shade, tint);
    for (size_t i = 0; i < ds.bands.size(); ++i)
      tone = lerp(tone, i + 1 < ds.bands.size() ? mul(c.band_colors[i], tint) : c.band_colors[i],
                  feathered_step(ds.bands[i].threshold, w, x));
    return tone;
  }
  double b;
  if (ds.mode == BandMode::Step) {
    b = feathered_step(ds.threshold, w, x);
  } else {
    double v = sample_band_lut(c.lut, x);
    b = ds.log2_remap ? clamp01(std::log2(1 + v)) : clamp01(v);
  }
  if (ds.shape == BandShape::Graded) b *= x;
  return lerp(mul(c.shade, tint), Vec3{1, 1, 1}, b);
}

Vec3 rim_term(const Context& c, double rim, double w) {
  const RimStyle& rs = c.style->rim;
  if (!rs.enabled) return {};
  double b = feathered_step(1 - rs.threshold, w, rim);
  if (rs.shape == BandShape::Graded) b *= rim;
  return c.rim_color * (b * rs.strength);
}

double spec_factor(const Context& c, double s, double w) {
  if (!c.style->specular.enabled) return 0;
  return feathered_step(c.style->specular.threshold, w, s);
}

// "Combining one light", "Several lights" and "The final color".
Vec3 shade(const Context& c, const Raw& r, const Widths& w, PixelInfo* info) {
  const StyleModel& s = *c.style;
  const double fd = s.diffuse.feather_px, fs = s.specular.feather_px, fr = s.rim.feather_px;
  Vec3 diffuse_sum, specular_sum;
  const SurfaceSample& surf = r.surface;
  for (size_t i = 0; i < r.d.size(); ++i) {
    double sf = spec_factor(c, r.s[i], feather_width(fs, w.s[i]));
    Vec3 specular = mul(r.radiance[i], c.spec_color * (sf * s.specular.strength * surf.specular_mask));
    if (s.clamp_light) specular = clamp01(specular);
    specular_sum = specular_sum + specular;
    if (s.multi_light == MultiLightPolicy::PerLight) {
      Vec3 diffuse = mul(r.radiance[i], band_tone(c, r.d[i], feather_width(fd, w.d[i]), surf.shade_tint) +
                                            rim_term(c, r.rim[i], feather_width(fr, w.rim[i])) * surf.rim_mask);
      if (s.clamp_light) diffuse = clamp01(diffuse);
      diffuse_sum = diffuse_sum + diffuse;
    }
    if (i == 0 && info) {
      info->spec = sf;
      info->rim = s.rim.enabled ? feathered_step(1 - s.rim.threshold, feather_width(fr, w.rim[0]), r.rim[0]) : 0;
      info->d = r.d[0];
    }
  }
  if (s.multi_light == MultiLightPolicy::Accumulate && !r.d.empty()) {
    Vec3 hue_num;
    double hue_den = 0;
    for (size_t i = 0; i < r.d.size(); ++i) {  // weights d_i + 2^-10: never all zero
      hue_num = hue_num + r.radiance[i] * (r.d[i] + kTieWidth);
      hue_den += luminance(r.radiance[i]) * (r.d[i] + kTieWidth);
    }
    Vec3 hue = clamp01(hue_num * (1.0 / std::max(hue_den, 1e-4)));
    Vec3 diffuse = mul(hue, band_tone(c, r.d_sum, feather_width(fd, w.d_sum), surf.shade_tint) +
                                rim_term(c, r.rim_sum, feather_width(fr, w.rim_sum)) * surf.rim_mask);
    if (s.clamp_light) diffuse = clamp01(diffuse);
    diffuse_sum = diffuse;
    if (info) info->d = r.d_sum;
  }
  Vec3 albedo = c.maps ? surf.albedo : c.base;
  return mul(albedo, c.ambient + diffuse_sum) + specular_sum + surf.emission;
}


// The texture-coordinate footprint of pixel (x, y) in uv units, max(|d uv / dx|, |d uv / dy|),
// by the 2x2-quad rule below; u differences wrap (the mesh's seam has no jump within a triangle).
double uv_footprint(const std::vector<Geometry>& geo, int w, int h, int x, int y) {
  auto at = [&](int px, int py) -> const Geometry* {
    if (px < 0 || py < 0 || px >= w || py >= h) return nullptr;
    const Geometry& g = geo[size_t(py) * w + px];
    return g.hit ? &g : nullptr;
  };
  const Geometry* self = at(x, y);
  if (!self) return 0;
  // The larger of |du| and |dv|: Vulkan lets rho be approximated so, and lavapipe does.
  auto step = [](const Geometry& a, const Geometry& b) {
    double du = b.u - a.u;
    du -= std::round(du);
    return std::max(std::fabs(du), std::fabs(b.v - a.v));
  };
  // GPUs take the level of detail per 2x2 quad from its first pixel's row and column (coarse
  // derivatives, as lavapipe does); the same when the whole quad is on the sphere.
  int qx = x & ~1, qy = y & ~1;
  const Geometry *q0 = at(qx, qy), *qx1 = at(qx + 1, qy), *qy1 = at(qx, qy + 1);
  if (q0 && qx1 && qy1) return std::max(step(*q0, *qx1), step(*q0, *qy1));
  auto along = [&](bool along_x) {
    int c = along_x ? x : y;
    int partner = (c % 2 == 0) ? c + 1 : c - 1, other = (c % 2 == 0) ? c - 1 : c + 1;
    const Geometry* p = along_x ? at(partner, y) : at(x, partner);
    if (!p) p = along_x ? at(other, y) : at(x, other);
    if (!p) return 0.0;
    double du = p->u - self->u;
    du -= std::round(du);
    return std::hypot(du, p->v - self->v);
  };
  return std::max(along(true), along(false));
}

// The same for a pixel whose centre misses the sphere (an MSAA edge pixel): its quad's
// attributes extrapolated past the silhouette, as the GPU's helper pixels have them.
double extended_footprint(const Context& c, int x, int y) {
  if (!c.maps) return 0;
  int qx = x & ~1, qy = y & ~1;
  Geometry q0 = geometry(c, qx + 0.5, qy + 0.5, true), q1 = geometry(c, qx + 1.5, qy + 0.5, true),
           q2 = geometry(c, qx + 0.5, qy + 1.5, true);
  std::vector<Geometry> quad = {q0, q1, q2, q2};
  return uv_footprint(quad, 2, 2, 0, 0);
}

// dFdx / dFdy by the 2x2-quad rule: the difference to the other pixel of the same quad column/row,
// or to the neighbour on the other side when that pixel misses the sphere.
double quad_difference(const std::vector<Raw>& grid, int w, int h, int x, int y, bool along_x,
                       double (*get)(const Raw&, size_t), size_t light) {
  const Raw& here = grid[size_t(y) * w + x];
  auto at = [&](int px, int py) -> const Raw* {
    if (px < 0 || py < 0 || px >= w || py >= h) return nullptr;
    const Raw& r = grid[size_t(py) * w + px];
    return r.hit && r.object == here.object ? &r : nullptr;  // a GPU quad extrapolates its own object
  };
  const Raw* self = at(x, y);
  int c = along_x ? x : y;
  int partner = (c % 2 == 0) ? c + 1 : c - 1;
  int other = (c % 2 == 0) ? c - 1 : c + 1;
  const Raw* p = along_x ? at(partner, y) : at(x, partner);
  if (!p) p = along_x ? at(other, y) : at(x, other);
  if (!self || !p) return 0;
  return std::fabs(get(*p, light) - get(*self, light));
}

double get_d(const Raw& r, size_t i) { return r.d[i]; }
double get_s(const Raw& r, size_t i) { return r.s[i]; }
double get_rim(const Raw& r, size_t i) { return r.rim[i]; }
double get_d_sum(const Raw& r, size_t) { return r.d_sum; }
double get_rim_sum(const Raw& r, size_t) { return r.rim_sum; }

// Every stepped quantity's |grad| from `fw(get, light)`, the gradient length of one quantity.
template <typename GradientLength>
Widths widths_from(size_t lights, GradientLength fw) {
  Widths out;
  for (size_t i = 0; i < lights; ++i) {
    out.d.push_back(fw(get_d, i));
    out.s.push_back(fw(get_s, i));
    out.rim.push_back(fw(get_rim, i));
  }
  out.d_sum = fw(get_d_sum, 0);
  out.rim_sum = fw(get_rim_sum, 0);
  return out;
}

Widths widths_at(const std::vector<Raw>& grid, int w, int h, int x, int y, size_t lights) {
  return widths_from(lights, [&](double (*get)(const Raw&, size_t), size_t i) {
    return std::hypot(quad_difference(grid, w, h, x, y, true, get, i), quad_difference(grid, w, h, x, y, false, get, i));
  });
}

// The projected silhouette of the sphere: its tangent circle, as a polygon in pixels.
void build_silhouette(Context& c) {
  double dist = length(c.center);
  Vec3 axis = c.center * (1.0 / dist);
  Vec3 circle_center = c.center * (1 - c.radius * c.radius / (dist * dist));
  double rho = c.radius * std::sqrt(dist * dist - c.radius * c.radius) / dist;
  Vec3 e1 = normalize(std::fabs(axis.y) < 0.9 ? cross(axis, Vec3{0, 1, 0}) : cross(axis, Vec3{1, 0, 0}));
  Vec3 e2 = cross(axis, e1);
  const int n = 1440;
  for (int i = 0; i < n; ++i) {
    double th = 2 * kPi * i / n;
    Vec3 q = circle_center + (e1 * std::cos(th) + e2 * std::sin(th)) * rho;
    double ndc_x = (q.x / -q.z) / (c.tan_half * c.aspect), ndc_y = -(q.y / -q.z) / c.tan_half;
    c.silhouette.push_back({(ndc_x + 1) * c.width / 2, (ndc_y + 1) * c.height / 2, -q.z});
  }
}

// "Outline (inverted hull)": whether the point (px, py) off the sphere is covered by the hull.
bool in_outline(const Context& c, double px, double py) {
  const OutlineStyle& o = c.style->outline;
  if (!o.enabled || !c.outline) return false;
  // The hull moves object-space vertices by `width` along the normal, then the object is
  // scaled: a sphere of radius scale * (1 + width).
  if (o.unit == OutlineUnit::Model)
    return intersect(ray_direction(c, px, py), c.center, c.radius * (1 + o.width)).has_value();
  double best = 1e30, best_width = o.width;
  bool inside = false;
  const auto& s = c.silhouette;
  for (size_t i = 0, j = s.size() - 1; i < s.size(); j = i++) {
    // crossing-number test, and distance to the segment
    if (((s[i][1] > py) != (s[j][1] > py)) &&
        (px < (s[j][0] - s[i][0]) * (py - s[i][1]) / (s[j][1] - s[i][1]) + s[i][0]))
      inside = !inside;
    double ex = s[j][0] - s[i][0], ey = s[j][1] - s[i][1];
    double t = std::clamp(((px - s[i][0]) * ex + (py - s[i][1]) * ey) / (ex * ex + ey * ey + 1e-30), 0.0, 1.0);
    double dx = s[i][0] + t * ex - px, dy = s[i][1] + t * ey - py;
    double d2 = dx * dx + dy * dy;
    if (d2 < best) {
      best = d2;
      double depth = s[i][2];
      best_width = (o.fade_distance > 0 && depth > o.fade_distance) ? o.width * o.fade_distance / depth : o.width;
    }
  }
  return inside || std::sqrt(best) <= best_width;
}

// Vulkan's standard sample positions (VkPhysicalDeviceLimits::standardSampleLocations).
std::vector<std::array<double, 2>> sample_positions(int n) {
  switch (n) {
    case 2: return {{0.75, 0.75}, {0.25, 0.25}};
    case 4: return {{0.375, 0.125}, {0.875, 0.375}, {0.125, 0.625}, {0.625, 0.875}};
    case 8:
      return {{0.5625, 0.3125}, {0.4375, 0.6875}, {0.8125, 0.5625}, {0.3125, 0.1875},
              {0.1875, 0.8125}, {0.0625, 0.4375}, {0.6875, 0.9375}, {0.9375, 0.0625}};
    default: return {{0.5, 0.5}};
  }
}

double encode_srgb(double v) {
  if (!(v > 0)) return 0;
  if (v >= 1) return 1;
  return v <= 0.0031308 ? v * 12.92 : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
}

// The linear color and its sRGB encoding, as an R8G8B8A8_SRGB target stores it.
void store_pixel(ReferenceImage* out, int x, int y, const Vec3& color) {
  size_t idx = size_t(y) * out->width + x;
  out->linear[idx * 3] = color.x;
  out->linear[idx * 3 + 1] = color.y;
  out->linear[idx * 3 + 2] = color.z;
  uint8_t* px = out->srgb.at(x, y);
  px[0] = uint8_t(std::lround(encode_srgb(color.x) * 255));
  px[1] = uint8_t(std::lround(encode_srgb(color.y) * 255));
  px[2] = uint8_t(std::lround(encode_srgb(color.z) * 255));
  px[3] = 255;
}

int band_index(const StyleModel& s, double d) {
  switch (s.diffuse.mode) {
    case BandMode::Step: return d > s.diffuse.threshold ? 1 : 0;
    case BandMode::Bands: {
      int k = 0;
      for (auto& b : s.diffuse.bands) k += d > b.threshold ? 1 : 0;
      return k;
    }
    case BandMode::Curve: return std::min(int(d * 4), 3);
  }
  return 0;
}

// The GPU clips at the camera's near and far planes: a sphere crossing the near plane shows its
// outline hull's inside, one beyond the far plane vanishes. The reference traces unclipped rays,
// so it refuses a scene whose sphere, or its `model` outline hull (a sphere of radius
// scale * (1 + width); a `pixels` hull moves vertices in screen space only, not in depth),
// reaches either plane, rather than draw a picture the GPU cannot.
bool within_depth_range(const StyleModel& style, const render::Scene& scene, const Context& c, std::string* error) {
  auto text = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return std::string(buf);
  };
  for (size_t i = 0; i < c.scene.size(); ++i) {
    bool model_hull = c.lone && style.outline.enabled && c.outline && style.outline.unit == OutlineUnit::Model;
    double nearest = 0, farthest = 0;
    c.scene.view_depth_range(i, model_hull ? 1 + style.outline.width : 1, &nearest, &farthest);
    std::string what = c.lone ? "the sphere" + std::string(model_hull ? " (with its outline hull)" : "")
                              : "object " + std::to_string(i) + " (" + render::mesh_kind_name(scene.objects[i].mesh) + ")";
    if (nearest < scene.camera.near_z) {
      *error = what + " reaches nearer than the camera's near plane (" + text(scene.camera.near_z) +
               "), where the GPU clips it; the CPU reference does not clip: move the eye back or lower `near`";
      return false;
    }
    if (farthest > scene.camera.far_z) {
      *error = what + " reaches beyond the camera's far plane (" + text(scene.camera.far_z) +
               "), where the GPU clips it; the CPU reference does not clip: raise `far`";
      return false;
    }
  }
  return true;
}

// Whether the preset reads any texture map or control (docs/shading-model.md, "Maps").
bool uses_maps(const StyleModel& style) {
  const MapsStyle& m = style.maps;
  return m.base.present || m.shade.present || m.normal.present || m.control.present || m.emission.present ||
         m.shading_shift != ControlSource::None || m.specular_mask != ControlSource::None ||
         m.rim_mask != ControlSource::None;
}

// What every scene shares: image size, camera, lights in view space, the preset's colors.
void setup_context(const StyleModel& style, const render::Scene& scene, Context* c) {
  c->style = &style;
  c->width = scene.width;
  c->height = scene.height;
  c->tan_half = std::tan(scene.camera.fov_y_degrees * kPi / 360);
  c->aspect = double(scene.width) / double(scene.height);
  render::Mat4 view = scene.view();
  for (size_t i = 0; i < std::min<size_t>(scene.lights.size(), 4); ++i) {
    const render::Light& l = scene.lights[i];
    LightView lv;
    lv.directional = l.directional;
    lv.vec = l.directional ? normalize(transform_direction(view, normalize(l.direction))) : transform_point(view, l.position);
    lv.color = l.color;
    lv.range = l.range;
    lv.spot = l.spot();
    if (lv.spot) {
      lv.spot_axis = normalize(transform_direction(view, normalize(l.spot_direction)));
      lv.cone_cos = std::cos(l.spot_angle_degrees * kPi / 180);
      lv.cone_exponent = l.spot_attenuation;
    }
    c->lights.push_back(lv);
  }
  // "Received shadows": the hatch layer owns them when it draws (the toon pass then has none).
  const bool hatch_owns = hatching_draws(style.hatching) && style.shadows != ShadowMode::None;
  c->toon_shadows = hatch_owns ? ShadowMode::None : style.shadows;
  c->hatch_shadows = hatch_owns;
  c->base = lin(style.base_color);
  c->shade = lin(style.shade_color);
  c->ambient = lin(style.ambient_color);
  c->spec_color = lin(style.specular.color);
  c->rim_color = lin(style.rim.color);
  c->outline_color = lin(style.outline.color);
  c->background = scene.background;
  for (auto& b : style.diffuse.bands) c->band_colors.push_back(lin(b.color));
  if (style.diffuse.mode == BandMode::Curve) c->lut = bake_curve(style.diffuse.curve, style.diffuse.lut_size);
}

// "Hatching": the ink color and the pattern the layer reads, and how the ink joins the toon color.
struct Ink {
  bool on = false;
  bool folded = false;
  Vec3 color;
  ImageRGBA8 pattern;  // empty for procedural sources

  bool load(const StyleModel& style, std::string* error) {
    const HatchStyle& h = style.hatching;
    on = h.enabled;
    if (!on) return true;
    folded = h.passes == HatchPasses::Folded;
    color = lin(Color{h.shadow_color[0], h.shadow_color[1], h.shadow_color[2]});
    return h.source.kind == HatchSourceKind::Procedural || hatch_texture_image(h, &pattern, error);
  }
  // Layered, blending reads the target's stored toon color: an 8-bit UNORM target has clamped it
  // to 1. Folded, the toon shader mixes the ink into its own, unclamped color before the store.
  Vec3 over(const Vec3& toon, double alpha) const { return lerp(folded ? toon : clamp01(toon), color, alpha); }
};

// ---- Triangle meshes (docs/rendering.md, "The mesh reference") --------------------------------
// The object's own triangles rasterized in double precision, one sample at each pixel center:
// the toon pass (back faces culled) and the outline hull (front faces culled, drawn where it is
// not behind the toon surface), with the pipeline state of docs/shader-interface.md. Attributes
// are interpolated perspective-correctly (barycentrics weighted by 1/w), the normal renormalized,
// and shaded with the same per-pixel model as the sphere: the maps read with the interpolated uv,
// tangent and vertex color, the hatch layer evaluated at each fragment the toon pass kept.

// The toon vertex stage's outputs (toon.vert), what the rasterizer interpolates over a triangle.
struct Varyings {
  Vec3 position, normal;                    // view space
  Vec3 tangent;                             // view space: a surface direction moves with model_view
  double tangent_w = 1;                     // the bitangent's sign
  double u = 0, v = 0;                      // TEXCOORD_0
  std::array<double, 4> color{1, 1, 1, 1};  // the vertex color
};

// The varyings at barycentric weights (w0, w1, w2) of a triangle's three vertices.
Varyings blend(const Varyings& a, const Varyings& b, const Varyings& c, double w0, double w1, double w2) {
  Varyings out;
  out.position = a.position * w0 + b.position * w1 + c.position * w2;
  out.normal = a.normal * w0 + b.normal * w1 + c.normal * w2;
  out.tangent = a.tangent * w0 + b.tangent * w1 + c.tangent * w2;
  out.tangent_w = a.tangent_w * w0 + b.tangent_w * w1 + c.tangent_w * w2;
  out.u = a.u * w0 + b.u * w1 + c.u * w2;
  out.v = a.v * w0 + b.v * w1 + c.v * w2;
  for (size_t k = 0; k < 4; ++k) out.color[k] = a.color[k] * w0 + b.color[k] * w1 + c.color[k] * w2;
  return out;
}

// A vertex after the vertex stage: framebuffer x, y, 1/w, and the varyings.
struct ScreenVertex {
  double x = 0, y = 0, inv_w = 0;
  Varyings out;
};

// The nearest fragment at one pixel center so far.
struct MeshFragment {
  double inv_w = -1;       // 1/w of the nearest toon fragment; -1: none
  size_t triangle = 0;     // index of its first vertex in the index list
  double hull_inv_w = -1;  // the nearest hull (outline) fragment
};

double edge_function(const ScreenVertex& a, const ScreenVertex& b, double px, double py) {
  return (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
}

// One triangle of a pass, its vertices after the vertex stage.
struct ScreenTriangle {
  const ScreenVertex &a, &b, &c;
};

// The triangle's varyings at pixel center (px, py), perspective-correct, extrapolated past its
// edges when the point lies outside: what a GPU helper invocation of the same triangle computes
// for the other pixels of a 2x2 quad, and so what dFdx / dFdy and the texture's level of detail
// difference against.
Varyings interpolate(const ScreenTriangle& t, double px, double py) {
  double area = edge_function(t.a, t.b, t.c.x, t.c.y);
  double l0 = edge_function(t.b, t.c, px, py) / area, l1 = edge_function(t.c, t.a, px, py) / area, l2 = 1 - l0 - l1;
  double inv_w = l0 * t.a.inv_w + l1 * t.b.inv_w + l2 * t.c.inv_w;
  return blend(t.a.out, t.b.out, t.c.out, l0 * t.a.inv_w / inv_w, l1 * t.b.inv_w / inv_w, l2 * t.c.inv_w / inv_w);
}

// The uv footprint of pixel (x, y)'s 2x2 quad on triangle t: coarse derivatives (the quad's first
// pixel against its row and column partners, as the sphere's uv_footprint takes them), all on the
// one triangle; no wrap, a triangle's uv has no seam.
double triangle_uv_footprint(const ScreenTriangle& t, int x, int y) {
  const double qx = (x & ~1) + 0.5, qy = (y & ~1) + 0.5;
  Varyings first = interpolate(t, qx, qy), right = interpolate(t, qx + 1, qy), below = interpolate(t, qx, qy + 1);
  auto step = [&](const Varyings& o) { return std::max(std::fabs(o.u - first.u), std::fabs(o.v - first.v)); };
  return std::max(step(right), step(below));
}

// "Alpha cutout": whether the fragment of triangle t at pixel (x, y) is discarded. The toon and
// the outline pass both read the base map at their own interpolated uv (outline.vert passes the
// hull vertex's uv), so each pass decides on its own triangles; a discarded fragment writes no
// depth, so what lies behind it can show.
bool cut_away(const Context& c, const ScreenTriangle& t, int x, int y) {
  if (!c.maps || c.style->maps.alpha != AlphaMode::Cutout) return false;
  Varyings at = interpolate(t, x + 0.5, y + 0.5);
  return base_alpha(c.images, at.u, at.v, triangle_uv_footprint(t, x, y)) < c.style->maps.alpha_threshold;
}

// Rasterizes triangle t at pixel centers. Front-facing, as the GPU decides it with
// counter-clockwise front faces and a y-down framebuffer, is a negative signed area here.
// `visit(x, y, inv_w)` gets each covered pixel and the fragment's 1/w.
template <typename Visit>
void rasterize(const ScreenTriangle& t, bool want_front, int width, int height, Visit visit) {
  const ScreenVertex &a = t.a, &b = t.b, &c = t.c;
  double area = edge_function(a, b, c.x, c.y);
  if (area == 0 || (area < 0) != want_front) return;
  int x0 = std::max(0, int(std::floor(std::min({a.x, b.x, c.x}) - 0.5)));
  int x1 = std::min(width - 1, int(std::ceil(std::max({a.x, b.x, c.x}) - 0.5)));
  int y0 = std::max(0, int(std::floor(std::min({a.y, b.y, c.y}) - 0.5)));
  int y1 = std::min(height - 1, int(std::ceil(std::max({a.y, b.y, c.y}) - 0.5)));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      double px = x + 0.5, py = y + 0.5;
      double l0 = edge_function(b, c, px, py) / area, l1 = edge_function(c, a, px, py) / area;
      double l2 = 1 - l0 - l1;
      if (l0 < 0 || l1 < 0 || l2 < 0) continue;
      visit(x, y, l0 * a.inv_w + l1 * b.inv_w + l2 * c.inv_w);
    }
}

Vec3 vec3_of(const float* f) { return {f[0], f[1], f[2]}; }

// The vertex stage of the toon pass (toon.vert) or of the outline hull (outline.vert,
// docs/shading-model.md "Outline"), evaluated in double precision.
struct VertexStage {
  const render::Scene* scene;
  render::Mat4 model_view, projection, normal_matrix;
  bool project(const Varyings& varyings, double dx_px, double dy_px, ScreenVertex* out, std::string* error) const {
    const Vec3& p = varyings.position;
    auto clip = transform4(projection, {p.x, p.y, p.z, 1});
    const render::Camera& cam = scene->camera;
    if (-p.z < cam.near_z || -p.z > cam.far_z) {
      *error = "the mesh reaches outside the camera's near and far planes, where the GPU clips it; the CPU reference "
               "does not clip: move the eye or change `near` / `far`";
      return false;
    }
    double w = clip[3];
    out->x = (clip[0] / w + 1) * scene->width / 2 + dx_px;
    out->y = (clip[1] / w + 1) * scene->height / 2 + dy_px;
    out->inv_w = 1 / w;
    out->out = varyings;
    return true;
  }
  bool toon(const render::Vertex& v, ScreenVertex* out, std::string* error) const {
    Varyings o;
    o.position = transform_point(model_view, vec3_of(v.position));
    o.normal = transform_direction(normal_matrix, vec3_of(v.normal));
    o.tangent = transform_direction(model_view, vec3_of(v.tangent));
    o.tangent_w = v.tangent[3];
    o.u = v.uv[0], o.v = v.uv[1];
    o.color = {v.color[0], v.color[1], v.color[2], v.color[3]};
    return project(o, 0, 0, out, error);
  }
  // `n` is the normal the hull moves along (the mesh's own or the smoothed one). The hull passes
  // on only uv (for the cutout); its position is the moved one.
  bool hull(const render::Vertex& v, const Vec3& n, const OutlineStyle& o, ScreenVertex* out,
            std::string* error) const {
    Varyings hull_out;
    hull_out.u = v.uv[0], hull_out.v = v.uv[1];
    if (o.unit == OutlineUnit::Model) {
      hull_out.position = transform_point(model_view, vec3_of(v.position) + n * o.width);
      return project(hull_out, 0, 0, out, error);
    }
    Vec3 p = transform_point(model_view, vec3_of(v.position));
    auto clip = transform4(projection, {p.x, p.y, p.z, 1});
    Vec3 nv = transform_direction(normal_matrix, n);
    auto n_clip = transform4(projection, {nv.x, nv.y, nv.z, 0});
    // The normal's direction in pixels; the clip offset dir * width * 2 / viewport * w moves the
    // vertex by `width` pixels on screen: the same as moving its framebuffer position.
    double nx = n_clip[0] * scene->width, ny = n_clip[1] * scene->height, len = std::hypot(nx, ny);
    double width = o.width;
    if (o.fade_distance > 0) width *= std::min(1.0, o.fade_distance / std::max(clip[3], 1e-6));
    double dx = len > 1e-6 ? nx / len * width : 0, dy = len > 1e-6 ? ny / len * width : 0;
    hull_out.position = p;
    return project(hull_out, dx, dy, out, error);
  }
};

// "Feathers" on a mesh: |grad| of each stepped quantity from the differences to the other pixel
// of the same quad column and row, both evaluated on this fragment's own triangle.
Widths triangle_widths(const Context& c, const Raw& self, const Raw& along_x, const Raw& along_y) {
  return widths_from(c.lights.size(), [&](double (*get)(const Raw&, size_t), size_t i) {
    return std::hypot(get(along_x, i) - get(self, i), get(along_y, i) - get(self, i));
  });
}

// Light 0's received shadow at view-space point p (normal n) of the mesh: 0 when a ray toward the
// light meets one of its triangles turned toward the light (the faces the shadow pass stores, as
// TracedScene decides it for the exact shapes), else 1. Möller-Trumbore against every triangle.
double mesh_shadow(const Context& c, const std::vector<ScreenVertex>& v, const std::vector<uint32_t>& indices,
                   const Vec3& p, const Vec3& n) {
  if ((c.toon_shadows == ShadowMode::None && !c.hatch_shadows) || c.lights.empty()) return 1;
  const LightView& key = c.lights[0];
  const Vec3 toward = key.directional ? key.vec : safe_normalize(key.vec - p);
  const double t_max = key.directional ? std::numeric_limits<double>::infinity() : length(key.vec - p);
  const double offset = 1e-6 * (1 + length(p));  // off the surface: the point's own face does not count
  const Vec3 origin = p + n * offset;
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const Vec3 &a = v[indices[t]].out.position, &b = v[indices[t + 1]].out.position,
               &d = v[indices[t + 2]].out.position;
    Vec3 e1 = b - a, e2 = d - a;
    if (dot(cross(e1, e2), toward) <= 0) continue;  // turned away from the light: culled there
    Vec3 pv = cross(toward, e2);
    double det = dot(e1, pv);
    if (std::fabs(det) < 1e-30) continue;
    double inv = 1 / det;
    Vec3 tv = origin - a;
    double u = dot(tv, pv) * inv;
    if (u < 0 || u > 1) continue;
    Vec3 qv = cross(tv, e1);
    double w = dot(toward, qv) * inv;
    if (w < 0 || u + w > 1) continue;
    double hit = dot(e2, qv) * inv;
    if (hit > offset && hit < t_max) return 0;
  }
  return 1;
}

// The mesh after the vertex stage of both passes, triangle by triangle.
struct MeshPasses {
  const std::vector<uint32_t>* indices = nullptr;
  std::vector<ScreenVertex> toon, hull;  // hull: empty without an outline pass
  ScreenTriangle triangle(const std::vector<ScreenVertex>& pass, size_t first) const {
    return {pass[(*indices)[first]], pass[(*indices)[first + 1]], pass[(*indices)[first + 2]]};
  }
};

// The unstepped terms of toon triangle t's fragment at pixel (px, py), the maps read at the
// level of detail of its quad's uv `footprint`.
Raw triangle_raw(const Context& c, const MeshPasses& m, const ScreenTriangle& t, double footprint, int px, int py) {
  Varyings at = interpolate(t, px + 0.5, py + 0.5);
  SurfacePoint point;
  point.normal = safe_normalize(at.normal);
  point.tangent = at.tangent;
  point.tangent_w = at.tangent_w;
  point.color = at.color;
  point.u = at.u, point.v = at.v;
  point.footprint = footprint;
  return raw_with_maps(c, at.position, point, mesh_shadow(c, m.toon, *m.indices, at.position, point.normal));
}

// The toon pass (back faces culled, depth test less-or-equal: nearer is a larger 1/w) and the
// outline hull (front faces culled), each fragment kept unless the cutout discards it.
void rasterize_passes(const Context& c, const MeshPasses& m, int W, int H, std::vector<MeshFragment>* frags) {
  for (size_t t = 0; t + 2 < m.indices->size(); t += 3) {
    ScreenTriangle tri = m.triangle(m.toon, t);
    rasterize(tri, true, W, H, [&](int x, int y, double inv_w) {
      MeshFragment& f = (*frags)[size_t(y) * W + x];
      if (inv_w < f.inv_w || cut_away(c, tri, x, y)) return;
      f.inv_w = inv_w;
      f.triangle = t;
    });
  }
  if (m.hull.empty()) return;
  for (size_t t = 0; t + 2 < m.indices->size(); t += 3) {
    ScreenTriangle tri = m.triangle(m.hull, t);
    rasterize(tri, false, W, H, [&](int x, int y, double inv_w) {
      MeshFragment& f = (*frags)[size_t(y) * W + x];
      if (inv_w > f.hull_inv_w && !cut_away(c, tri, x, y)) f.hull_inv_w = inv_w;
    });
  }
}

bool render_mesh_reference(const StyleModel& style, const render::Scene& scene, const ReferenceOptions& options,
                           ReferenceImage* out, std::string* error) {
  if (options.samples != 1) {
    *error = "the mesh reference models one sample per pixel; compare a mesh or model with --aa 1";
    return false;
  }
  Context c;
  setup_context(style, scene, &c);
  c.maps = uses_maps(style);
  if (c.maps && !load_map_images(style.maps, &c.images, error)) return false;
  // "Hatching": the layered pass draws the toon pass's triangles again with a less-or-equal depth
  // test, so the ink lands on the fragment the toon pass kept, at its own position and
  // interpolated normal (not the normal map's); folded, the toon shader computes the same.
  Ink ink;
  HatchLayer hatch;
  if (!ink.load(style, error) || (ink.on && !hatch.init(style, scene, ink.pattern, 0.0, error))) return false;
  const render::SceneObject& object = scene.objects[0];
  const render::Mesh mesh = render::object_mesh(object);
  VertexStage stage{&scene, scene.view() * scene.model(object), scene.projection(), {}};
  stage.normal_matrix = transpose(inverse(stage.model_view));
  const int W = scene.width, H = scene.height;

  MeshPasses passes;
  passes.indices = &mesh.indices;
  passes.toon.resize(mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i)
    if (!stage.toon(mesh.vertices[i], &passes.toon[i], error)) return false;
  const OutlineStyle& o = style.outline;
  if (o.enabled && o.width > 0 && object.outline) {
    const bool smoothed = o.normals == OutlineNormals::Smoothed || object.smooth_hull;
    passes.hull.resize(mesh.vertices.size());
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
      const render::Vertex& v = mesh.vertices[i];
      if (!stage.hull(v, vec3_of(smoothed ? v.smooth_normal : v.normal), o, &passes.hull[i], error)) return false;
    }
  }
  std::vector<MeshFragment> frags(size_t(W) * H);
  rasterize_passes(c, passes, W, H, &frags);

  out->width = W;
  out->height = H;
  out->linear.assign(size_t(W) * H * 3, 0);
  out->info.assign(size_t(W) * H, PixelInfo{});
  out->srgb = ImageRGBA8(W, H);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      size_t idx = size_t(y) * W + x;
      const MeshFragment& f = frags[idx];
      PixelInfo& info = out->info[idx];
      Vec3 color = c.background;
      // The hull is drawn after the toon pass with the same depth test: it shows where it is not
      // behind the surface.
      if (f.hull_inv_w >= 0 && f.hull_inv_w >= f.inv_w) {
        info.region = Region::Outline;
        color = c.outline_color;
      } else if (f.inv_w >= 0) {
        // The pixel and the other pixel of its quad's row and column, all on its own triangle,
        // with the quad's one level of detail.
        ScreenTriangle tri = passes.triangle(passes.toon, f.triangle);
        double footprint = c.maps ? triangle_uv_footprint(tri, x, y) : 0;
        Raw self = triangle_raw(c, passes, tri, footprint, x, y);
        Raw rx = triangle_raw(c, passes, tri, footprint, x ^ 1, y);
        Raw ry = triangle_raw(c, passes, tri, footprint, x, y ^ 1);
        color = shade(c, self, triangle_widths(c, self, rx, ry), &info);
        if (ink.on) {
          Varyings at = interpolate(tri, x + 0.5, y + 0.5);
          double alpha = hatch.at(x + 0.5, y + 0.5, at.position, safe_normalize(at.normal), self.shadow).alpha;
          color = ink.over(color, alpha);
        }
        info.region = Region::Surface;
        info.band = band_index(style, info.d);
      }
      store_pixel(out, x, y, color);
    }
  return true;
}

}  // namespace

double feathered_step(double edge, double w, double x) { return smoothstep(edge, edge + std::max(w, kTieWidth), x); }

double feather_width(double px, double gradient) { return std::min(px * gradient, kMaxFeather); }

std::vector<double> bake_curve(const std::vector<CurvePoint>& pts, int size) {
  std::vector<double> lut(std::max(size, 2));
  for (size_t i = 0; i < lut.size(); ++i) {
    double x = double(i) / double(lut.size() - 1);
    double y = pts.empty() ? x : pts.front().y;
    if (!pts.empty() && x >= pts.back().x) y = pts.back().y;
    for (size_t k = 0; k + 1 < pts.size(); ++k) {
      if (x >= pts[k].x && x <= pts[k + 1].x) {
        double span = pts[k + 1].x - pts[k].x;
        double t = span > 0 ? (x - pts[k].x) / span : 0;
        y = pts[k].y + t * (pts[k + 1].y - pts[k].y);
        break;
      }
    }
    lut[i] = y;
  }
  return lut;
}

// u = clamp(x) * (n - 1) / n + 0.5 / n in texture space is texel coordinate u * n - 0.5 =
// clamp(x) * (n - 1): linear filtering between texels floor() and floor() + 1.
double sample_band_lut(const std::vector<double>& lut, double x) {
  if (lut.empty()) return 0;
  double t = clamp01(x) * double(lut.size() - 1);
  size_t i0 = std::min(size_t(std::floor(t)), lut.size() - 1);
  size_t i1 = std::min(i0 + 1, lut.size() - 1);
  double f = t - double(i0);
  return lut[i0] + (lut[i1] - lut[i0]) * f;
}

bool render_reference(const StyleModel& style, const render::Scene& scene, const ReferenceOptions& options,
                      ReferenceImage* out, std::string* error) {
  auto start = std::chrono::steady_clock::now();
  if (scene.objects.empty()) {
    *error = "the CPU reference needs at least one object";
    return false;
  }
  // One object that is not a sphere (a cube, a plane, a torus, a model) is the mesh reference:
  // its own triangles, with outlines; several objects are traced as exact shapes.
  const render::SceneObject& first = scene.objects[0];
  const bool sphere = !first.model && (first.mesh == render::MeshKind::UvSphere || first.mesh == render::MeshKind::IcoSphere);
  if (scene.objects.size() == 1 && !sphere) {
    if (!render_mesh_reference(style, scene, options, out, error)) return false;
    out->ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return true;
  }
  for (const auto& o : scene.objects)
    if (o.model) {
      *error = "the CPU reference draws a model only as the scene's one object";
      return false;
    }
  Context c;
  setup_context(style, scene, &c);
  if (!c.scene.build(scene, error)) return false;
  c.lone = c.scene.lone_sphere(&c.center, &c.radius);
  // The outline hull and MSAA's off-surface shading are modelled for the lone sphere only.
  if (!c.lone) {
    bool outlined = false;
    for (const auto& o : scene.objects) outlined = outlined || o.outline;
    if (style.outline.enabled && outlined) {
      *error = "the CPU reference draws outlines around a lone sphere only: turn the objects' `outline` off to "
               "compare a scene of several objects";
      return false;
    }
    if (options.samples > 1) {
      *error = "the CPU reference models MSAA on a lone sphere only: compare a scene of several objects at 1 sample";
      return false;
    }
  }
  c.outline = c.lone && scene.objects[0].outline;
  if (c.lone && length(c.center) <= c.radius * 1.0001) {
    *error = "the camera is inside the sphere";
    return false;
  }
  if (!within_depth_range(style, scene, c, error)) return false;
  render::Mat4 view = scene.view();
  if (c.lone) build_silhouette(c);
  c.model_view = view * scene.model(scene.objects[0]);
  c.maps = uses_maps(style);
  // "Maps": the uv layout the reference samples is the sphere's (reference/map_reference.h).
  if (c.maps && !c.lone) {
    *error = "the CPU reference samples texture maps on a lone sphere only: compare a scene of several objects "
             "with a preset without maps";
    return false;
  }
  if (c.maps && !load_map_images(style.maps, &c.images, error)) return false;

  // The hatch layer, blended over the toon color where the sphere covers a sample.
  Ink ink;
  HatchReference hatch;
  if (!ink.load(style, error) ||
      (ink.on && !render_hatch_reference(style, scene, ink.pattern, 0.0, &hatch, error)))
    return false;
  auto hatched = [&](const Vec3& toon, size_t idx) { return ink.on ? ink.over(toon, hatch.pixels[idx].alpha) : toon; };

  const int W = scene.width, H = scene.height;
  std::vector<Geometry> geo(size_t(W) * H);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) geo[size_t(y) * W + x] = geometry(c, x + 0.5, y + 0.5, false);
  std::vector<Raw> grid(size_t(W) * H);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) grid[size_t(y) * W + x] = raw_terms(c, geo[size_t(y) * W + x], uv_footprint(geo, W, H, x, y));
  if (c.maps && style.maps.alpha == AlphaMode::Cutout)  // "Maps": a cut pixel shows what is behind it
    for (Raw& r : grid)
      if (r.hit && r.surface.alpha < style.maps.alpha_threshold) r = Raw{};

  out->width = W;
  out->height = H;
  out->linear.assign(size_t(W) * H * 3, 0);
  out->info.assign(size_t(W) * H, PixelInfo{});
  out->srgb = ImageRGBA8(W, H);
  auto samples = sample_positions(options.samples);
  const Widths no_width{std::vector<double>(c.lights.size()), std::vector<double>(c.lights.size()),
                        std::vector<double>(c.lights.size()), 0, 0};
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      size_t idx = size_t(y) * W + x;
      const Raw& center = grid[idx];
      PixelInfo& info = out->info[idx];
      std::optional<Vec3> center_color;
      if (center.hit) {
        center_color = shade(c, center, widths_at(grid, W, H, x, y, c.lights.size()), &info);
        info.region = Region::Surface;
        info.band = band_index(style, info.d);
      } else if (in_outline(c, x + 0.5, y + 0.5)) {
        info.region = Region::Outline;
      }
      Vec3 sum;
      for (auto& sp : samples) {
        double px = x + sp[0], py = y + sp[1];
        bool on_sphere = samples.size() == 1 ? center.hit : c.scene.trace({0, 0, 0}, ray_direction(c, px, py)).has_value();
        if (on_sphere) {
          // shading runs once per pixel (at its center) and covers every sample it owns
          if (!center_color)
            center_color = shade(c, raw_terms(c, geometry(c, x + 0.5, y + 0.5, true), extended_footprint(c, x, y)),
                                 no_width, nullptr);
          sum = sum + hatched(*center_color, idx);
        } else if (samples.size() == 1 ? info.region == Region::Outline : in_outline(c, px, py)) {
          sum = sum + c.outline_color;
        } else {
          sum = sum + c.background;
        }
      }
      store_pixel(out, x, y, sum * (1.0 / double(samples.size())));
    }
  out->ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return true;
}

}  // namespace toonc::reference
