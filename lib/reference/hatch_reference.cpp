// Follows docs/shading-model.md#hatching section by section, on its own (no shared code with
// the shader library): depth, tile coordinates, pattern lookup, coverage, alpha.
#include "reference/hatch_reference.h"

#include <algorithm>
#include <cmath>

#include "reference/reference.h"
#include "reference/scene_trace.h"
#include "texture/hatch_texture.h"

namespace toonc::reference {

using render::Vec3;

namespace {

constexpr double kPi = 3.14159265358979323846;
double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

// "Banded light": how lit the toon bands make diffuse d (the toon pass's hard band edges).
double banded_light(const DiffuseStyle& d, const std::vector<double>& lut, double x, double eps, bool* ambiguous) {
  auto above = [&](double t) {
    if (std::abs(x - t) < eps) *ambiguous = true;
    return feathered_step(t, 0, x);  // the hard step with the tie rule ("Ties")
  };
  switch (d.mode) {
    case BandMode::Step: return above(d.threshold);
    case BandMode::Bands: {
      double lit = 0;
      for (const Band& b : d.bands) lit += above(b.threshold) / double(d.bands.size());
      return lit;
    }
    case BandMode::Curve: {
      double curve = sample_band_lut(lut, x);
      // A steep rise in the curve is a band edge: the mesh's normal error can cross it.
      double slope = std::abs(sample_band_lut(lut, x + eps) - sample_band_lut(lut, x - eps));
      if (slope > 0.05) *ambiguous = true;
      return d.log2_remap ? clamp01(std::log2(1 + curve)) : clamp01(curve);
    }
  }
  return 0;
}

// "Procedural patterns": the value field (0 on a stroke's centre line).
double procedural_value(HatchPattern p, double u, double v) {
  auto tri = [](double a) { return std::abs(a - std::floor(a) - 0.5) * 2; };
  switch (p) {
    case HatchPattern::Lines: return tri(v);
    case HatchPattern::CrossHatch: return std::min(tri(v), 0.5 + 0.5 * tri((u + v) * 0.70710678));
    case HatchPattern::Dots: {
      double fu = u - std::floor(u) - 0.5, fv = v - std::floor(v) - 0.5;
      return std::sqrt(fu * fu + fv * fv) * 1.41421356;
    }
  }
  return 1;
}

}  // namespace

double sample_bilinear_repeat(const ImageRGBA8& level, double u, double v, int c) {
  double x = u * level.width - 0.5, y = v * level.height - 0.5;
  double fx = std::floor(x), fy = std::floor(y);
  double ax = x - fx, ay = y - fy;
  auto texel = [&](double i, double j) {
    int ii = int(((long long)i % level.width + level.width) % level.width);
    int jj = int(((long long)j % level.height + level.height) % level.height);
    return level.at(ii, jj)[c] / 255.0;
  };
  double top = texel(fx, fy) * (1 - ax) + texel(fx + 1, fy) * ax;
  double bottom = texel(fx, fy + 1) * (1 - ax) + texel(fx + 1, fy + 1) * ax;
  return top * (1 - ay) + bottom * ay;
}

double sample_trilinear_repeat(const std::vector<ImageRGBA8>& chain, double u, double v, double lod, int c) {
  lod = std::clamp(lod, 0.0, double(chain.size() - 1));
  int lo = int(std::floor(lod));
  int hi = std::min(lo + 1, int(chain.size()) - 1);
  double t = lod - lo;
  double a = sample_bilinear_repeat(chain[size_t(lo)], u, v, c);
  return t > 0 ? a * (1 - t) + sample_bilinear_repeat(chain[size_t(hi)], u, v, c) * t : a;
}

bool HatchLayer::init(const StyleModel& style, const render::Scene& scene, const ImageRGBA8& pattern, double eps,
                      std::string* error) {
  const HatchStyle& h = style.hatching;
  if (!h.enabled || h.space != HatchSpace::Screen) {
    *error = "the hatch reference models enabled, screen-space hatching only";
    return false;
  }
  textured_ = h.source.kind != HatchSourceKind::Procedural;
  if (textured_ && pattern.empty()) {
    *error = "the style's hatch source is a texture but none was given";
    return false;
  }
  style_ = &style;
  eps_ = eps;
  pattern_width_ = pattern.width;
  chain_ = textured_ ? box_mip_chain(pattern) : std::vector<ImageRGBA8>{};
  lut_ = style.diffuse.mode == BandMode::Curve ? bake_curve(style.diffuse.curve, style.diffuse.lut_size)
                                                : std::vector<double>{};
  render::Mat4 view = scene.view();
  // Light 0, the key light, in view space; its received shadow when the layer reads them (the
  // caller's style has shadows none where the scene receives none).
  has_key_ = !scene.lights.empty();
  if (has_key_) {
    const render::Light& key = scene.lights[0];
    key_directional_ = key.directional;
    key_vec_ = key.directional ? render::normalize(render::transform_direction(view, key.direction))
                               : render::transform_point(view, key.position);
  }
  tile_px_ = std::max(h.scale * scene.height, 0.0001);
  angle_ = h.rotation_degrees * kPi / 180;
  // "Mip level": log2 of texels per pixel, one level sharper.
  lod_ = textured_ ? std::max(std::log2(pattern.width / tile_px_) - 1.0, 0.0) : 0.0;
  return true;
}

bool HatchLayer::reads_shadows() const { return style_->shadows != ShadowMode::None && has_key_; }

Vec3 HatchLayer::toward_key(const Vec3& p) const {
  if (!has_key_) return {};
  return key_directional_ ? key_vec_ : render::normalize(key_vec_ - p);
}

double HatchLayer::key_distance(const Vec3& p) const {
  return key_directional_ ? 1e300 : render::length(key_vec_ - p);
}

HatchPixel HatchLayer::at(double fx, double fy, const Vec3& p, const Vec3& n, double shadow) const {
  const HatchStyle& h = style_->hatching;
  HatchPixel px;
  double n_dot_l = has_key_ ? dot(n, toward_key(p)) : -1.0;
  double light = 0;
  if (h.tone == HatchTone::Banded) {
    light = banded_light(style_->diffuse, lut_, clamp01(n_dot_l), eps_, &px.ambiguous);
  } else {
    light = clamp01((n_dot_l + 1) / std::max(h.tone_start + 1, 0.0001));
  }
  // "Shadow depth": 1 - light x light 0's received shadow.
  px.depth = clamp01(1 - light * (reads_shadows() ? shadow : 1));
  // The surface's own shadow starts at N.L = 0, where the tone may still have light: a jump in
  // the ink, and so a band edge, where the GPU's interpolated normal may fall on either side.
  if (reads_shadows() && light > 0 && std::abs(n_dot_l) < eps_) px.ambiguous = true;
  if (px.depth <= 0) return px;
  // "Screen tile coordinates", rotated counter-clockwise.
  double u0 = fx / tile_px_, v0 = fy / tile_px_;
  double u = std::cos(angle_) * u0 - std::sin(angle_) * v0, v = std::sin(angle_) * u0 + std::cos(angle_) * v0;
  double coverage = 0;
  if (h.source.kind == HatchSourceKind::RgbTexture) {
    double ink[3];
    for (int c = 0; c < 3; ++c) ink[c] = 1 - sample_trilinear_repeat(chain_, u, v, lod_, c);
    double level = px.depth * 3;
    coverage = ink[0] + (ink[1] - ink[0]) * clamp01(level - 1);
    coverage = coverage + (ink[2] - coverage) * clamp01(level - 2);
    px.alpha_per_value = 1;  // coverage is the filtered texel itself
  } else {
    double value =
        textured_ ? sample_trilinear_repeat(chain_, u, v, lod_, 0) : procedural_value(h.source.pattern, u, v);
    double density = px.depth * h.max_density;
    double w = h.edge_softness;  // procedural: at least one pixel's change of the value (fwidth)
    if (!textured_) {
      double per_px = 2.0 / tile_px_ * 1.5;  // the steepest the value field changes per pixel, about
      w = std::max(w, per_px);
      px.ambiguous = px.ambiguous || std::abs(density - value) < w + eps_;
    }
    if (w > 0) {
      coverage = clamp01((density - value) / std::max(w, 0.00001));
      // On the soft edge an error e in the filtered value moves alpha by e / w.
      // (Within epsilon of the edge's ends too: the GPU's value may fall just inside it.)
      if (density - value > -eps_ && density - value < w + eps_) px.alpha_per_value = 1 / w;
    } else {
      coverage = density > value ? 1 : 0;
      if (std::abs(density - value) < eps_) px.ambiguous = true;
    }
  }
  // "Mip detail": a threshold texture fades to its mean coverage where its strokes blur.
  if (h.source.kind == HatchSourceKind::ThresholdTexture) {
    double detail = clamp01(std::log2(pattern_width_ / 32.0) - lod_);
    coverage = px.depth * h.max_density + (coverage - px.depth * h.max_density) * detail;
    px.alpha_per_value *= detail;
  }
  // "Ink alpha": lighter shade less pronounced.
  double opacity = h.light_shade_opacity + (h.opacity - h.light_shade_opacity) * px.depth;
  px.alpha = clamp01(coverage) * opacity;
  px.alpha_per_value *= opacity;
  return px;
}

bool render_hatch_reference(const StyleModel& style, const render::Scene& scene, const ImageRGBA8& pattern,
                            double eps, HatchReference* out, std::string* error) {
  HatchLayer layer;
  if (!layer.init(style, scene, pattern, eps, error)) return false;
  TracedScene traced;
  if (!traced.build(scene, error)) return false;
  Vec3 center;
  double radius = 1;
  const bool lone = traced.lone_sphere(&center, &radius);
  double tan_half = std::tan(scene.camera.fov_y_degrees * kPi / 360), aspect = double(scene.width) / scene.height;
  out->width = scene.width, out->height = scene.height;
  out->pixels.assign(size_t(scene.width) * scene.height, {});
  for (int y = 0; y < scene.height; ++y)
    for (int x = 0; x < scene.width; ++x) {
      double fx = x + 0.5, fy = y + 0.5;  // the pixel centre, as gl_FragCoord
      Vec3 dir = render::normalize(Vec3{(2 * fx / scene.width - 1) * tan_half * aspect,
                                        -(2 * fy / scene.height - 1) * tan_half, -1});
      auto surface = traced.trace({0, 0, 0}, dir);
      if (!surface && !lone) continue;
      // Off the lone sphere: the ray's closest approach, as the GPU extrapolates attributes for
      // an MSAA edge pixel whose centre lies outside the mesh (reference.h says the same).
      Vec3 hit = surface ? surface->p : dir * dot(dir, center);
      Vec3 n = surface ? surface->n : render::normalize(hit - center);
      // Light 0's received shadow: a shadow ray (reference/scene_trace.h).
      double shadow = layer.reads_shadows()
                          ? traced.received_shadow(hit, n, layer.toward_key(hit), layer.key_distance(hit))
                          : 1;
      HatchPixel& px = out->pixels[size_t(y) * scene.width + x];
      px = layer.at(fx, fy, hit, n, shadow);
      px.surface = surface.has_value();
    }
  return true;
}

}  // namespace toonc::reference
