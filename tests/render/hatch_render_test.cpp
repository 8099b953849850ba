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

Rendered render_style(const StyleModel& style, const render::Scene& scene, Target target) {
  Rendered r;
  BuildOptions options;
  options.targets = {Target::Glsl, Target::Hlsl};
  BuildResult build = compile_style(style, style.name + ".json", options);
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
  expect_gpu_matches_reference(s, sphere(96));
}

TEST(HatchRender, OnlyTheKeyLightShapesTheMask) {
  render::Scene scene;
  std::string error;
  ASSERT_TRUE(render::load_scene_json("tests/render/scenes/three_lights.json", sphere(96), &scene, &error)) << error;
  expect_gpu_matches_reference(hatch_style(), scene);
}

}  // namespace
}  // namespace toonc
