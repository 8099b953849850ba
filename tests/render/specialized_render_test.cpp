// Specialization and bake change the code, never the picture: a shader stripped for a scene
// renders the same image as the full one in that scene, and a baked shader the same as the
// uniform one, on lavapipe, within 1/255 (max 1 level in 8-bit sRGB), for GLSL and HLSL.
#include <gtest/gtest.h>

#include <filesystem>

#include "pipeline/pipeline.h"
#include "compare/compare.h"
#include "render/preset_input.h"
#include "render/scene.h"
#include "render_test_util.h"
#include "scene/scene_model.h"
#include "test_support.h"

namespace toonc {
namespace {

ImageRGBA8 draw(const BuildResult& build, Target target, const render::Scene& scene) {
  std::string why;
  render::Renderer* renderer = testing::shared_renderer(&why);
  EXPECT_NE(renderer, nullptr) << why;
  if (!renderer) return {};
  render::RenderInput input;
  std::string error;
  EXPECT_TRUE(make_render_input(build, target, &input, &error)) << error;
  render::RenderOutput out;
  render::RenderError render_error;
  EXPECT_TRUE(renderer->render(scene, input, {}, &out, &render_error)) << render_error.message;
  return out.image;
}

BuildResult build(const std::string& preset, const PlanOptions& plan) {
  BuildOptions o;
  o.targets = {Target::Glsl, Target::Hlsl};
  o.plan = plan;
  BuildResult r = compile_preset_file(preset, o);
  EXPECT_TRUE(r.shaders_ok) << r.diagnostics.format();
  return r;
}

SceneModel one_sun(bool shadows) {
  SceneModel s = default_scene();
  s.directional_lights = 1;
  s.point_lights = 0;
  s.receives_shadows = shadows;
  return s;
}

class SpecializedRender : public ::testing::TestWithParam<std::string> {};

TEST_P(SpecializedRender, StrippedForTheSceneRendersTheSameImage) {
  // The render scene matches the scene description: one directional light.
  render::Scene scene = render::make_sphere_scene(64);
  ASSERT_EQ(scene.lights.size(), 1u);
  ASSERT_TRUE(scene.lights[0].directional);
  BuildResult full = build(GetParam(), PlanOptions{});
  for (bool shadows : {true, false}) {
    SCOPED_TRACE(shadows ? "one sun, shadows" : "one sun, no shadows");
    BuildResult stripped = build(GetParam(), PlanOptions{one_sun(shadows), false});
    EXPECT_TRUE(stripped.plan.has(Feature::LightsSingle));
    EXPECT_FALSE(stripped.plan.has(Feature::LightsPoint));
    for (Target t : {Target::Glsl, Target::Hlsl}) {
      auto a = draw(full, t, scene), b = draw(stripped, t, scene);
      ASSERT_FALSE(a.empty() || b.empty());
      EXPECT_LE(compare::compare_images(b, a, {}).max_abs, 1) << target_name(t);
    }
  }
}

TEST_P(SpecializedRender, BakedRendersTheSameImageAsUniforms) {
  render::Scene scene = render::make_sphere_scene(64);
  BuildResult uniforms = build(GetParam(), PlanOptions{});
  BuildResult baked = build(GetParam(), PlanOptions{default_scene(), true});
  for (Target t : {Target::Glsl, Target::Hlsl}) {
    auto a = draw(uniforms, t, scene), b = draw(baked, t, scene);
    ASSERT_FALSE(a.empty() || b.empty());
    EXPECT_LE(compare::compare_images(b, a, {}).max_abs, 1) << target_name(t);
  }
}

INSTANTIATE_TEST_SUITE_P(Bundled, SpecializedRender, ::testing::ValuesIn(test::bundled_presets()),
                         [](const auto& info) { return std::filesystem::path(info.param).stem().string(); });

}  // namespace
}  // namespace toonc

namespace toonc {
namespace {

TEST(RenderInputCheck, AMaterialMemberWithoutAValueIsRefused) {
  std::string why;
  render::Renderer* renderer = testing::shared_renderer(&why);
  ASSERT_NE(renderer, nullptr) << why;
  BuildResult b = build(test::source_path("style_presets/anime_cel.json"), PlanOptions{});
  render::RenderInput input;
  std::string error;
  ASSERT_TRUE(make_render_input(b, Target::Glsl, &input, &error)) << error;
  ASSERT_FALSE(input.surface().material.empty());
  input.surface().material.pop_back();  // the shaders still read that member
  render::RenderOutput out;
  render::RenderError render_error;
  EXPECT_FALSE(renderer->render(render::make_sphere_scene(16), input, {}, &out, &render_error));
  EXPECT_NE(render_error.message.find("has no value"), std::string::npos) << render_error.message;
}

}  // namespace
}  // namespace toonc
