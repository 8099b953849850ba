// The plan: features, uniforms and their block order, the baked band curve.
#include <gtest/gtest.h>

#include "plan/plan.h"

namespace toonc {
namespace {

TEST(Plan, BlockOrderPairsEachColorWithAFloat) {
  std::vector<UniformSpec> u = {
      {"f1", UniformType::Float, {0}}, {"c1", UniformType::Color, {0, 0, 0}}, {"f2", UniformType::Float, {0}},
      {"c2", UniformType::Color, {0, 0, 0}}, {"c3", UniformType::Color, {0, 0, 0}}, {"f3", UniformType::Float, {0}}};
  std::vector<std::string> names;
  for (const auto& x : order_for_block(u)) names.push_back(x.name);
  EXPECT_EQ(names, (std::vector<std::string>{"c1", "f1", "c2", "f2", "c3", "f3"}));
}

TEST(Plan, BakedCurveHitsItsPointsAndEnds) {
  std::vector<CurvePoint> pts = {{0, 0}, {0.5, 0.2}, {1, 1}};
  auto lut = bake_band_curve(pts, 5);  // x = 0, .25, .5, .75, 1
  ASSERT_EQ(lut.size(), 5u);
  EXPECT_FLOAT_EQ(lut[0], 0.0f);
  EXPECT_FLOAT_EQ(lut[1], 0.1f);
  EXPECT_FLOAT_EQ(lut[2], 0.2f);
  EXPECT_FLOAT_EQ(lut[3], 0.6f);
  EXPECT_FLOAT_EQ(lut[4], 1.0f);
}

TEST(Plan, ZeroFeatherMeansNoFeatherFeature) {
  StyleModel s;
  s.name = "x";
  s.diffuse.feather_px = 0;
  Plan p = make_plan(s);
  EXPECT_TRUE(p.has(Feature::DiffuseStep));
  EXPECT_FALSE(p.has(Feature::DiffuseFeather));
  for (const auto& u : p.pass(PassKind::Toon)->uniforms) EXPECT_NE(u.name, "band_feather_px");
}

TEST(Plan, OutlinePassOnlyWhenEnabled) {
  StyleModel s;
  s.name = "x";
  EXPECT_EQ(make_plan(s).passes.size(), 1u);
  s.outline.enabled = true;
  Plan p = make_plan(s);
  ASSERT_EQ(p.passes.size(), 2u);
  EXPECT_EQ(p.passes[1].material_block, "OutlineMaterial");
  EXPECT_TRUE(p.has(Feature::OutlinePixels));
}

TEST(Plan, ColorsReachShadersLinear) {
  UniformSpec c{"c", UniformType::Color, {1.0, 0.5, 0.0}};
  auto v = c.shader_value();
  EXPECT_DOUBLE_EQ(v[0], 1.0);
  EXPECT_NEAR(v[1], 0.2140, 1e-4);
  EXPECT_DOUBLE_EQ(v[2], 0.0);
}

}  // namespace
}  // namespace toonc
