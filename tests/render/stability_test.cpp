// The stiff cases of the shading model (issue: "Stability"): each is rendered from the emitted
// GLSL into a float target, so a NaN or Inf the shader produces reaches the test unclamped, and
// checked three ways: every value finite, no isolated speckle pixel that the reference does not
// also have, and the picture matches the CPU reference for the same (changed) style.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "compare/render_check.h"
#include "render/preset_input.h"
#include "render_test_util.h"
#include "test_support.h"

namespace toonc {
namespace {

struct Case {
  std::string name;
  std::string preset;
  std::function<void(render::Scene&)> scene_change;
  // Changes a uniform in the render input and the same field in the style the reference reads.
  std::string uniform;
  float value = 0;
  std::function<void(StyleModel&)> style_change;
  int size = 96;
};

// A pixel that differs strongly from all 8 neighbours while they agree with each other.
std::vector<std::pair<int, int>> speckles(const ImageRGBA8& img) {
  std::vector<std::pair<int, int>> out;
  for (int y = 1; y + 1 < img.height; ++y)
    for (int x = 1; x + 1 < img.width; ++x) {
      bool isolated = true;
      int lo[3] = {255, 255, 255}, hi[3] = {0, 0, 0};
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (!dx && !dy) continue;
          if (compare::pixel_error(img, x, y, img, x + dx, y + dy) <= 40) isolated = false;
          for (int c = 0; c < 3; ++c) {
            lo[c] = std::min(lo[c], int(img.at(x + dx, y + dy)[c]));
            hi[c] = std::max(hi[c], int(img.at(x + dx, y + dy)[c]));
          }
        }
      bool neighbours_agree = hi[0] - lo[0] <= 20 && hi[1] - lo[1] <= 20 && hi[2] - lo[2] <= 20;
      if (isolated && neighbours_agree) out.push_back({x, y});
    }
  return out;
}

// The speckle detector itself: it finds a lone odd pixel and ignores edges and thin lines.
TEST(Speckles, FindsALonePixelButNotEdges) {
  ImageRGBA8 img(16, 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      uint8_t v = x < 8 ? 40 : 200;  // a hard vertical edge
      uint8_t* p = img.at(x, y);
      p[0] = p[1] = p[2] = v;
      p[3] = 255;
    }
  EXPECT_TRUE(speckles(img).empty());
  img.at(3, 5)[0] = img.at(3, 5)[1] = img.at(3, 5)[2] = 255;
  auto found = speckles(img);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], std::make_pair(3, 5));
}

// gtest prints the case by name instead of dumping its bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class Stability : public ::testing::TestWithParam<Case> {};

TEST_P(Stability, FiniteSpeckleFreeAndMatchesReference) {
  const Case& c = GetParam();
  std::string why;
  render::Renderer* renderer = testing::shared_renderer(&why);
  ASSERT_NE(renderer, nullptr) << why;
  BuildOptions options;
  options.targets = {Target::Glsl};
  BuildResult build = compile_preset_file(test::source_path("style_presets/" + c.preset + ".json"), options);
  ASSERT_TRUE(build.shaders_ok) << build.diagnostics.format();
  render::RenderInput input;
  std::string error;
  ASSERT_TRUE(render::make_render_input(build, Target::Glsl, &input, &error)) << error;
  StyleModel style = build.style;
  if (!c.uniform.empty()) {
    bool found = false;
    for (auto& v : input.surface().material)
      if (v.member == c.uniform) {
        v.values.assign(1, c.value);
        found = true;
      }
    ASSERT_TRUE(found) << c.preset << " has no uniform " << c.uniform;
    c.style_change(style);
  }
  render::Scene scene = render::make_sphere_scene(c.size);
  scene.objects[0].tess = 128;
  if (c.scene_change) c.scene_change(scene);

  render::RenderOptions ro;
  ro.float_target = true;
  compare::RenderCheck check;
  render::RenderError rerr;
  ASSERT_TRUE(compare::check_input_against_reference(*renderer, input, style, scene, ro, {}, compare::kProbeTolerance,
                                                     &check, &rerr))
      << rerr.message;
  size_t bad = 0;
  for (float f : check.gpu.linear) bad += std::isfinite(f) ? 0 : 1;
  EXPECT_EQ(bad, 0u) << "NaN or Inf in the float render";
  auto gpu_specks = speckles(check.gpu.image), ref_specks = speckles(check.reference.srgb);
  for (auto& [x, y] : gpu_specks) {
    bool explained = false;
    for (auto& [rx, ry] : ref_specks) explained = explained || (std::abs(rx - x) <= 1 && std::abs(ry - y) <= 1);
    EXPECT_TRUE(explained) << "isolated speckle pixel at (" << x << "," << y << ")";
  }
  EXPECT_TRUE(check.report.pass) << c.name << ": " << check.report.summary();
  for (auto& p : check.probes) EXPECT_TRUE(p.pass) << c.name << " probe " << p.probe.name << " error " << p.error;
  write_png(testing::test_output_dir() + "/stability-" + c.name + ".png", check.gpu.image, nullptr);
}

void light_dir(render::Scene& s, render::Vec3 d) { s.lights[0].direction = d; }

std::vector<Case> cases() {
  std::vector<Case> v;
  auto scene_case = [&](std::string name, std::string preset, std::function<void(render::Scene&)> f) {
    Case c;
    c.name = std::move(name);
    c.preset = std::move(preset);
    c.scene_change = std::move(f);
    v.push_back(c);
  };
  auto uniform_case = [&](std::string name, std::string preset, std::string uniform, float value,
                          std::function<void(StyleModel&)> f) {
    Case c;
    c.name = std::move(name);
    c.preset = std::move(preset);
    c.uniform = std::move(uniform);
    c.value = value;
    c.style_change = std::move(f);
    v.push_back(c);
  };
  scene_case("grazing_light", "study", [](render::Scene& s) { light_dir(s, {1, 0, 0.02}); });
  scene_case("grazing_light_step", "anime_cel", [](render::Scene& s) { light_dir(s, {0, 1, 0.01}); });
  // Light exactly opposite the camera: at the sphere's center pixel V + L = 0.
  scene_case("v_plus_l_zero", "study", [](render::Scene& s) { light_dir(s, {0, 0, -1}); });
  scene_case("v_plus_l_zero_step", "anime_cel", [](render::Scene& s) { light_dir(s, {0, 0, -1}); });
  // Light exactly behind the viewer: L = V at the center.
  scene_case("light_behind_viewer", "study", [](render::Scene& s) { light_dir(s, {0, 0, 1}); });
  scene_case("hdr_light", "study", [](render::Scene& s) { s.lights[0].color = {12, 12, 12}; });
  scene_case("hdr_colored_light", "anime_cel", [](render::Scene& s) { s.lights[0].color = {40, 0.2, 0.1}; });
  scene_case("hdr_point_light", "study_step", [](render::Scene& s) {
    render::Light p;
    p.directional = false;
    p.position = {-1.5, 1, 1.5};
    p.color = {30, 20, 10};
    p.range = 4;
    s.lights.push_back(p);
  });
  scene_case("one_pixel_image", "study", [](render::Scene& s) { s.width = s.height = 1; });
  scene_case("large_image", "study_step", [](render::Scene& s) { s.width = s.height = 1024; });
  uniform_case("gloss_zero", "study", "specular_gloss", 0.0f, [](StyleModel& s) { s.specular.gloss = 0; });
  uniform_case("gloss_huge", "study", "specular_gloss", 1000.0f, [](StyleModel& s) { s.specular.gloss = 1000; });
  uniform_case("threshold_zero", "study_step", "band_threshold", 0.0f, [](StyleModel& s) { s.diffuse.threshold = 0; });
  uniform_case("threshold_one", "study_step", "band_threshold", 1.0f, [](StyleModel& s) { s.diffuse.threshold = 1; });
  uniform_case("feathered_threshold_zero", "anime_cel", "band_threshold", 0.0f,
               [](StyleModel& s) { s.diffuse.threshold = 0; });
  uniform_case("feathered_threshold_one", "anime_cel", "band_threshold", 1.0f,
               [](StyleModel& s) { s.diffuse.threshold = 1; });
  uniform_case("spec_threshold_zero", "study", "specular_threshold", 0.0f, [](StyleModel& s) { s.specular.threshold = 0; });
  uniform_case("spec_threshold_one", "study", "specular_threshold", 1.0f, [](StyleModel& s) { s.specular.threshold = 1; });
  uniform_case("rim_threshold_zero", "study", "rim_threshold", 0.0f, [](StyleModel& s) { s.rim.threshold = 0; });
  uniform_case("rim_threshold_one", "study", "rim_threshold", 1.0f, [](StyleModel& s) { s.rim.threshold = 1; });
  uniform_case("rim_spread_one", "study", "rim_spread", 1.0f, [](StyleModel& s) { s.rim.spread = 1; });
  // The curve preset's LUT is sampled at d = 0 (the unlit half) and d = 1 (facing the light)
  // in every render; this case puts the light at the camera so d = 1 covers the center.
  scene_case("curve_sampled_at_0_and_1", "study", [](render::Scene& s) { light_dir(s, {0, 0, 1}); });
  return v;
}

INSTANTIATE_TEST_SUITE_P(StiffCases, Stability, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

}  // namespace
}  // namespace toonc
