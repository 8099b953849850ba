// The reference's own pieces pinned to docs/shading-model.md, and its geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "reference/reference.h"

namespace toonc::reference {
namespace {

TEST(Reference, FeatheredStepIsLitStrictlyAboveTheEdge) {
  EXPECT_EQ(feathered_step(0.0, 0.0, 0.0), 0.0);  // threshold 0 leaves x = 0 unlit
  EXPECT_EQ(feathered_step(1.0, 0.0, 1.0), 0.0);  // threshold 1 lights nothing
  // The tie rule (docs/shading-model.md, "Ties"): a hard step ramps over 2^-10 above the edge,
  // so float noise at the threshold stays unlit and the edge is lit from 2^-10 up.
  EXPECT_LT(feathered_step(0.5, 0.0, 0.5000001), 1e-6);
  EXPECT_EQ(feathered_step(0.5, 0.0, 0.5 + kTieWidth), 1.0);
  EXPECT_EQ(feathered_step(0.5, 0.1, 0.5), 0.0);   // the ramp lies above the edge
  EXPECT_EQ(feathered_step(0.5, 0.1, 0.6), 1.0);
  EXPECT_NEAR(feathered_step(0.5, 0.1, 0.55), 0.5, 1e-12);
}

TEST(Reference, LutSamplesTexelCentersAndNeverWraps) {
  std::vector<double> lut = {0.0, 1.0, 0.25};
  EXPECT_EQ(sample_band_lut(lut, 0.0), 0.0);    // x = 0: texel 0 exactly
  EXPECT_EQ(sample_band_lut(lut, 1.0), 0.25);   // x = 1: the last texel, not blended with texel 0
  EXPECT_EQ(sample_band_lut(lut, 0.5), 1.0);
  EXPECT_NEAR(sample_band_lut(lut, 0.25), 0.5, 1e-12);
  EXPECT_EQ(sample_band_lut(lut, -3.0), 0.0);
  EXPECT_EQ(sample_band_lut(lut, 7.0), 0.25);
}

TEST(Reference, BakedCurveHoldsCurveAtTexelPositions) {
  std::vector<CurvePoint> pts = {{0, 0}, {0.5, 1}, {1, 1}};
  auto lut = bake_curve(pts, 5);
  ASSERT_EQ(lut.size(), 5u);
  EXPECT_NEAR(lut[0], 0, 1e-12);
  EXPECT_NEAR(lut[1], 0.5, 1e-12);
  EXPECT_NEAR(lut[2], 1, 1e-12);
  EXPECT_NEAR(lut[4], 1, 1e-12);
}

StyleModel flat_style() {
  StyleModel s;
  s.diffuse.mode = BandMode::Step;
  s.diffuse.threshold = 0.5;
  s.diffuse.feather_px = 0;
  s.shadows = ShadowMode::None;
  return s;
}

TEST(Reference, LitAndShadeBandsHaveTheDocumentedColors) {
  StyleModel s = flat_style();
  render::Scene scene = render::make_sphere_scene(64);
  scene.lights[0].direction = {0, 0, 1};  // from the camera: the center is lit, the rim is shade
  ReferenceImage img;
  std::string error;
  ASSERT_TRUE(render_reference(s, scene, {}, &img, &error)) << error;
  auto lin = [](double c) { return srgb_to_linear(c); };
  // center pixel: albedo * (ambient + 1 * mix(shade, 1, 1)) = albedo * (ambient + 1), clamped per light
  double expected = lin(s.base_color.r) * (lin(s.ambient_color.r) + 1.0);
  EXPECT_NEAR(img.linear[(32 * 64 + 32) * 3], expected, 1e-9);
  EXPECT_EQ(img.info[32 * 64 + 32].region, Region::Surface);
  EXPECT_EQ(img.info[0].region, Region::Background);
  // the sphere's apparent radius: asin(1/4) seen through a 40 degree field of view
  double radius_px = 32 * std::tan(std::asin(0.25)) / std::tan(20 * M_PI / 180);
  int row = 32, covered = 0;
  for (int x = 0; x < 64; ++x) covered += img.info[row * 64 + x].region == Region::Surface ? 1 : 0;
  EXPECT_NEAR(covered, 2 * radius_px, 1.5);
}

TEST(Reference, ModelOutlineIsARingOfTheExtrudedSphere) {
  StyleModel s = flat_style();
  s.outline.enabled = true;
  s.outline.unit = OutlineUnit::Model;
  s.outline.width = 0.2;
  render::Scene scene = render::make_sphere_scene(64);
  ReferenceImage img;
  std::string error;
  ASSERT_TRUE(render_reference(s, scene, {}, &img, &error)) << error;
  int outline = 0;
  for (int x = 0; x < 64; ++x) outline += img.info[32 * 64 + x].region == Region::Outline ? 1 : 0;
  auto px = [](double r) { return 32 * std::tan(std::asin(r / 4)) / std::tan(20 * M_PI / 180); };
  EXPECT_NEAR(outline, 2 * (px(1.2) - px(1.0)), 1.5);
}

TEST(Reference, PixelOutlineHasThePixelWidth) {
  StyleModel s = flat_style();
  s.outline.enabled = true;
  s.outline.unit = OutlineUnit::Pixels;
  s.outline.width = 3;
  render::Scene scene = render::make_sphere_scene(64);
  ReferenceImage img;
  std::string error;
  ASSERT_TRUE(render_reference(s, scene, {}, &img, &error)) << error;
  int outline = 0;
  for (int x = 0; x < 32; ++x) outline += img.info[32 * 64 + x].region == Region::Outline ? 1 : 0;
  EXPECT_EQ(outline, 3);
}

TEST(Reference, RefusesScenesItCannotRender) {
  StyleModel s = flat_style();
  ReferenceImage img;
  std::string error;
  EXPECT_FALSE(render_reference(s, render::make_objects_scene(16), {}, &img, &error));
  render::Scene inside = render::make_sphere_scene(16);
  inside.camera.eye = {0, 0, 0.5};
  EXPECT_FALSE(render_reference(s, inside, {}, &img, &error));
}

}  // namespace
}  // namespace toonc::reference
