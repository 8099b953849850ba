// Anti-aliased edge lines (docs/rendering.md, "Anti-aliased edge lines"): the edge pass drawn on
// a supersampled frame with the preset's pixel lengths scaled, resolved by a box filter, against
// the CPU edge reference resolved the same way. Each resolved pixel's coverage must match within
// the samples the per-sample rule lets differ; the anti-aliased coverage must come closer to a
// finer grid's than the one-sample mask does; and one wrong sample must be caught.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "edges_test_util.h"
#include "render/supersample.h"
#include "style/supersampling.h"
#include "style/preset_fields.h"
#include "test_support.h"

namespace toonc {
namespace {

using testing::edges_renderer;

// A bundled preset compiled with its pixel lengths scaled by `grid`.
BuildResult compile_scaled(const std::string& preset, int grid) {
  BuildOptions options;
  options.targets = {Target::Glsl, Target::Hlsl};
  BuildResult read = read_preset_only(test::source_path("style_presets/" + preset + ".json"), options);
  EXPECT_TRUE(read.preset_ok);
  scale_for_supersampling(&read.style, grid);
  BuildResult b = compile_style(read.style, preset, options);
  EXPECT_TRUE(b.shaders_ok);
  return b;
}

struct Supersampled {
  compare::EdgesCheck check;
  compare::ResolvedEdges resolved;
  EdgeStyle style;
};

Supersampled run_supersampled(const std::string& preset, const render::Scene& scene, int grid,
                              Target target = Target::Glsl) {
  Supersampled s;
  BuildResult build = compile_scaled(preset, grid);
  render::RenderError error;
  if (!compare::check_edges(edges_renderer(), build, target, render::supersampled_scene(scene, grid), &s.check, &error))
    throw std::runtime_error(error.message);
  s.style = build.style.edges;
  s.resolved = compare::resolve_supersampled(s.check, s.style, {}, grid);
  return s;
}

// The reference's resolved line coverage (what the GPU's is held to).
std::vector<double> reference_coverage(const Supersampled& s) {
  return render::box_resolve(s.check.reference.dilated, s.check.reference.width, s.check.reference.height, 1,
                             s.resolved.factor);
}

TEST(EdgesAntialias, SupersampledLinesMatchTheResolvedReference) {
  for (std::string preset : {"study_edges", "comic_ink"}) {
    for (Target target : {Target::Glsl, Target::Hlsl}) {
      Supersampled s = run_supersampled(preset, render::make_edges_scene(48), 2, target);
      EXPECT_EDGES_AGREE(s.check.detection);
      EXPECT_EDGES_AGREE(s.check.final);
      const compare::CoverageAgreement& c = s.resolved.coverage;
      EXPECT_TRUE(c.pass()) << preset << ": " << c.unexplained << " pixels off by more than their samples allow";
      EXPECT_EQ(s.resolved.image.width, 48);
      // Anti-aliased: a share of the inked pixels are partly covered, not 0 or 1 (the rest lie
      // inside the lines: 15-16% of them at 48 px, measured).
      EXPECT_GT(c.partial, c.covered / 10) << preset << ": " << c.partial << " of " << c.covered;
      std::cout << preset << (target == Target::Glsl ? " glsl" : " hlsl") << ": " << c.covered << " inked pixels, "
                << c.partial << " partly covered, max coverage error " << c.max_error << "\n";
    }
  }
}

// Supersampling anti-aliases the lines and changes nothing else: the detector's taps and the
// dilation disc are one picture pixel apart at any grid, so the same lines come out as on one
// sample per pixel, as much ink, with soft edges.
TEST(EdgesAntialias, TheSameLinesComeOutOnlyAntiAliased) {
  for (std::string preset : {"study_edges", "comic_ink"}) {
    const render::Scene scene = render::make_edges_scene(48);
    std::vector<double> one = reference_coverage(run_supersampled(preset, scene, 1));
    std::vector<double> two = reference_coverage(run_supersampled(preset, scene, 2));
    double ink_one = 0, ink_two = 0;
    int line_pixels = 0, lost = 0, gained = 0;
    for (size_t i = 0; i < one.size(); ++i) {
      ink_one += one[i];
      ink_two += two[i];
      if (one[i] > 0) ++line_pixels;
      if (one[i] > 0 && two[i] == 0) ++lost;
      if (one[i] == 0 && two[i] >= 0.75) ++gained;
    }
    std::cout << preset << ": ink " << ink_one << " -> " << ink_two << ", " << lost << " of " << line_pixels
              << " line pixels lost, " << gained << " gained at coverage >= 3/4\n";
    // The one-sample dilation disc is coarse (3 px: a 3x3 square) where the 2x2 grid's is rounder
    // (6 samples), so diagonal thick lines gain a little ink: comic_ink +5%, 22 pixels, measured.
    EXPECT_NEAR(ink_two, ink_one, ink_one * 0.1) << preset;
    EXPECT_LE(lost, line_pixels / 50) << preset;
    EXPECT_LE(gained, line_pixels / 20) << preset;
  }
}

// The mean |coverage - the 4x4 grid's coverage| over the pixels either inks: the stair-step
// error. The 2x2 grid must halve the one-sample mask's, at least.
TEST(EdgesAntialias, CoverageComesCloserToAFinerGrid) {
  const render::Scene scene = render::make_edges_scene(48);
  std::vector<double> fine = reference_coverage(run_supersampled("comic_ink", scene, 4));
  auto error_to_fine = [&](int grid) {
    std::vector<double> coverage = reference_coverage(run_supersampled("comic_ink", scene, grid));
    double sum = 0;
    int n = 0;
    for (size_t i = 0; i < fine.size(); ++i) {
      if (fine[i] == 0 && coverage[i] == 0) continue;
      sum += std::abs(coverage[i] - fine[i]);
      ++n;
    }
    return sum / std::max(n, 1);
  };
  const double one = error_to_fine(1), two = error_to_fine(2);
  std::cout << "mean coverage error to the 4x4 grid: 1 sample " << one << ", 2x2 " << two << "\n";
  EXPECT_LT(two, one * 0.5);
}

// One sample of the GPU's final mask flipped where the reference is unambiguous: its pixel's
// coverage is off by 1/4, more than the rule allows, and the check says so.
TEST(EdgesAntialias, OneWrongSampleIsCaught) {
  Supersampled s = run_supersampled("study_edges", render::make_edges_scene(32), 2);
  ASSERT_TRUE(s.resolved.coverage.pass());
  size_t flipped = 0;
  while (flipped < s.check.reference.dilated.size() &&
         (s.check.reference.dilated[flipped] != 1 || s.check.reference.ambiguous_dilated[flipped]))
    ++flipped;
  ASSERT_LT(flipped, s.check.reference.dilated.size());
  s.check.gpu.final_rgba[flipped * 4 + 3] = 0;
  compare::ResolvedEdges wrong = compare::resolve_supersampled(s.check, s.style, {}, 2);
  EXPECT_EQ(wrong.coverage.unexplained, 1);
  EXPECT_NEAR(wrong.coverage.max_error, 0.25, 1e-6);
}

TEST(EdgesAntialias, SupersamplingNeedsASquareGrid) {
  EXPECT_EQ(render::supersampling_factor(1), 1);
  EXPECT_EQ(render::supersampling_factor(4), 2);
  EXPECT_EQ(render::supersampling_factor(16), 4);
  EXPECT_EQ(render::supersampling_factor(2), 0);
  EXPECT_EQ(render::supersampling_factor(8), 0);
  EXPECT_EQ(render::supersampling_factor_within(8), 2);
  EXPECT_EQ(render::supersampling_factor_within(2), 1);
}

// Every length the preset gives in pixels scales: the fields named `*_px` and a `pixels`
// outline's width. A new `*_px` field fails the first check until scale_for_supersampling knows it.
TEST(Supersampling, EveryPixelLengthScales) {
  std::set<std::string> pixel_fields;
  for (const FieldDef& f : preset_fields())
    if (std::string(f.path).ends_with("_px")) pixel_fields.insert(std::string(f.path));
  EXPECT_EQ(pixel_fields, (std::set<std::string>{"/diffuse/feather_px", "/specular/feather_px", "/rim/feather_px",
                                                 "/edges/line/thickness_px"}));
  StyleModel s;
  s.diffuse.feather_px = 1.5;
  s.specular.feather_px = 2;
  s.rim.feather_px = 0.5;
  s.outline.unit = OutlineUnit::Pixels;
  s.outline.width = 3;
  s.edges.thickness_px = 2;
  scale_for_supersampling(&s, 2);
  EXPECT_EQ(s.diffuse.feather_px, 3);
  EXPECT_EQ(s.specular.feather_px, 4);
  EXPECT_EQ(s.rim.feather_px, 1);
  EXPECT_EQ(s.outline.width, 6);
  EXPECT_EQ(s.edges.thickness_px, 2) << "the edge shaders scale it by edge_supersampling";
  EXPECT_EQ(s.edges.supersampling, 2);
  StyleModel m;
  m.outline.unit = OutlineUnit::Model;
  m.outline.width = 0.02;
  scale_for_supersampling(&m, 2);
  EXPECT_EQ(m.outline.width, 0.02) << "object units do not depend on the pixel size";
}

}  // namespace
}  // namespace toonc
