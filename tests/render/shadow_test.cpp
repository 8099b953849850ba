// Cast shadows (issue 16): light 0's depth pass (render/shadow_pass.h) bound where the toon and
// hatch shaders read received shadows, against the CPU reference's shadow rays
// (reference/scene_trace.h) on the edges scene: two spheres and a cube casting onto the floor,
// each shadow mode, and hatching inside the cast shadow. Before the depth pass the renderer bound
// an all-lit 1x1 map, so every one of these differed from the reference where shadows fall.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "compare/render_check.h"
#include "reference/scene_trace.h"
#include "render/preset_input.h"
#include "render/shadow_pass.h"
#include "render_test_util.h"
#include "test_support.h"

namespace toonc {
namespace {

constexpr int kSize = 128;

render::Renderer& renderer() {
  std::string why;
  render::Renderer* r = testing::shared_renderer(&why);
  if (!r) throw std::runtime_error(why);
  return *r;
}

// The edges scene without outlines (the reference draws hulls around a lone sphere only), its
// spheres at 128 segments: at the scene's 32-48 the faceted silhouettes alone put anime_cel's
// feathered rim over the tolerance (0.63 % of pixels), shadows or not.
render::Scene shadow_scene() {
  render::Scene s = render::make_edges_scene(kSize);
  for (auto& o : s.objects) {
    o.outline = false;
    if (o.mesh == render::MeshKind::UvSphere) o.tess = 128;
  }
  return s;
}

StyleModel preset_style(const std::string& name) {
  BuildResult b = compile_preset_file(test::source_path("style_presets/" + name + ".json"), {});
  return b.style;
}

BuildResult build_style(const StyleModel& style) {
  BuildOptions options;
  options.targets = {Target::Glsl, Target::Hlsl};
  return compile_style(style, style.name + ".json", options);
}

compare::RenderCheck check(const BuildResult& build, Target target, const render::Scene& scene,
                           const render::RenderOptions& options = {}) {
  compare::RenderCheck c;
  render::RenderError error;
  EXPECT_TRUE(compare::check_against_reference(renderer(), build, target, scene, options, {}, compare::kProbeTolerance,
                                               &c, &error))
      << error.message;
  std::string base = testing::test_output_dir() + "/shadow-" + build.style.name + "-" + target_name(target);
  if (!c.gpu.image.empty()) write_png(base + ".png", c.gpu.image, nullptr);
  if (!c.reference.srgb.empty()) write_png(base + "-reference.png", c.reference.srgb, nullptr);
  std::printf("%s %s: %s\n", build.style.name.c_str(), target_name(target), c.report.summary().c_str());
  return c;
}

int luma(const ImageRGBA8& img, int x, int y) {
  const uint8_t* p = img.at(x, y);
  return (p[0] * 2126 + p[1] * 7152 + p[2] * 722) / 10000;
}

// Pixels that received shadows darken (by more than 20 luma levels) and brighten (by more than 3)
// against the same style without them.
struct ShadowEffect {
  int darker = 0, brighter = 0;
};

ShadowEffect shadow_effect(const ImageRGBA8& shadowed, const ImageRGBA8& unshadowed) {
  ShadowEffect e;
  for (int y = 0; y < shadowed.height; ++y)
    for (int x = 0; x < shadowed.width; ++x) {
      int d = luma(unshadowed, x, y) - luma(shadowed, x, y);
      e.darker += d > 20 ? 1 : 0;
      e.brighter += d < -3 ? 1 : 0;
    }
  return e;
}

render::RenderOutput render_gpu(const BuildResult& build, Target target, const render::Scene& scene,
                                const render::RenderOptions& options = {}) {
  render::RenderInput input;
  std::string why;
  EXPECT_TRUE(render::make_render_input(build, target, &input, &why)) << why;
  render::RenderOutput out;
  render::RenderError error;
  EXPECT_TRUE(renderer().render(scene, input, options, &out, &error)) << error.message;
  return out;
}

void expect_matches(const compare::RenderCheck& c, const std::string& what) {
  EXPECT_TRUE(c.report.pass) << what << ": " << c.report.summary();
  EXPECT_GT(c.report.psnr, 28.0) << what << ": " << c.report.summary();
}

// A shadow mode of a preset on the edges scene, both targets, and the cast shadows are really
// there: the floor and the objects darken where the reference's shadow rays say, never brighten.
void expect_cast_shadow_matches(const StyleModel& style, const std::string& what) {
  BuildResult build = build_style(style);
  ASSERT_TRUE(build.shaders_ok) << build.diagnostics.format();
  StyleModel plain = style;
  plain.shadows = ShadowMode::None;
  plain.name = style.name + "_unshadowed";
  BuildResult unshadowed = build_style(plain);
  render::Scene scene = shadow_scene();
  for (Target t : {Target::Glsl, Target::Hlsl}) {
    compare::RenderCheck c = check(build, t, scene);
    expect_matches(c, what + " " + target_name(t));
    if (c.gpu.image.empty()) continue;
    ShadowEffect gpu = shadow_effect(c.gpu.image, render_gpu(unshadowed, t, scene).image);
    EXPECT_GT(gpu.darker, 250) << what << " " << target_name(t) << ": too few shadowed pixels";
    EXPECT_EQ(gpu.brighter, 0) << what << " " << target_name(t);
  }
}

StyleModel with_shadows(StyleModel s, ShadowMode mode, const std::string& name) {
  s.shadows = mode;
  s.outline.enabled = false;
  s.name = name;
  return s;
}

TEST(CastShadow, FoldMatchesTheReferenceOnTheEdgesScene) {
  expect_cast_shadow_matches(with_shadows(preset_style("anime_cel"), ShadowMode::Fold, "shadow_fold"), "fold");
}

TEST(CastShadow, AfterMatchesTheReferenceOnTheEdgesScene) {
  expect_cast_shadow_matches(with_shadows(preset_style("study_step"), ShadowMode::After, "shadow_after"), "after");
}

TEST(CastShadow, AccumulatedLightsMatchTheReference) {
  StyleModel s = with_shadows(preset_style("study_step"), ShadowMode::Fold, "shadow_accumulate");
  s.multi_light = MultiLightPolicy::Accumulate;
  expect_cast_shadow_matches(s, "accumulate fold");
}

// Hatching owns the received shadows: the ink fills the cast shadow on the floor.
TEST(CastShadow, HatchingInsideTheCastShadowMatchesTheReference) {
  for (HatchPasses passes : {HatchPasses::Layered, HatchPasses::Folded}) {
    StyleModel s = with_shadows(preset_style("study_hatch"), ShadowMode::After,
                                passes == HatchPasses::Layered ? "shadow_hatch_layered" : "shadow_hatch_folded");
    s.hatching.passes = passes;
    expect_cast_shadow_matches(s, s.name);
  }
}

// Without received shadows there is no depth pass and no shadow term: the plan's shaders do not
// declare the map, and the picture matches the reference, which casts none either.
TEST(CastShadow, NoShadowModeDrawsNoShadow) {
  StyleModel s = with_shadows(preset_style("study_step"), ShadowMode::None, "shadow_none");
  BuildResult build = build_style(s);
  EXPECT_FALSE(build.plan.has("shadows.after") || build.plan.has("shadows.fold"));
  compare::RenderCheck c = check(build, Target::Glsl, shadow_scene());
  expect_matches(c, "none");
}

// PCF: the same picture away from shadow edges, intermediate values on them, and no acne on the
// sloped floor from the outer taps (the slope bias grows with the radius).
TEST(CastShadow, PcfSoftensOnlyTheShadowEdge) {
  StyleModel s = with_shadows(preset_style("study_step"), ShadowMode::After, "shadow_pcf");
  BuildResult build = build_style(s);
  render::Scene scene = shadow_scene();
  render::RenderOptions hard, soft;
  soft.shadow.pcf_radius = 3;
  soft.shadow.map_size = hard.shadow.map_size = 512;  // coarse, so the 7x7 kernel spans pixels on the floor
  ImageRGBA8 a = render_gpu(build, Target::Glsl, scene, hard).image, b = render_gpu(build, Target::Glsl, scene, soft).image;
  ASSERT_FALSE(a.empty() || b.empty());
  int between = 0, differ = 0;
  for (int y = 1; y + 1 < scene.height; ++y)
    for (int x = 1; x + 1 < scene.width; ++x) {
      int h = luma(a, x, y), p = luma(b, x, y);
      if (std::abs(h - p) <= 2) continue;
      ++differ;
      // Strictly between the darkest and brightest of the hard picture's 3x3 neighbourhood.
      int lo = 255, hi = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) lo = std::min(lo, luma(a, x + dx, y + dy)), hi = std::max(hi, luma(a, x + dx, y + dy));
      between += (hi - lo > 20 && p > lo + 2 && p < hi - 2) ? 1 : 0;
    }
  EXPECT_GT(between, 40) << "PCF left no soft shadow edge";
  EXPECT_LT(differ, scene.width * scene.height / 12) << "PCF changed more than the shadow edges (acne?)";
  write_png(testing::test_output_dir() + "/shadow-pcf-hard.png", a, nullptr);
  write_png(testing::test_output_dir() + "/shadow-pcf-soft.png", b, nullptr);
}

// The lone sphere shadows its own dark side ("after" turns it to ambient), the reference too.
TEST(CastShadow, LoneSphereDarkSideIsSelfShadowed) {
  BuildResult build = build_style(with_shadows(preset_style("study_step"), ShadowMode::After, "shadow_self"));
  render::Scene scene = render::make_sphere_scene(96);
  compare::RenderCheck c = check(build, Target::Glsl, scene);
  expect_matches(c, "self shadow");
}

TEST(ShadowProjection, HoldsEveryObjectAndRefusesAPointLightInside) {
  render::Scene s = render::make_edges_scene(64);
  render::ShadowProjection p;
  std::string error;
  ASSERT_TRUE(render::fit_shadow_projection(s, &p, &error)) << error;
  for (const auto& o : s.objects) {
    auto clip = render::transform4(p.world_to_clip, {o.translate.x, o.translate.y, o.translate.z, 1});
    for (int i = 0; i < 3; ++i) {
      double v = clip[i] / clip[3];
      EXPECT_GE(v, i == 2 ? 0.0 : -1.0);
      EXPECT_LE(v, 1.0);
    }
  }
  s.lights[0].directional = false;
  s.lights[0].position = {0, 0, 0};  // among the objects
  EXPECT_FALSE(render::fit_shadow_projection(s, &p, &error));
  EXPECT_NE(error.find("cube map"), std::string::npos) << error;
  s.lights[0].position = {0, 12, 0};  // above them: one frustum holds the scene
  EXPECT_TRUE(render::fit_shadow_projection(s, &p, &error)) << error;
}

TEST(ShadowRay, SpheresShadowTheirDarkSideAndWhatLiesBehind) {
  render::Scene s = render::make_sphere_scene(16);
  s.camera.eye = {0, 0, 4};
  s.objects.push_back({render::MeshKind::Plane, 1, {0, -2, 0}, 4.0, 0, false, false});
  reference::TracedScene t;
  std::string error;
  ASSERT_TRUE(t.build(s, &error)) << error;
  render::Mat4 view = s.view();
  auto at = [&](render::Vec3 world_p, render::Vec3 world_n, render::Vec3 toward) {
    return t.received_shadow(render::transform_point(view, world_p), render::transform_direction(view, world_n),
                             render::normalize(render::transform_direction(view, toward)), 1e300);
  };
  const render::Vec3 up{0, 1, 0};
  EXPECT_EQ(at({0, 1, 0}, up, up), 1.0);          // the sphere's top, lit from above
  EXPECT_EQ(at({0, -1, 0}, -up, up), 0.0);        // its bottom: behind its own top
  EXPECT_EQ(at({0, -2, 0}, up, up), 0.0);         // the floor under it
  EXPECT_EQ(at({3, -2, 0}, up, up), 1.0);         // the floor beside it
  EXPECT_EQ(at({0, -3, 0}, -up, up), 0.0);        // below the floor: the plane's front faces the light
  EXPECT_EQ(at({0, -1, 0}, -up, -up), 1.0);       // lit from below: the plane's back face casts nothing
  s.objects.push_back({render::MeshKind::Torus, 16, {}, 1, 0, false, false});
  EXPECT_FALSE(t.build(s, &error));
}

}  // namespace
}  // namespace toonc
