// The reference follows the render scene's object settings the GPU follows: a scaled sphere
// (the model-unit hull scales with it) and an object whose outline pass is switched off.
#include <gtest/gtest.h>

#include "pipeline/pipeline.h"
#include "compare/render_check.h"
#include "render/scene.h"
#include "render_test_util.h"

namespace toonc {
namespace {

const char* kThickModelOutline = R"({
  "name": "thick",
  "diffuse": {"mode": "step", "threshold": 0.3, "feather_px": 0},
  "outline": {"unit": "model", "width": 0.2, "color": "#000000"}
})";

compare::RenderCheck check(const render::Scene& scene) {
  std::string why;
  render::Renderer* renderer = testing::shared_renderer(&why);
  EXPECT_NE(renderer, nullptr) << why;
  BuildOptions o;
  o.targets = {Target::Glsl};
  BuildResult build = compile_preset_text(kThickModelOutline, "thick.json", o);
  EXPECT_TRUE(build.shaders_ok) << build.diagnostics.format();
  compare::RenderCheck result;
  render::RenderError error;
  if (renderer)
    EXPECT_TRUE(compare::check_against_reference(*renderer, build, Target::Glsl, scene, {}, {},
                                                 compare::kProbeTolerance, &result, &error))
        << error.message;
  return result;
}

TEST(ReferenceScene, ScaledSphereKeepsTheHullInProportion) {
  render::Scene scene = render::make_sphere_scene(96);
  scene.objects[0].tess = 128;
  scene.objects[0].scale = 1.5;
  scene.camera.eye = {0, 0, 7};
  auto c = check(scene);
  EXPECT_TRUE(c.pass()) << c.report.summary();
}

TEST(ReferenceScene, ObjectWithoutOutlineHasNoHull) {
  render::Scene scene = render::make_sphere_scene(96);
  scene.objects[0].tess = 128;
  scene.objects[0].outline = false;
  auto c = check(scene);
  EXPECT_TRUE(c.pass()) << c.report.summary();
}

}  // namespace
}  // namespace toonc
