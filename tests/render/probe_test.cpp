// The probes catch a wrong band value: the same preset rendered with one material uniform
// changed (as a buggy emitter or host would) must fail a probe, while the unchanged render passes.
#include <gtest/gtest.h>

#include "compare/render_check.h"
#include "render/preset_input.h"
#include "render_test_util.h"
#include "test_support.h"

namespace toonc {
namespace {

struct Fixture {
  BuildResult build;
  render::RenderInput input;
  render::Scene scene;
};

Fixture load(const std::string& preset, int size = 96) {
  Fixture f;
  BuildOptions options;
  options.targets = {Target::Glsl};
  f.build = compile_preset_file(test::source_path("style_presets/" + preset), options);
  std::string error;
  EXPECT_TRUE(render::make_render_input(f.build, Target::Glsl, &f.input, &error)) << error;
  f.scene = render::make_sphere_scene(size);
  f.scene.objects[0].tess = 128;
  return f;
}

std::vector<float>* member(render::RenderInput& in, const std::string& name) {
  for (auto& v : in.surface().material)
    if (v.member == name) return &v.values;
  return nullptr;
}

// Runs the check and returns the names of the failing probes.
std::vector<std::string> failing_probes(const Fixture& f, const render::RenderInput& input,
                                        compare::CompareReport* report = nullptr) {
  std::string why;
  render::Renderer* renderer = testing::shared_renderer(&why);
  EXPECT_NE(renderer, nullptr) << why;
  if (!renderer) return {"no renderer"};
  compare::RenderCheck check;
  render::RenderError error;
  EXPECT_TRUE(compare::check_input_against_reference(*renderer, input, f.build.style, f.scene, {}, {},
                                                     compare::kProbeTolerance, &check, &error))
      << error.message;
  if (report) *report = check.report;
  // lit, shade, the two terminator sides, rim or specular, background: a check with fewer
  // probes would pass without looking.
  EXPECT_GE(check.probes.size(), 4u) << "too few probes were placed";
  std::vector<std::string> failing;
  for (auto& p : check.probes)
    if (!p.pass) failing.push_back(p.probe.name);
  return failing;
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

TEST(Probes, UnchangedPresetPassesEveryProbe) {
  Fixture f = load("study_step.json");
  EXPECT_TRUE(failing_probes(f, f.input).empty());
}

TEST(Probes, WrongShadeColorFailsTheShadeProbes) {
  Fixture f = load("study_step.json");
  render::RenderInput wrong = f.input;
  std::vector<float>* shade = member(wrong, "shade_color");
  ASSERT_NE(shade, nullptr);
  for (float& c : *shade) c = std::min(1.0f, c + 0.08f);  // a modest error in the dark band
  auto failing = failing_probes(f, wrong);
  EXPECT_TRUE(contains(failing, "shade")) << "a wrong shade color went unnoticed";
  EXPECT_TRUE(contains(failing, "terminator_shade"));
}

TEST(Probes, ShiftedThresholdFailsTheTerminatorProbes) {
  Fixture f = load("study_step.json");
  render::RenderInput wrong = f.input;
  std::vector<float>* threshold = member(wrong, "band_threshold");
  ASSERT_NE(threshold, nullptr);
  (*threshold)[0] += 0.12f;  // moves the terminator by a few pixels: edges alone tolerate one
  compare::CompareReport report;
  auto failing = failing_probes(f, wrong, &report);
  EXPECT_TRUE(contains(failing, "terminator_lit") || contains(failing, "terminator_shade"))
      << "a moved band edge went unnoticed; compare said: " << report.summary();
}

TEST(Probes, WrongLitColorFailsTheLitProbe) {
  Fixture f = load("flat_minimal.json");
  render::RenderInput wrong = f.input;
  std::vector<float>* base = member(wrong, "base_color");
  ASSERT_NE(base, nullptr);
  (*base)[1] *= 0.9f;
  auto failing = failing_probes(f, wrong);
  EXPECT_TRUE(contains(failing, "lit"));
}

}  // namespace
}  // namespace toonc
