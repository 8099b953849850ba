// The edge pass at the edges of its domain, on synthetic G-buffers and on the edges scene:
// border samples clamp (an edge at one border never shows at the opposite one), 1x1 and odd
// sizes, HDR colors, and depth lines at a near/far ratio of 1e6 with reversed Z. Each run is
// checked against the CPU reference with the stated tolerance (compare::MaskAgreement::pass).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "edges_test_util.h"

namespace toonc {
namespace {

render::Scene sized_scene(int w, int h) {
  render::Scene s = render::make_sphere_scene(w);
  s.width = w;
  s.height = h;
  return s;
}

// A G-buffer of flat black color, normals facing the camera and depth 0.99.
render::GBuffer flat_gbuffer(int w, int h) {
  render::GBuffer g;
  g.width = w;
  g.height = h;
  size_t n = size_t(w) * h;
  g.color.assign(n * 4, 0.0f);
  g.normal.assign(n * 4, 0.0f);
  g.depth.assign(n, 0.99f);
  for (size_t i = 0; i < n; ++i) {
    g.color[i * 4 + 3] = 1;
    g.normal[i * 4 + 0] = g.normal[i * 4 + 1] = 128 / 255.0f;
    g.normal[i * 4 + 2] = g.normal[i * 4 + 3] = 1;
  }
  return g;
}

float mask_at(const testing::EdgesRun& r, int x, int y) { return r.gpu.first_pass[(size_t(y) * r.gbuffer.width + x) * 4 + 3]; }

TEST(EdgesStability, AColorEdgeAtTheLeftBorderDoesNotWrapToTheRight) {
  const int w = 32, h = 24;
  render::GBuffer g = flat_gbuffer(w, h);
  for (int y = 0; y < h; ++y)
    for (int c = 0; c < 3; ++c) g.color[(size_t(y) * w) * 4 + c] = 1.0f;  // column 0 white
  auto r = testing::run_edges_on(testing::edges_preset(R"({"sources": {"color": {"tolerance": 0}}})"), g,
                                 sized_scene(w, h));
  for (int y = 0; y < h; ++y) {
    EXPECT_EQ(mask_at(r, 0, y), 1.0f) << "row " << y;
    EXPECT_EQ(mask_at(r, 1, y), 1.0f) << "row " << y;
    EXPECT_EQ(mask_at(r, w - 1, y), 0.0f) << "row " << y << ": the left border's edge wrapped to the right";
  }
  EXPECT_EDGES_AGREE(testing::first_pass_agreement(r));
}

TEST(EdgesStability, ADepthEdgeAtTheTopBorderDoesNotWrapToTheBottomEvenWhenDilated) {
  const int w = 20, h = 30;
  render::GBuffer g = flat_gbuffer(w, h);
  for (int x = 0; x < w; ++x) g.depth[x] = 0.5f;  // row 0 much nearer
  auto r = testing::run_edges_on(
      testing::edges_preset(R"({"sources": {"depth": {}}, "line": {"thickness_px": 5}})"), g, sized_scene(w, h));
  for (int x = 0; x < w; ++x) {
    EXPECT_EQ(mask_at(r, x, 0), 1.0f);
    EXPECT_EQ(mask_at(r, x, h - 1), 0.0f) << "column " << x;
    EXPECT_EQ(r.gpu.final_rgba[(size_t(h - 1) * w + x) * 4 + 3], 0.0f) << "the dilation wrapped, column " << x;
  }
  EXPECT_EDGES_AGREE(testing::final_agreement(r));
}

// Deterministic noise: HDR colors up to 40, random unit normals, depths in [0.9, 1).
render::GBuffer noise_gbuffer(int w, int h, uint32_t seed) {
  render::GBuffer g = flat_gbuffer(w, h);
  auto next = [&seed] {
    seed = seed * 1664525u + 1013904223u;
    return (seed >> 8) / double(1 << 24);
  };
  for (size_t i = 0; i < size_t(w) * h; ++i) {
    for (int c = 0; c < 3; ++c) g.color[i * 4 + c] = float(next() < 0.7 ? next() : 40 * next());
    double x = next() * 2 - 1, y = next() * 2 - 1, z = next();
    double len = std::sqrt(x * x + y * y + z * z) + 1e-9;
    g.normal[i * 4 + 0] = float(std::round((x / len * 0.5 + 0.5) * 255) / 255);
    g.normal[i * 4 + 1] = float(std::round((y / len * 0.5 + 0.5) * 255) / 255);
    g.normal[i * 4 + 2] = float(std::round((z / len * 0.5 + 0.5) * 255) / 255);
    g.depth[i] = float(0.9 + 0.1 * next());
  }
  return g;
}

TEST(EdgesStability, OneByOneAndOddSizesMatchTheReference) {
  const std::string preset = testing::edges_preset(
      R"({"combine": "sum", "sources": {"color": {"weight": 0.5}, "normal": {"weight": 0.25, "mode": "gray", "min_magnitude": 0.5}, "depth": {"weight": 0.5, "min_magnitude": 0.05}}, "line": {"thickness_px": 3}})");
  for (auto [w, h] : {std::pair{1, 1}, std::pair{2, 1}, std::pair{7, 5}, std::pair{33, 17}}) {
    auto r = testing::run_edges_on(preset, noise_gbuffer(w, h, uint32_t(w * 131 + h)), sized_scene(w, h));
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
    EXPECT_EDGES_AGREE(testing::first_pass_agreement(r));
    EXPECT_EDGES_AGREE(testing::final_agreement(r));
    if (w == 1 && h == 1) EXPECT_EQ(r.gpu.first_pass[3], 0.0f) << "a lone pixel has no neighbour to differ from";
    if (w == 33) EXPECT_GT(r.detection.line_pixels, 50);
  }
}

TEST(EdgesStability, HdrColorsKeepEdgesThatAnEightBitBufferWouldLose) {
  const int w = 16, h = 8;
  render::GBuffer g = flat_gbuffer(w, h);
  for (size_t i = 0; i < size_t(w) * h; ++i)
    for (int c = 0; c < 3; ++c) g.color[i * 4 + c] = (i % w) < 8 ? 2.0f : 3.5f;  // both above 1.0
  auto r = testing::run_edges_on(testing::edges_preset(R"({"sources": {"color": {"grayscale": "bt709"}}})"), g,
                                 sized_scene(w, h));
  for (int y = 0; y < h; ++y) {
    EXPECT_EQ(mask_at(r, 7, y), 1.0f);
    EXPECT_EQ(mask_at(r, 8, y), 1.0f);
    EXPECT_EQ(mask_at(r, 3, y), 0.0f);
  }
  EXPECT_EDGES_AGREE(testing::first_pass_agreement(r));
}

double mask_iou(const std::vector<double>& a, const std::vector<double>& b) {
  int both = 0, any = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    both += a[i] > 0 && b[i] > 0;
    any += a[i] > 0 || b[i] > 0;
  }
  return any ? double(both) / any : 1.0;
}

TEST(EdgesStability, DepthLinesHoldAtANearFarRatioOfAMillionWithReversedZ) {
  const std::string preset = testing::edges_preset(R"({"sources": {"depth": {"scale_with_depth": true}}})");
  render::Scene base = render::make_edges_scene(96);
  render::Scene wide = base;
  wide.camera.near_z = 0.01;
  wide.camera.far_z = 1e4;
  wide.camera.reversed_z = true;
  render::Scene wide_standard = wide;
  wide_standard.camera.reversed_z = false;
  auto baseline = testing::run_edges(preset, base);
  auto reversed = testing::run_edges(preset, wide);
  auto standard = testing::run_edges(preset, wide_standard);
  EXPECT_EDGES_AGREE(testing::first_pass_agreement(reversed));
  double iou_reversed = mask_iou(baseline.reference.mask, reversed.reference.mask);
  double iou_gpu = mask_iou(baseline.reference.mask, [&] {
    std::vector<double> m;
    for (size_t i = 0; i < reversed.reference.mask.size(); ++i) m.push_back(reversed.gpu.first_pass[i * 4 + 3]);
    return m;
  }());
  double iou_standard = mask_iou(baseline.reference.mask, standard.reference.mask);
  RecordProperty("iou_reversed_z", std::to_string(iou_reversed));
  RecordProperty("iou_standard_z", std::to_string(iou_standard));
  std::cout << "near/far 1e6: line-mask IoU against near/far 1e3: reversed Z " << iou_reversed << " (GPU " << iou_gpu
            << "), standard Z " << iou_standard << "\n";
  EXPECT_GT(iou_reversed, 0.9) << "reversed-Z depth lines changed with the near/far ratio";
  EXPECT_GT(iou_gpu, 0.9);
  EXPECT_GT(baseline.detection.line_pixels, 150);
}


TEST(EdgesStability, SceneFilesTurnOnReversedZ) {
  render::Scene base = render::make_edges_scene(32), scene;
  std::string error;
  ASSERT_TRUE(render::parse_scene_json(R"({"camera": {"near": 0.5, "far": 50, "reversed_z": true}})", base, &scene,
                                       &error))
      << error;
  EXPECT_TRUE(scene.camera.reversed_z);
  render::Mat4 p = scene.projection();
  // z_view = -near maps to depth 1, z_view = -far to 0.
  auto depth_at = [&](double z) { return (p.at(2, 2) * z + p.at(2, 3)) / -z; };
  EXPECT_NEAR(depth_at(-0.5), 1.0, 1e-12);
  EXPECT_NEAR(depth_at(-50), 0.0, 1e-12);
  EXPECT_FALSE(render::parse_scene_json(R"({"camera": {"reversed_z": 1}})", base, &scene, &error));
  EXPECT_EQ(error, "scene.json:1:27: error: `reversed_z` must be true or false");  // at the value
}

}  // namespace
}  // namespace toonc
