// The edge pass on lavapipe against the independent CPU reference (lib/reference/edge_reference),
// on the edges scene (overlapping spheres, a cube, a floor, two "boots" 0.02 apart): every source
// alone, combinations, thick lines through the real dilation pass, GLSL vs HLSL parity.
#include <gtest/gtest.h>

#include "edges_test_util.h"
#include "image/image.h"

namespace toonc {
namespace {

using testing::EdgesRun;

render::Scene edges_scene() { return render::make_edges_scene(96); }

void save(const EdgesRun& r, const std::string& name) {
  std::string error;
  write_png(testing::test_output_dir() + "/" + name + ".png", r.gpu.image, &error);
}

struct SourceCase {
  const char* name;
  const char* edges_json;
  int min_line_pixels;
};

class EdgesSourceTest : public ::testing::TestWithParam<SourceCase> {};

TEST_P(EdgesSourceTest, MatchesTheReference) {
  const SourceCase& c = GetParam();
  EdgesRun r = testing::run_edges(testing::edges_preset(c.edges_json), edges_scene());
  save(r, std::string("edges_") + c.name);
  auto a = testing::first_pass_agreement(r);
  EXPECT_GE(a.line_pixels, c.min_line_pixels) << "the source found too few edges to test anything";
  EXPECT_LT(a.line_pixels, a.pixels / 3) << "the source drew lines almost everywhere";
  EXPECT_EDGES_AGREE(a);
}

INSTANTIATE_TEST_SUITE_P(
    EachSourceAndCombination, EdgesSourceTest,
    ::testing::Values(
        SourceCase{"color_bt709", R"({"sources": {"color": {"grayscale": "bt709"}}})", 150},
        SourceCase{"color_lightness", R"({"sources": {"color": {"grayscale": "lightness"}}})", 150},
        SourceCase{"color_average", R"({"sources": {"color": {"grayscale": "average", "tolerance": 0.2}}})", 150},
        SourceCase{"color_bt601_roberts", R"({"kernel": "roberts", "sources": {"color": {"grayscale": "bt601", "min_magnitude": 0.15}}})", 100},
        SourceCase{"normal_gray", R"({"sources": {"normal": {"mode": "gray", "min_magnitude": 0.3}}})", 150},
        SourceCase{"normal_per_channel", R"({"sources": {"normal": {"mode": "per_channel"}}})", 150},
        SourceCase{"depth_scaled", R"({"sources": {"depth": {"scale_with_depth": true}}})", 150},
        SourceCase{"depth_world", R"({"sources": {"depth": {"scale_with_depth": false, "min_magnitude": 2.0}}})", 150},
        SourceCase{"depth_grazing", R"({"grazing_mask": true, "sources": {"depth": {"min_magnitude": 0.3}}})", 100},
        SourceCase{"normal_depth_max", R"({"sources": {"normal": {}, "depth": {}}})", 200},
        SourceCase{"normal_depth_sum", R"({"combine": "sum", "sources": {"normal": {"weight": 0.5}, "depth": {"weight": 0.5}}})", 200},
        SourceCase{"all_three", R"({"sources": {"color": {}, "normal": {"weight": 0.6}, "depth": {"weight": 0.8}}, "combine": "sum"})", 200}),
    [](const ::testing::TestParamInfo<SourceCase>& info) { return std::string(info.param.name); });

TEST(EdgesRender, ThickLinesComeFromTheDilationPassAndMatchTheReference) {
  for (int thickness : {3, 4}) {
    std::string json = R"({"sources": {"normal": {}, "depth": {}}, "line": {"color": "#200010", "thickness_px": )" +
                       std::to_string(thickness) + "}}";
    EdgesRun r = testing::run_edges(testing::edges_preset(json), edges_scene());
    save(r, "edges_thick_" + std::to_string(thickness));
    EXPECT_EDGES_AGREE(testing::first_pass_agreement(r));
    auto thick = testing::final_agreement(r);
    EXPECT_EDGES_AGREE(thick);
    auto thin = testing::first_pass_agreement(r);
    EXPECT_GT(thick.line_pixels, thin.line_pixels * 6 / 5) << "dilation did not widen the lines";
    // The composite: line color over the scene where the widened mask is set.
    int off = 0;
    for (size_t i = 0; i < r.reference.dilated.size(); ++i) {
      if (r.reference.ambiguous_dilated[i]) continue;
      for (int ch = 0; ch < 3; ++ch)
        off += std::abs(double(r.gpu.final_rgba[i * 4 + ch]) - r.reference.composite[i * 3 + ch]) > 1e-4;
    }
    EXPECT_EQ(off, 0);
  }
}

TEST(EdgesRender, GlslAndHlslAgreeWithinOneStep) {
  std::string json = testing::edges_preset(
      R"({"sources": {"color": {}, "normal": {}, "depth": {}}, "grazing_mask": true, "line": {"thickness_px": 2}})");
  EdgesRun glsl = testing::run_edges(json, edges_scene(), Target::Glsl);
  EdgesRun hlsl = testing::run_edges(json, edges_scene(), Target::Hlsl);
  save(hlsl, "edges_hlsl");
  int worst = 0;
  for (size_t i = 0; i < glsl.gpu.image.pixels.size(); ++i)
    worst = std::max(worst, std::abs(int(glsl.gpu.image.pixels[i]) - int(hlsl.gpu.image.pixels[i])));
  EXPECT_LE(worst, 1) << "GLSL and HLSL edge images differ by more than 1/255";
  EXPECT_EDGES_AGREE(testing::final_agreement(hlsl));
}


TEST(EdgesRender, OddSizedFramesAndHdrLightThroughTheWholePipeline) {
  render::Scene scene = render::make_edges_scene(37);
  scene.height = 23;                      // odd and not square
  scene.lights[0].color = {6.0, 5.5, 5.0};  // HDR light: the color buffer holds values above 1
  std::string preset = testing::edges_preset(
      R"({"sources": {"color": {"grayscale": "lightness"}, "depth": {}}, "line": {"thickness_px": 2}})");
  preset.replace(preset.find(R"("diffuse")"), 0, R"("lights": {"clamp": false}, )");
  EdgesRun r = testing::run_edges(preset, scene, Target::Hlsl);
  float brightest = 0;
  for (size_t i = 0; i < r.gbuffer.color.size(); i += 4) brightest = std::max(brightest, r.gbuffer.color[i]);
  EXPECT_GT(brightest, 1.5f) << "the G-buffer color should keep HDR values";
  EXPECT_GT(r.detection.line_pixels, 30);
  EXPECT_EDGES_AGREE(testing::first_pass_agreement(r));
  EXPECT_EDGES_AGREE(testing::final_agreement(r));
}

TEST(EdgesRender, TheBundledStudyEdgesPresetMatchesTheReference) {
  BuildOptions options;
  options.targets = {Target::Glsl, Target::Hlsl};
  BuildResult b = compile_preset_file("style_presets/study_edges.json", options);
  ASSERT_TRUE(b.shaders_ok) << b.diagnostics.format();
  EdgesRun r;
  render::RenderError error;
  ASSERT_TRUE(compare::check_edges(testing::edges_renderer(), b, Target::Glsl, edges_scene(), &r, &error)) << error.message;
  save(r, "edges_study_edges");
  EXPECT_TRUE(r.pass());
  EXPECT_GT(r.detection.line_pixels, 200);
}


TEST(EdgesRender, BakedConstantsDrawTheSameImage) {
  std::string json = testing::edges_preset(
      R"({"combine": "sum", "sources": {"color": {"weight": 0.5}, "depth": {}}, "line": {"thickness_px": 3}})");
  BuildOptions options;
  options.targets = {Target::Glsl};
  options.plan.bake = true;
  BuildResult baked = compile_preset_text(json, "baked.json", options);
  ASSERT_TRUE(baked.shaders_ok) << baked.diagnostics.format();
  EdgesRun with_uniforms = testing::run_edges(json, edges_scene());
  EdgesRun with_constants;
  render::RenderError error;
  ASSERT_TRUE(compare::check_edges(testing::edges_renderer(), baked, Target::Glsl, edges_scene(), &with_constants, &error))
      << error.message;
  EXPECT_EQ(with_uniforms.gpu.image.pixels, with_constants.gpu.image.pixels);
}

}  // namespace
}  // namespace toonc
