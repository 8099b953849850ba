// Every bundled preset, rendered from its emitted GLSL and from its emitted HLSL on lavapipe,
// against the independent CPU reference; and GLSL against HLSL (docs/rendering.md states the
// tolerances). Images are 96 px with a 128-segment sphere: the tessellation at which the
// geometric error of the mesh stays inside the tolerances (see the bench table in the doc).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>

#include "compare/render_check.h"
#include "render/preset_input.h"
#include "render/preset_render_util.h"
#include "render_test_util.h"
#include "test_support.h"

namespace toonc {
namespace {

using testing::preset_name;
render::Scene test_scene() { return testing::preset_scene(); }

class PresetRender : public ::testing::TestWithParam<std::string> {};

// Renders once per (preset, target) per process; the parity test reuses the images.
const compare::RenderCheck& checked(const std::string& preset, Target target) {
  static std::map<std::pair<std::string, int>, compare::RenderCheck> cache;
  auto key = std::make_pair(preset, int(target));
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  compare::RenderCheck check;
  std::string why;
  render::Renderer* renderer = testing::shared_renderer(&why);
  if (!renderer) throw std::runtime_error(why);
  BuildOptions options;
  options.targets = {Target::Glsl, Target::Hlsl};
  BuildResult build = compile_preset_file(preset, options);
  if (!build.shaders_ok) throw std::runtime_error(preset + ": shaders did not validate:\n" + build.diagnostics.format());
  render::RenderError error;
  if (!compare::check_against_reference(*renderer, build, target, test_scene(), {}, {}, compare::kProbeTolerance,
                                        &check, &error))
    throw std::runtime_error(error.message);
  std::string base = testing::test_output_dir() + "/" + preset_name(preset) + "-" + target_name(target);
  write_png(base + ".png", check.gpu.image, nullptr);
  write_png(base + "-reference.png", check.reference.srgb, nullptr);
  write_png(base + "-diff.png", compare::diff_image(check.gpu.image, check.reference.srgb, {}), nullptr);
  std::printf("%s %s: %s; probes %s; gpu %.1f ms, reference %.1f ms\n", preset_name(preset).c_str(),
              target_name(target), check.report.summary().c_str(), check.probes_pass ? "ok" : "FAIL", check.gpu.gpu_ms,
              check.reference.ms);
  return cache.emplace(key, std::move(check)).first->second;
}

void expect_matches_reference(const std::string& preset, Target target) {
  testing::expect_matches_reference(checked(preset, target), preset + " " + target_name(target));
}

TEST_P(PresetRender, GlslMatchesReference) { expect_matches_reference(GetParam(), Target::Glsl); }
TEST_P(PresetRender, HlslMatchesReference) { expect_matches_reference(GetParam(), Target::Hlsl); }

TEST_P(PresetRender, GlslAndHlslAgreeWithin1) {
  const compare::RenderCheck& g = checked(GetParam(), Target::Glsl);
  const compare::RenderCheck& h = checked(GetParam(), Target::Hlsl);
  compare::CompareReport r = compare::compare_images(h.gpu.image, g.gpu.image, {});
  EXPECT_LE(r.max_abs, 1) << "GLSL and HLSL renders differ: " << r.summary();
  std::printf("%s glsl vs hlsl: max %d levels\n", preset_name(GetParam()).c_str(), r.max_abs);
}

// MSAA on: the reference models coverage per sample with shading once per pixel. At 128 px:
// the silhouette pixels where MSAA edge shading differs from the reference's model are about
// 0.6% of a 96 px image and 0.3-0.5% of a 128 px one (docs/rendering.md).
TEST_P(PresetRender, Msaa4MatchesReference) {
  std::string why;
  render::Renderer* renderer = testing::shared_renderer(&why);
  ASSERT_NE(renderer, nullptr) << why;
  BuildOptions options;
  options.targets = {Target::Glsl};
  BuildResult build = compile_preset_file(GetParam(), options);
  ASSERT_TRUE(build.shaders_ok) << build.diagnostics.format();
  render::RenderOptions ro;
  ro.samples = 4;
  compare::RenderCheck check;
  render::RenderError error;
  render::Scene scene = test_scene();
  scene.width = scene.height = 128;
  ASSERT_TRUE(compare::check_against_reference(*renderer, build, Target::Glsl, scene, ro, {},
                                               compare::kProbeTolerance, &check, &error))
      << error.message;
  EXPECT_TRUE(check.pass()) << check.report.summary();
  // Antialiasing must actually change the silhouette (coverage blends), not be ignored.
  compare::RenderCheck aliased;
  ASSERT_TRUE(compare::check_against_reference(*renderer, build, Target::Glsl, scene, {}, {},
                                               compare::kProbeTolerance, &aliased, &error));
  EXPECT_GT(compare::compare_images(check.gpu.image, aliased.gpu.image, {}).max_abs, 8);
}

// The renderer holds the emitted shaders to the plan: a plan that promised no band LUT for a
// shader that samples one (or the other way round) is refused, not rendered with a zero texture.
TEST(PlanAgreement, MismatchIsRefused) {
  std::string why;
  render::Renderer* renderer = testing::shared_renderer(&why);
  ASSERT_NE(renderer, nullptr) << why;
  BuildOptions options;
  options.targets = {Target::Glsl};
  BuildResult build = compile_preset_file(test::source_path("style_presets/study.json"), options);
  render::RenderInput input;
  std::string error;
  ASSERT_TRUE(render::make_render_input(build, Target::Glsl, &input, &error)) << error;
  ASSERT_TRUE(input.surface().band_curve_texture);
  input.surface().band_curve_texture = false;
  render::RenderOutput out;
  render::RenderError rerr;
  EXPECT_FALSE(renderer->render(test_scene(), input, {}, &out, &rerr));
  EXPECT_EQ(rerr.kind, render::RenderErrorKind::BadInput);
  EXPECT_NE(rerr.message.find("band_curve_texture=false"), std::string::npos) << rerr.message;
}

INSTANTIATE_TEST_SUITE_P(Bundled, PresetRender, ::testing::ValuesIn(test::bundled_presets()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return preset_name(info.param); });

}  // namespace
}  // namespace toonc
