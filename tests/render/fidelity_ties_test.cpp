// Stiff cases of issue 16, classes 1 and 2 (docs/shading-model.md, "Ties" and "Feathers"):
// surfaces whose value sits exactly on a band threshold, which float noise must not turn into
// salt-and-pepper or into a GLSL/HLSL difference, and wide feathers on lit silhouettes.
#include <gtest/gtest.h>

#include <cmath>

#include "compare/compare.h"
#include "compare/render_check.h"
#include "pipeline/pipeline.h"
#include "reference/reference.h"
#include "render/preset_input.h"
#include "render_test_util.h"
#include "test_support.h"

namespace toonc {
namespace {

BuildResult build_text(const std::string& json_text) {
  BuildOptions options;
  options.targets = {Target::Glsl, Target::Hlsl, Target::Godot};
  return compile_preset_text(json_text, "fidelity.json", options);
}

ImageRGBA8 render_target(const BuildResult& build, Target target, const render::Scene& scene) {
  std::string why;
  render::Renderer* renderer = testing::shared_renderer(&why);
  EXPECT_NE(renderer, nullptr) << why;
  if (!renderer) return {};
  render::RenderInput input;
  std::string error;
  EXPECT_TRUE(render::make_render_input(build, target, &input, &error)) << error;
  render::RenderOutput out;
  render::RenderError rerr;
  EXPECT_TRUE(renderer->render(scene, input, {}, &out, &rerr)) << rerr.message;
  return out.image;
}

// The largest channel difference between two images of one size.
int max_difference(const ImageRGBA8& a, const ImageRGBA8& b) {
  int worst = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) worst = std::max(worst, compare::pixel_error(a, x, y, b, x, y));
  return worst;
}

// How many pixels of the surface (not the background) differ from the image's center pixel by
// more than one level.
int pixels_off_center_color(const ImageRGBA8& img, const render::Vec3& background) {
  const uint8_t bg[3] = {render::linear_to_srgb8(float(background.x)), render::linear_to_srgb8(float(background.y)),
                         render::linear_to_srgb8(float(background.z))};
  int off = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const uint8_t* p = img.at(x, y);
      if (p[0] == bg[0] && p[1] == bg[1] && p[2] == bg[2]) continue;
      off += compare::pixel_error(img, x, y, img, img.width / 2, img.height / 2) > 1 ? 1 : 0;
    }
  return off;
}

// A floor filling the view under a sun 30 degrees above the horizon: N.L = 0.5 exactly, on the
// threshold of the default step.
render::Scene tie_floor_scene() {
  render::Scene s = render::make_sphere_scene(64);
  s.camera.eye = {0, 2, 1};
  s.camera.target = {0, 0, -1};
  s.objects = {{render::MeshKind::Plane, 8, {0, 0, 0}, 40.0, 0, false, false}};
  s.lights[0].direction = {0, 0.5, std::sqrt(0.75)};
  return s;
}

void expect_flat_and_targets_agree(const std::string& preset, const render::Scene& scene, const std::string& name) {
  BuildResult build = build_text(preset);
  ASSERT_TRUE(build.shaders_ok) << build.diagnostics.format();
  ImageRGBA8 glsl = render_target(build, Target::Glsl, scene);
  ImageRGBA8 hlsl = render_target(build, Target::Hlsl, scene);
  ASSERT_GT(glsl.width, 0);
  write_png(testing::test_output_dir() + "/tie-" + name + "-glsl.png", glsl, nullptr);
  write_png(testing::test_output_dir() + "/tie-" + name + "-hlsl.png", hlsl, nullptr);
  EXPECT_EQ(pixels_off_center_color(glsl, scene.background), 0) << name << ": the GLSL floor is not one flat color";
  EXPECT_EQ(pixels_off_center_color(hlsl, scene.background), 0) << name << ": the HLSL floor is not one flat color";
  EXPECT_LE(max_difference(glsl, hlsl), 1) << name << ": GLSL and HLSL differ";
  // At the threshold the floor is unlit ("lit strictly above"): the shade color, as the
  // reference's step gives exactly there.
  EXPECT_LT(reference::feathered_step(0.5, 0, 0.5), 1e-12);
}

TEST(Ties, FloorOnTheDefaultStepsThresholdIsOneColor) {
  expect_flat_and_targets_agree(R"({"name": "tie_default"})", tie_floor_scene(), "floor-default");
}

TEST(Ties, FloorOnAHardStepsThresholdIsOneColor) {
  expect_flat_and_targets_agree(R"({"name": "tie_hard", "diffuse": {"mode": "step", "threshold": 0.5, "feather_px": 0}})",
                                tie_floor_scene(), "floor-hard");
}

TEST(Ties, FloorOnABandsThresholdIsOneColor) {
  expect_flat_and_targets_agree(R"({"name": "tie_bands", "diffuse": {"mode": "bands", "feather_px": 0, "bands": [
      {"threshold": 0.2, "color": "#909090"}, {"threshold": 0.5, "color": "#ffffff"}]}})",
                                tie_floor_scene(), "floor-bands");
}

// A cube face at its threshold seen obliquely: the camera looks at the +x face (N.L = 0.5)
// from close by, so the face fills the view.
TEST(Ties, CubeFaceOnTheThresholdSeenObliquely) {
  render::Scene s = render::make_sphere_scene(64);
  s.objects = {{render::MeshKind::Cube, 4, {0, 0, 0}, 4.0, 0, false, false}};
  s.camera.eye = {4.2, 0.4, 1.6};
  s.camera.target = {2.8, 0, -0.6};
  s.lights[0].direction = {0.5, 0, std::sqrt(0.75)};
  expect_flat_and_targets_agree(R"({"name": "tie_cube", "diffuse": {"mode": "step", "threshold": 0.5, "feather_px": 0}})",
                                s, "cube-face");
}

// The tie rule in the reference: one answer within float noise of the threshold, a cel edge
// 2^-10 above it.
TEST(Ties, ReferenceStepIsFlatAtTheThreshold) {
  for (double noise : {1e-7, -1e-7, 1e-6, 3e-6}) EXPECT_LT(reference::feathered_step(0.5, 0, 0.5 + noise), 1e-4);
  EXPECT_DOUBLE_EQ(reference::feathered_step(0.5, 0, 0.5 + reference::kTieWidth), 1.0);
  EXPECT_DOUBLE_EQ(reference::feathered_step(0.5, 1e-9, 0.5 + reference::kTieWidth), 1.0);
  EXPECT_DOUBLE_EQ(reference::feathered_step(0.0, 0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(reference::feathered_step(1.0, 0, 1.0), 0.0);
}

// A fragment shader of the toon or hatch pass (where the band math runs).
bool shades(const EmittedFile& f) {
  if (f.kind != "shader" || f.path.find(".vert") != std::string::npos) return false;
  return f.path.find("toon") != std::string::npos || f.path.find("hatch") != std::string::npos;
}

// Every emitted step goes through the tie rule: no hard `step(` compare on a band value is left
// in the toon or hatch shaders, in any target.
TEST(Ties, EmittedStepsUseTheTieRule) {
  BuildResult b = build_text(R"({"name": "ties", "diffuse": {"mode": "step", "feather_px": 0},
      "specular": {"feather_px": 0}, "rim": {"feather_px": 0},
      "hatching": {"source": {"kind": "procedural", "pattern": "lines"}, "tone": "banded"}})");
  ASSERT_TRUE(b.preset_ok) << b.diagnostics.format();
  int files = 0;
  for (const auto& f : b.files) {
    if (!shades(f)) continue;
    ++files;
    // The old rule, `x > edge` as 1 - step(x, edge), on a band value or in the helpers.
    for (const char* old : {"1.0 - step(x, edge)", "step(d, band", "step(blinn_phong", "step(rim,"})
      EXPECT_EQ(f.text.find(old), std::string::npos) << f.path << ": " << old;
    EXPECT_NE(f.text.find("toon_hard_step(float edge, float x) {\n\treturn smoothstep(edge, edge + 0.0009765625, x);"),
              std::string::npos)
        << f.path;
  }
  EXPECT_EQ(files, 6);  // toon and hatch, GLSL / HLSL / Godot
}

// Feathers: round derivatives, bounded width.
TEST(Feathers, EmittedFeathersUseTheRoundBoundedGradient) {
  BuildResult b = build_text(R"({"name": "feathers", "diffuse": {"mode": "step", "feather_px": 2},
      "specular": {"feather_px": 3}, "rim": {"feather_px": 2}})");
  ASSERT_TRUE(b.preset_ok) << b.diagnostics.format();
  for (const auto& f : b.files) {
    if (!shades(f)) continue;
    EXPECT_EQ(f.text.find("fwidth("), std::string::npos) << f.path;
    bool round = f.text.find("length(vec2(dFdx(x), dFdy(x)))") != std::string::npos ||
                 f.text.find("length(float2(ddx(x), ddy(x)))") != std::string::npos;
    EXPECT_TRUE(round) << f.path;
    EXPECT_NE(f.text.find("0.125)"), std::string::npos) << f.path;
  }
  EXPECT_DOUBLE_EQ(reference::feather_width(2, 3.0), reference::kMaxFeather);
  EXPECT_DOUBLE_EQ(reference::feather_width(2, 0.01), 0.02);
}

// A plain step with a 2, 4 or 8 px feather passes --compare: no shade-colored pixels on the
// lit silhouette, where the helper pixels' gradient is unbounded.
class WideFeather : public ::testing::TestWithParam<double> {};

TEST_P(WideFeather, StepMatchesTheReferenceOnLitSilhouettes) {
  double px = GetParam();
  // With received shadows (`after`, the default): the shade side's limb is in the sphere's own
  // shadow there too.
  BuildResult build = build_text(R"({"name": "wide_feather",
      "diffuse": {"mode": "step", "threshold": 0.5, "feather_px": )" +
                                 std::to_string(px) + "}}");
  ASSERT_TRUE(build.shaders_ok) << build.diagnostics.format();
  std::string why;
  render::Renderer* renderer = testing::shared_renderer(&why);
  ASSERT_NE(renderer, nullptr) << why;
  render::Scene scene = render::make_sphere_scene(96);
  scene.objects[0].tess = 128;
  compare::RenderCheck check;
  render::RenderError rerr;
  ASSERT_TRUE(compare::check_against_reference(*renderer, build, Target::Glsl, scene, {}, {}, compare::kProbeTolerance,
                                               &check, &rerr))
      << rerr.message;
  write_png(testing::test_output_dir() + "/feather-" + std::to_string(int(px)) + ".png", check.gpu.image, nullptr);
  EXPECT_TRUE(check.pass()) << px << " px: " << check.report.summary();
}

INSTANTIATE_TEST_SUITE_P(StiffCases, WideFeather, ::testing::Values(2.0, 4.0, 8.0));

}  // namespace
}  // namespace toonc
