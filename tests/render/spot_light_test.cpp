// Spot lights in the GLSL/HLSL host (issue 16): Godot's SpotLight3D cone (spot_angle +
// spot_angle_attenuation, docs/shading-model.md "Spot lights") in the scene file, --spot-light
// and the plan's lights.spot; rendered against the CPU reference, which implements the same
// cone. Before the cone, the host lit a spot as a point light: these renders differed from the
// reference outside the cone and along its soft edge.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "compare/render_check.h"
#include "render/preset_input.h"
#include "render/scene.h"
#include "render_test_util.h"
#include "test_support.h"

namespace toonc {
namespace {

render::Renderer& renderer() {
  std::string why;
  render::Renderer* r = testing::shared_renderer(&why);
  if (!r) throw std::runtime_error(why);
  return *r;
}

// The lone sphere under one spot light whose cone edge crosses it.
render::Scene spot_scene(double angle, double attenuation) {
  render::Scene s = render::make_sphere_scene(96);
  s.objects[0].tess = 128;
  render::Light spot;
  spot.directional = false;
  spot.position = {1.2, 1.6, 2.4};
  spot.spot_direction = render::Vec3{0.35, 0.1, 0} - spot.position;  // aimed right of the center
  spot.spot_angle_degrees = angle;
  spot.spot_attenuation = attenuation;
  spot.range = 9;
  spot.color = {1.6, 1.5, 1.4};
  s.lights = {spot};
  return s;
}

BuildResult build_for_spots(const std::string& preset, MultiLightPolicy policy) {
  BuildResult plain = compile_preset_file(test::source_path("style_presets/" + preset + ".json"), {});
  StyleModel style = plain.style;
  style.multi_light = policy;
  style.name = preset + (policy == MultiLightPolicy::Accumulate ? "_accumulate" : "") + "_spot";
  BuildOptions options;
  options.targets = {Target::Glsl, Target::Hlsl};
  options.plan.scene.spot_lights = 1;
  options.plan.scene.point_lights = 2;
  return compile_style(style, style.name + ".json", options);
}

compare::RenderCheck check(const BuildResult& build, Target target, const render::Scene& scene) {
  compare::RenderCheck c;
  render::RenderError error;
  EXPECT_TRUE(compare::check_against_reference(renderer(), build, target, scene, {}, {}, compare::kProbeTolerance, &c,
                                               &error))
      << error.message;
  std::string base = testing::test_output_dir() + "/spot-" + build.style.name + "-" + target_name(target);
  if (!c.gpu.image.empty()) write_png(base + ".png", c.gpu.image, nullptr);
  if (!c.reference.srgb.empty()) write_png(base + "-reference.png", c.reference.srgb, nullptr);
  std::printf("%s %s: %s\n", build.style.name.c_str(), target_name(target), c.report.summary().c_str());
  return c;
}

int luma(const ImageRGBA8& img, int x, int y) {
  const uint8_t* p = img.at(x, y);
  return (p[0] * 2126 + p[1] * 7152 + p[2] * 722) / 10000;
}

class SpotRender : public ::testing::TestWithParam<std::tuple<std::string, MultiLightPolicy, double, double>> {};

TEST_P(SpotRender, MatchesTheReferenceInBothTargets) {
  auto [preset, policy, angle, attenuation] = GetParam();
  BuildResult build = build_for_spots(preset, policy);
  ASSERT_TRUE(build.shaders_ok) << build.diagnostics.format();
  render::Scene scene = spot_scene(angle, attenuation);
  compare::RenderCheck g = check(build, Target::Glsl, scene), h = check(build, Target::Hlsl, scene);
  for (const auto* c : {&g, &h}) {
    EXPECT_TRUE(c->report.pass) << c->report.summary();
    EXPECT_GT(c->report.psnr, 30.0) << c->report.summary();
  }
  if (g.gpu.image.empty() || h.gpu.image.empty()) return;
  EXPECT_LE(compare::compare_images(h.gpu.image, g.gpu.image, {}).max_abs, 1) << "GLSL and HLSL differ";
  // The cone's axis meets the sphere near pixel (71, 28); the left edge (30, 48) lies outside
  // the cone (24 degrees off the axis) though it faces the light (N.L 0.19).
  EXPECT_LT(luma(g.gpu.image, 30, 48) + 30, luma(g.gpu.image, 71, 28)) << "the cone does not darken its outside";
}

INSTANTIATE_TEST_SUITE_P(
    Cones, SpotRender,
    ::testing::Values(std::make_tuple("study_step", MultiLightPolicy::PerLight, 14.0, 1.0),
                      std::make_tuple("study_step", MultiLightPolicy::PerLight, 14.0, 4.0),
                      std::make_tuple("anime_cel", MultiLightPolicy::Accumulate, 16.0, 0.5)),
    [](const auto& info) {
      return std::get<0>(info.param) + (std::get<1>(info.param) == MultiLightPolicy::Accumulate ? "_accumulate" : "") +
             "_attenuation_" + std::to_string(int(std::get<3>(info.param) * 10));
    });

// Shaders planned for a scene without spot lights cannot draw one: refused, not lit as a point.
TEST(SpotLight, ShadersWithoutConesRefuseASpotScene) {
  BuildOptions options;
  options.targets = {Target::Glsl};
  BuildResult build = compile_preset_file(test::source_path("style_presets/study_step.json"), options);
  render::RenderInput input;
  std::string why;
  ASSERT_TRUE(render::make_render_input(build, Target::Glsl, &input, &why)) << why;
  render::RenderOutput out;
  render::RenderError error;
  EXPECT_FALSE(renderer().render(spot_scene(14, 1), input, {}, &out, &error));
  EXPECT_NE(error.message.find("spot"), std::string::npos) << error.message;
}

TEST(SpotLight, PlanAddsTheConesOnlyForSpotScenes) {
  BuildResult with = build_for_spots("study_step", MultiLightPolicy::PerLight);
  EXPECT_TRUE(with.plan.has("lights.spot"));
  BuildResult without = compile_preset_file(test::source_path("style_presets/study_step.json"), {});
  EXPECT_FALSE(without.plan.has("lights.spot"));
  // The Frame block the compiled fragment stage declares: the cone members only with spots.
  auto frame_has = [](const BuildResult& b, const std::string& member) {
    const StageResult* fs = b.find_stage(Target::Glsl, PassKind::Toon, "fragment");
    if (!fs) return false;
    for (const ResourceBinding& r : fs->reflection.resources)
      if (r.name == "Frame")
        for (const BlockMember& m : r.members)
          if (m.name == member) return true;
    return false;
  };
  EXPECT_FALSE(frame_has(without, "light_spot"));
  EXPECT_TRUE(frame_has(with, "light_spot"));
  EXPECT_TRUE(frame_has(with, "light_spot_params"));
}

TEST(SpotLight, SceneFileReadsConesAndRefusesBadAngles) {
  render::Scene s;
  std::string error;
  ASSERT_TRUE(render::parse_scene_json(
      R"({"lights": [{"type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0], "angle": 30,
                      "angle_attenuation": 2, "range": 4}]})",
      render::make_sphere_scene(16), &s, &error))
      << error;
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_TRUE(s.lights[0].spot());
  EXPECT_EQ(s.lights[0].spot_angle_degrees, 30);
  EXPECT_EQ(s.lights[0].spot_attenuation, 2);
  EXPECT_EQ(s.lights[0].spot_direction.y, -1);
  ASSERT_TRUE(render::parse_scene_json(R"({"lights": [{"type": "spot", "position": [0, 2, 0]}]})",
                                       render::make_sphere_scene(16), &s, &error));
  EXPECT_EQ(s.lights[0].spot_angle_degrees, 45);  // Godot's default
  for (const char* bad : {R"({"lights": [{"type": "spot", "angle": 0}]})", R"({"lights": [{"type": "spot", "angle": 91}]})",
                          R"({"lights": [{"type": "spot", "angle_attenuation": 0}]})",
                          R"({"lights": [{"type": "spot", "direction": [0, 0, 0]}]})"}) {
    EXPECT_FALSE(render::parse_scene_json(bad, render::make_sphere_scene(16), &s, &error)) << bad;
    EXPECT_NE(error.find("scene.json:1:"), std::string::npos) << error;
  }
}

TEST(SpotLight, FlagIsCheckedLikeTheSceneFile) {
  std::string preset = test::source_path("style_presets/study_step.json");
  std::string png = testing::test_output_dir() + "/spot-flag.png";
  for (const char* args : {"--spot-light 1,1,1,0,-1,0,1,1,1,5", "--spot-light 1,1,1,0,-1,0,1,1,1,5,0",
                           "--spot-light 1,1,1,0,-1,0,1,1,1,5,120", "--spot-light 1,1,1,0,0,0,1,1,1,5,30"}) {
    std::string out, err;
    EXPECT_EQ(test::run_cli("render " + preset + " -o " + png + " --size 8 " + args, &out, &err), 2) << args << err;
    EXPECT_NE(err.find("--spot-light"), std::string::npos) << args << ": " << err;
  }
  std::string out, err;
  EXPECT_EQ(test::run_cli("render " + preset + " -o " + png + " --size 32 --compare --spot-light 1.2,1.6,2.4,-0.85,-1.5,-2.4,1.6,1.5,1.4,9,14",
                          &out, &err),
            0)
      << err;
}

}  // namespace
}  // namespace toonc
