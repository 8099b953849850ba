// The renderer against the CPU reference with hand-written shaders (tests/render/shaders/):
// proves the renderer, the reference and the comparison independently of the emitted shaders.
#include <gtest/gtest.h>

#include <cmath>

#include "compare/compare.h"
#include "compare/probes.h"
#include "image/image.h"
#include "reference/reference.h"
#include "render_test_util.h"

namespace toonc {
namespace {

using render::RenderError;
using render::RenderOptions;
using render::RenderOutput;

TEST(MiniShaderRender, MatchesReference) {
  std::string why;
  render::Renderer* renderer = testing::shared_renderer(&why);
  ASSERT_NE(renderer, nullptr) << why;
  StyleModel style = testing::make_mini_style();
  render::Scene scene = render::make_sphere_scene(96);
  scene.objects[0].tess = 96;
  RenderOutput out;
  RenderError err;
  ASSERT_TRUE(renderer->render(scene, testing::mini_shader_input(style), RenderOptions{}, &out, &err)) << err.message;
  reference::ReferenceImage ref;
  std::string error;
  ASSERT_TRUE(reference::render_reference(style, scene, {}, &ref, &error)) << error;
  std::string dir = testing::test_output_dir();
  write_png(dir + "/mini_gpu.png", out.image, nullptr);
  write_png(dir + "/mini_ref.png", ref.srgb, nullptr);
  compare::CompareOptions opts;
  compare::CompareReport report = compare::compare_images(out.image, ref.srgb, opts);
  write_png(dir + "/mini_diff.png", compare::diff_image(out.image, ref.srgb, opts), nullptr);
  EXPECT_TRUE(report.pass) << report.summary();
  auto probes = compare::find_probes(ref);
  EXPECT_GE(probes.size(), 5u);
  for (auto& r : compare::check_probes(out.image, probes, 3.0))
    EXPECT_TRUE(r.pass) << r.probe.name << " at " << r.probe.x << "," << r.probe.y << " error " << r.error;
  std::printf("mini: %s; gpu %.2f ms, reference %.2f ms\n", report.summary().c_str(), out.gpu_ms, ref.ms);
}

// The NaN/Inf check of the stability tests is not vacuous: a shader that writes NaN and Inf
// shows them in the float target (and as 0 / 255 in the sRGB encode).
TEST(MiniShaderRender, FloatTargetShowsNanAndInf) {
  std::string why;
  render::Renderer* renderer = testing::shared_renderer(&why);
  ASSERT_NE(renderer, nullptr) << why;
  StyleModel style = testing::make_mini_style();
  render::RenderInput input = testing::mini_shader_input(style);
  CompileOutput bad = compile_to_spirv(testing::detail::read_text(std::string(TOONC_SOURCE_DIR) +
                                                                    "/tests/render/shaders/mini_nan.frag"),
                                       SourceLanguage::Glsl, ShaderStage::Fragment, "main", "mini_nan.frag");
  ASSERT_TRUE(bad.ok);
  input.surface().fragment = {bad.spirv, reflect_spirv(bad.spirv)};
  render::RenderOptions options;
  options.float_target = true;
  RenderOutput out;
  RenderError err;
  render::Scene scene = render::make_sphere_scene(32);
  ASSERT_TRUE(renderer->render(scene, input, options, &out, &err)) << err.message;
  size_t nan = 0, inf = 0;
  for (float f : out.linear) {
    nan += std::isnan(f) ? 1 : 0;
    inf += std::isinf(f) ? 1 : 0;
  }
  EXPECT_GT(nan, 0u);
  EXPECT_GT(inf, 0u);
}

}  // namespace
}  // namespace toonc
