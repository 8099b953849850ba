// The hatch pass on lavapipe against the independent CPU hatch reference (lib/reference/
// hatch_reference.h), GLSL against HLSL, and the stability cases of the issue: viewport 1x1,
// extreme aspect ratios, pattern scale 0 and huge, shadow depth exactly 0 and 1.
//
// How the GPU's ink alpha is measured: the preset is rendered into a float target twice, once
// with its hatching and once without; with black ink the hatched color is toon x (1 - alpha), so
// alpha = 1 - hatched / toon on the brightest channel.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "compare/render_check.h"
#include "pipeline/pipeline.h"
#include "reference/hatch_reference.h"
#include "render/preset_input.h"
#include "render_test_util.h"
#include "texture/hatch_texture.h"

namespace toonc {
namespace {

render::Renderer& renderer() {
  std::string why;
  render::Renderer* r = testing::shared_renderer(&why);
  if (!r) throw std::runtime_error(why);
  return *r;
}

// The study's week-4 look with a flat, mid-gray toon under it, so that alpha is measurable
// everywhere (a black shade color would hide the ink).
StyleModel hatch_style() {
  StyleModel s;
  s.name = "hatch_test";
  s.base_color = {0.8, 0.8, 0.8};
  s.shade_color = {0.6, 0.6, 0.6};
  s.ambient_color = {0.1, 0.1, 0.1};
  s.diffuse.mode = BandMode::Curve;
  s.diffuse.curve = {{0, 0}, {0.2, 0}, {0.25, 0.6}, {0.6, 0.6}, {0.65, 1}, {1, 1}};
  s.diffuse.log2_remap = true;
  s.shadows = ShadowMode::After;
  s.hatching.enabled = true;
  s.hatching.scale = 0.2;
  s.hatching.max_density = 0.9;
  s.hatching.shadow_color[0] = s.hatching.shadow_color[1] = s.hatching.shadow_color[2] = 0;
  return s;
}

struct Rendered {
  render::RenderOutput out;
  bool ok = false;
  std::string error;
};

// The style compiled once per process for both targets (shader compiles dominate the time).
const BuildResult& built(const StyleModel& style) {
  static std::vector<std::pair<StyleModel, BuildResult>> cache;
  auto same = [&](const StyleModel& a) {
    const HatchStyle &x = a.hatching, &y = style.hatching;
    return x.enabled == y.enabled && x.passes == y.passes && x.space == y.space &&
           x.shadow_color == y.shadow_color && a.base_color == style.base_color &&
           a.ambient_color == style.ambient_color && a.shade_color == style.shade_color &&
           x.source.kind == y.source.kind && x.source.pattern == y.source.pattern &&
           x.tone == y.tone && x.scale == y.scale && x.rotation_degrees == y.rotation_degrees &&
           x.tone_start == y.tone_start && x.max_density == y.max_density && a.diffuse.shape == style.diffuse.shape &&
           a.diffuse.mode == style.diffuse.mode && a.diffuse.threshold == style.diffuse.threshold;
  };
  for (const auto& [s, b] : cache)
    if (same(s)) return b;
  BuildOptions options;
  options.targets = {Target::Glsl, Target::Hlsl};
  cache.emplace_back(style, compile_style(style, style.name + ".json", options));
  return cache.back().second;
}

Rendered render_style(const StyleModel& style, const render::Scene& scene, Target target) {
  Rendered r;
  const BuildResult& build = built(style);
  if (!build.shaders_ok) {
    r.error = build.diagnostics.format();
    return r;
  }
  render::RenderInput input;
  if (!render::make_render_input(build, target, &input, &r.error)) return r;
  render::RenderOptions ro;
  ro.float_target = true;
  render::RenderError error;
  r.ok = renderer().render(scene, input, ro, &r.out, &error);
  r.error = error.message;
  return r;
}

// Per-pixel GPU alpha (NaN where the toon is too dark to measure it).
std::vector<double> gpu_alpha(const StyleModel& hatched, const render::Scene& scene, Target target) {
  StyleModel plain = hatched;
  plain.hatching.enabled = false;
  // The toon under the ink has no received shadows (the hatch layer owns them), so neither has
  // the plain render: the two toon colors are the same and their ratio is the ink's.
  plain.shadows = ShadowMode::None;
  Rendered with = render_style(hatched, scene, target), without = render_style(plain, scene, target);
  EXPECT_TRUE(with.ok) << with.error;
  EXPECT_TRUE(without.ok) << without.error;
  std::vector<double> alpha(size_t(scene.width) * scene.height, std::nan(""));
  if (!with.ok || !without.ok) return alpha;
  for (size_t i = 0; i < alpha.size(); ++i) {
    double toon = std::max({without.out.linear[i * 4], without.out.linear[i * 4 + 1], without.out.linear[i * 4 + 2]});
    double ink = std::max({with.out.linear[i * 4], with.out.linear[i * 4 + 1], with.out.linear[i * 4 + 2]});
    if (toon > 0.02) alpha[i] = 1 - ink / toon;
  }
  return alpha;
}

struct AlphaComparison {
  int compared = 0, ambiguous = 0, ambiguous_off = 0, off = 0;
  double max_error = 0;  // over the non-ambiguous pixels
  std::string worst;
};

// Pixels whose 3x3 neighbourhood lies on the sphere (the silhouette is the toon test's business).
AlphaComparison compare_alpha(const StyleModel& style, const render::Scene& scene, Target target) {
  ImageRGBA8 pattern;
  std::string error;
  if (style.hatching.source.kind != HatchSourceKind::Procedural) hatch_texture_image(style.hatching, &pattern, &error);
  reference::HatchReference ref;
  EXPECT_TRUE(reference::render_hatch_reference(style, scene, pattern, 0.01, &ref, &error)) << error;
  std::vector<double> gpu = gpu_alpha(style, scene, target);
  AlphaComparison c;
  const int W = scene.width, H = scene.height;
  for (int y = 1; y + 1 < H; ++y)
    for (int x = 1; x + 1 < W; ++x) {
      bool inside = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) inside = inside && ref.pixels[size_t(y + dy) * W + x + dx].surface;
      size_t i = size_t(y) * W + x;
      if (!inside || std::isnan(gpu[i])) continue;
      const reference::HatchPixel& p = ref.pixels[i];
      double err = std::abs(gpu[i] - p.alpha);
      // The GPU filters with 8-bit weights: allow 3/255 of the pattern value, times its effect.
      double tolerance = 0.01 + p.alpha_per_value * 3.0 / 255.0;
      ++c.compared;
      if (p.ambiguous) {
        ++c.ambiguous;
        if (err > tolerance) ++c.ambiguous_off;
        continue;
      }
      if (err > tolerance) {
        ++c.off;
        if (c.worst.size() < 400)
          c.worst += "(" + std::to_string(x) + "," + std::to_string(y) + ") gpu " + std::to_string(gpu[i]) + " cpu " +
                     std::to_string(p.alpha) + " depth " + std::to_string(p.depth) + "; ";
      }
      c.max_error = std::max(c.max_error, err);
    }
  std::printf("hatch alpha %s: %d pixels, %d ambiguous (%d off), %d off, max error %.4f\n", target_name(target),
              c.compared, c.ambiguous, c.ambiguous_off, c.off, c.max_error);
  return c;
}

render::Scene sphere(int size) {
  render::Scene s = render::make_sphere_scene(size);
  s.objects[0].tess = 128;
  return s;
}

void expect_gpu_matches_reference(const StyleModel& style, const render::Scene& scene) {
  for (Target t : {Target::Glsl, Target::Hlsl}) {
    AlphaComparison c = compare_alpha(style, scene, t);
    EXPECT_GT(c.compared, scene.width * scene.height / 4);
    EXPECT_EQ(c.off, 0) << c.worst;
    // Ambiguous pixels (a band edge or a hard stroke edge within 0.01) stay a thin minority.
    EXPECT_LT(c.ambiguous, c.compared / 8);
    EXPECT_LE(c.ambiguous_off, c.compared / 100);  // and few of them actually flip
  }
}

TEST(HatchRender, ThresholdTextureMatchesTheCpuReference) {
  expect_gpu_matches_reference(hatch_style(), sphere(96));
}

TEST(HatchRender, RotatedCrossHatchRgbTextureMatchesTheCpuReference) {
  StyleModel s = hatch_style();
  s.hatching.source.kind = HatchSourceKind::RgbTexture;
  s.hatching.source.pattern = HatchPattern::CrossHatch;
  s.hatching.rotation_degrees = 30;
  expect_gpu_matches_reference(s, sphere(96));
}

TEST(HatchRender, ContinuousToneMatchesTheCpuReference) {
  StyleModel s = hatch_style();
  s.hatching.tone = HatchTone::Continuous;
  s.hatching.source.pattern = HatchPattern::Dots;
  // With received shadows (the default `after`): the continuous tone inks the unlit side too, so
  // the sphere's own shadow there shows; just past the terminator the shadow map held nothing in
  // front of the limb (26 pixels read lit) until a surface turned away from the light was taken
  // as in its own shadow (templates/<target>/received_shadow).
  ASSERT_EQ(s.shadows, ShadowMode::After);
  expect_gpu_matches_reference(s, sphere(96));
}

TEST(HatchRender, OnlyTheKeyLightShapesTheMask) {
  render::Scene scene;
  std::string error;
  ASSERT_TRUE(render::load_scene_json("tests/render/scenes/three_lights.json", sphere(96), &scene, &error)) << error;
  expect_gpu_matches_reference(hatch_style(), scene);
}

// ---- flat geometry ---------------------------------------------------------------------------

// Mean ink alpha over the covered pixels of a ground plane lit at N.L = n_dot_l.
double plane_mean_alpha(const StyleModel& style, double n_dot_l) {
  render::Scene scene = render::make_sphere_scene(64);
  scene.objects[0].mesh = render::MeshKind::Plane;
  scene.objects[0].tess = 2;
  scene.objects[0].outline = false;
  scene.camera.eye = {0, 2.6, 2.2};
  double side = std::sqrt(std::max(1 - n_dot_l * n_dot_l, 0.0));
  scene.lights[0].direction = {side, n_dot_l, 0};
  std::vector<double> alpha = gpu_alpha(style, scene, Target::Glsl);
  double sum = 0;
  int n = 0;
  for (double a : alpha)
    if (!std::isnan(a)) sum += a, ++n;
  return n ? sum / n : std::nan("");
}

// The study found hatching poor on flat faces: a face has one N.L, so the banded tone gives it
// all of the pattern or none. The continuous tone gives each slope its own density.
TEST(HatchRender, ContinuousToneGivesFlatFacesADensityPerSlope) {
  StyleModel banded = hatch_style();
  banded.diffuse.mode = BandMode::Step;
  banded.diffuse.threshold = 0.5;
  banded.diffuse.curve.clear();
  StyleModel continuous = banded;
  continuous.hatching.tone = HatchTone::Continuous;
  continuous.hatching.tone_start = 0.5;
  std::vector<double> b, c;
  for (double n_dot_l : {0.4, 0.25, 0.1}) {  // all below the band threshold: one band
    b.push_back(plane_mean_alpha(banded, n_dot_l));
    c.push_back(plane_mean_alpha(continuous, n_dot_l));
    std::printf("plane at N.L %.2f: banded mean alpha %.3f, continuous %.3f\n", n_dot_l, b.back(), c.back());
  }
  EXPECT_NEAR(b[0], b[2], 0.01);  // banded: the same ink whatever the slope
  EXPECT_GT(c[1], c[0] + 0.02);   // continuous: more ink as the face turns from the light
  EXPECT_GT(c[2], c[1] + 0.02);
  EXPECT_LT(c[0], b[0]);          // and lighter shade gets less than the band's full ink
}

// ---- stability -------------------------------------------------------------------------------

// Every channel finite and in [0, 1] (the toon under it is clamped per light).
void expect_finite(const Rendered& r, const std::string& what) {
  ASSERT_TRUE(r.ok) << what << ": " << r.error;
  for (float v : r.out.linear) {
    ASSERT_TRUE(std::isfinite(v)) << what << ": NaN or Inf in the image";
  }
}

// One style per pattern source, the two tones alternating, rotated.
std::vector<StyleModel> every_source() {
  std::vector<StyleModel> out;
  const std::pair<HatchSourceKind, HatchTone> cases[] = {{HatchSourceKind::ThresholdTexture, HatchTone::Banded},
                                                         {HatchSourceKind::RgbTexture, HatchTone::Continuous},
                                                         {HatchSourceKind::Procedural, HatchTone::Banded},
                                                         {HatchSourceKind::Procedural, HatchTone::Continuous}};
  for (auto [kind, tone] : cases) {
    StyleModel s = hatch_style();
    s.hatching.source.kind = kind;
    s.hatching.source.pattern = HatchPattern::CrossHatch;
    s.hatching.tone = tone;
    s.hatching.rotation_degrees = 15;
    out.push_back(s);
  }
  return out;
}

TEST(HatchRender, GlslAndHlslAgreeWithin1Of255) {
  render::Scene scene = sphere(64);
  for (const StyleModel& s : every_source()) {
    Rendered g = render_style(s, scene, Target::Glsl), h = render_style(s, scene, Target::Hlsl);
    ASSERT_TRUE(g.ok && h.ok) << g.error << h.error;
    double worst = 0;
    for (size_t i = 0; i < g.out.linear.size(); ++i)
      worst = std::max(worst, double(std::abs(g.out.linear[i] - h.out.linear[i])));
    std::printf("hatch glsl vs hlsl, source %d tone %d: max %.6f\n", int(s.hatching.source.kind), int(s.hatching.tone), worst);
    EXPECT_LE(worst, 1.0 / 255.0);
  }
}

TEST(HatchStability, TinyAndExtremeViewportsStayFinite) {
  for (const StyleModel& s : every_source())
    for (auto [w, h] : {std::pair{1, 1}, std::pair{256, 8}, std::pair{8, 256}}) {
      render::Scene scene = sphere(w);
      scene.width = w, scene.height = h;
      scene.objects[0].tess = 32;
      for (Target t : {Target::Glsl, Target::Hlsl})
        expect_finite(render_style(s, scene, t), std::to_string(w) + "x" + std::to_string(h));
    }
}

// Largest difference between horizontally or vertically adjacent pixels inside `mask`.
double max_neighbour_step(const Rendered& r, int w, int h, const std::vector<bool>& mask) {
  double worst = 0;
  for (int y = 0; y + 1 < h; ++y)
    for (int x = 0; x + 1 < w; ++x) {
      size_t i = size_t(y) * w + x;
      for (size_t j : {i + 1, i + size_t(w)}) {
        if (!mask[i] || !mask[j]) continue;
        for (int c = 0; c < 3; ++c) worst = std::max(worst, double(std::abs(r.out.linear[i * 4 + c] - r.out.linear[j * 4 + c])));
      }
    }
  return worst;
}

// Scale 0 (a tile far below a pixel) and a huge scale (one tile far beyond the screen) leave
// no pattern to resolve: the ink must be smooth, never speckle. Flat toon, one band, so any
// step between neighbours would be speckle.
TEST(HatchStability, ScaleZeroAndHugeGiveSmoothInkWithoutSpeckle) {
  const int N = 48;
  render::Scene scene = sphere(N);
  scene.lights[0].direction = {0, 0, -1};  // from behind: everything visible is in shade
  for (StyleModel s : every_source()) {
    s.diffuse.shape = BandShape::Flat;
    for (double scale : {0.0, 100.0}) {
      s.hatching.scale = scale;
      ImageRGBA8 pattern;
      std::string error;
      if (s.hatching.source.kind != HatchSourceKind::Procedural) hatch_texture_image(s.hatching, &pattern, &error);
      reference::HatchReference ref;
      ASSERT_TRUE(reference::render_hatch_reference(s, scene, pattern, 0.01, &ref, &error)) << error;
      std::vector<bool> inside(size_t(N) * N);
      for (int y = 1; y + 1 < N; ++y)
        for (int x = 1; x + 1 < N; ++x) {
          bool all = true;
          for (int d = -1; d <= 1; ++d) all = all && ref.pixels[size_t(y + d) * N + x].surface && ref.pixels[size_t(y) * N + x + d].surface;
          inside[size_t(y) * N + x] = all;
        }
      for (Target t : {Target::Glsl, Target::Hlsl}) {
        Rendered r = render_style(s, scene, t);
        expect_finite(r, "scale " + std::to_string(scale));
        // The continuous tone varies the density smoothly across the sphere: allow that gradient.
        double allowed = s.hatching.tone == HatchTone::Continuous ? 0.03 : 0.004;
        EXPECT_LE(max_neighbour_step(r, N, N, inside), allowed)
            << "scale " << scale << " source " << int(s.hatching.source.kind) << " tone " << int(s.hatching.tone);
      }
    }
  }
}

// Depth exactly 0 (lit straight on) draws no ink at all; depth exactly 1 (lit from straight
// behind) draws finite ink.
TEST(HatchStability, DepthExactlyZeroAndOne) {
  const int N = 33;  // odd: the centre pixel looks straight at the sphere's centre
  for (StyleModel s : every_source()) {
    render::Scene scene = sphere(N);
    scene.lights[0].direction = {0, 0, 1};  // toward the camera: N.L = 1 at the centre
    StyleModel plain = s;
    plain.hatching.enabled = false;
    Rendered with = render_style(s, scene, Target::Glsl), without = render_style(plain, scene, Target::Glsl);
    expect_finite(with, "depth 0");
    size_t centre = size_t(N / 2) * N + N / 2;
    for (int c = 0; c < 3; ++c) EXPECT_EQ(with.out.linear[centre * 4 + c], without.out.linear[centre * 4 + c]);
    scene.lights[0].direction = {0, 0, -1};  // from behind: depth 1 everywhere in view
    Rendered back = render_style(s, scene, Target::Hlsl);
    expect_finite(back, "depth 1");
  }
}

// ---- folded: the toon pass mixes the ink itself (hatching.passes "folded") -----------------

StyleModel folded(StyleModel s) {
  s.hatching.passes = HatchPasses::Folded;
  return s;
}

// The same measurement as the layered pass: black ink, alpha = 1 - hatched / toon.
TEST(HatchFolded, ThresholdTextureMatchesTheCpuReference) {
  expect_gpu_matches_reference(folded(hatch_style()), sphere(96));
}

TEST(HatchFolded, ContinuousToneMatchesTheCpuReference) {
  StyleModel s = folded(hatch_style());
  s.hatching.tone = HatchTone::Continuous;
  s.hatching.source.pattern = HatchPattern::Dots;
  ASSERT_EQ(s.shadows, ShadowMode::After);  // as HatchRender.ContinuousToneMatchesTheCpuReference
  expect_gpu_matches_reference(s, sphere(96));
}

// Where nothing is clamped (a float target, a toon under 1), one pass and two give the same
// image: mix(toon, ink, a) in the shader is the blend src * a + dst * (1 - a). Colored ink, every
// source, screen and object space, both targets.
TEST(HatchFolded, RendersTheLayeredImageWhereTheToonIsNotClamped) {
  render::Scene scene = sphere(64);
  std::vector<StyleModel> cases = every_source();
  StyleModel triplanar = hatch_style();
  triplanar.hatching.space = HatchSpace::Object;
  triplanar.hatching.source.kind = HatchSourceKind::Procedural;
  triplanar.hatching.source.pattern = HatchPattern::Dots;
  triplanar.hatching.scale = 0.3;
  cases.push_back(triplanar);
  for (StyleModel layered : cases) {
    layered.hatching.shadow_color[0] = 0.55, layered.hatching.shadow_color[1] = 0.2, layered.hatching.shadow_color[2] = 0.35;
    for (Target t : {Target::Glsl, Target::Hlsl}) {
      Rendered two = render_style(layered, scene, t), one = render_style(folded(layered), scene, t);
      ASSERT_TRUE(two.ok && one.ok) << two.error << one.error;
      double worst = 0, brightest = 0, inked = 0;
      for (size_t i = 0; i < one.out.linear.size(); ++i) {
        if (i % 4 == 3) continue;  // RGB only: alpha is 1 in both
        worst = std::max(worst, double(std::abs(one.out.linear[i] - two.out.linear[i])));
        brightest = std::max(brightest, double(one.out.linear[i]));
      }
      StyleModel plain = layered;
      plain.hatching.enabled = false;
      Rendered bare = render_style(plain, scene, t);
      ASSERT_TRUE(bare.ok) << bare.error;
      for (size_t i = 0; i < one.out.linear.size(); ++i)
        inked = std::max(inked, double(std::abs(one.out.linear[i] - bare.out.linear[i])));
      std::printf("hatch folded vs layered %s, source %d tone %d space %d: max %.2e (ink changes up to %.3f, "
                  "brightest %.3f)\n", target_name(t), int(layered.hatching.source.kind), int(layered.hatching.tone),
                  int(layered.hatching.space), worst, inked, brightest);
      EXPECT_LT(brightest, 1.0);  // the premise: no channel needed a clamp
      EXPECT_GT(inked, 0.1);      // and the ink is really there
      EXPECT_LE(worst, 1e-4);
    }
  }
}

// Where the toon exceeds 1 the modes differ, as documented: layered blends over the stored, clamped
// toon; folded mixes into the unclamped one. Each matches the full CPU reference of its own mode on
// an 8-bit target, and the two images differ in the bright shade.
TEST(HatchFolded, BrightToonMatchesTheReferenceOfEachMode) {
  StyleModel layered = hatch_style();
  layered.base_color = {1, 1, 1};
  layered.ambient_color = {0.9, 0.9, 0.9};  // shade: 0.9 + 0.6 > 1, clamped by the target
  layered.hatching.shadow_color[0] = 0.3, layered.hatching.shadow_color[1] = 0.1, layered.hatching.shadow_color[2] = 0.2;
  std::string why;
  render::Renderer* r = testing::shared_renderer(&why);
  ASSERT_TRUE(r) << why;
  compare::RenderCheck checks[2];
  StyleModel styles[2] = {layered, folded(layered)};
  for (int m = 0; m < 2; ++m) {
    BuildOptions options;
    options.targets = {Target::Glsl};
    BuildResult build = compile_style(styles[m], "bright.json", options);
    ASSERT_TRUE(build.shaders_ok) << build.diagnostics.format();
    render::RenderError error;
    ASSERT_TRUE(compare::check_against_reference(*r, build, Target::Glsl, sphere(96), {}, {}, compare::kProbeTolerance,
                                                 &checks[m], &error))
        << error.message;
    std::printf("bright toon, %s: %s\n", m ? "folded" : "layered", checks[m].report.summary().c_str());
    EXPECT_TRUE(checks[m].report.pass) << checks[m].report.summary();
    EXPECT_GT(checks[m].report.psnr, 30.0);
  }
  compare::CompareReport between = compare::compare_images(checks[0].gpu.image, checks[1].gpu.image, {});
  compare::CompareReport refs = compare::compare_images(checks[0].reference.srgb, checks[1].reference.srgb, {});
  std::printf("bright toon, folded vs layered: gpu max %d levels, references max %d levels\n", between.max_abs,
              refs.max_abs);
  EXPECT_GT(between.max_abs, 8);
  EXPECT_GT(refs.max_abs, 8);
}

}  // namespace
}  // namespace toonc
