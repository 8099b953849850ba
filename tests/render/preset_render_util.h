// What the preset render tests share (GLSL, HLSL, and the WebGPU render of the WGSL): the scene
// every bundled preset is rendered on, 96 px with a 128-segment sphere (the tessellation at which
// the geometric error of the mesh stays inside the tolerances: docs/rendering.md, the bench
// table), and the GLSL tolerances against the CPU reference.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "compare/render_check.h"
#include "render/scene.h"

namespace toonc::testing {

constexpr int kPresetSceneSize = 96;
constexpr int kPresetSceneTess = 128;

inline render::Scene preset_scene() {
  render::Scene s = render::make_sphere_scene(kPresetSceneSize);
  s.objects[0].tess = kPresetSceneTess;
  return s;
}

// "anime_cel" for "style_presets/anime_cel.json": test names and image names.
inline std::string preset_name(const std::string& path) { return std::filesystem::path(path).stem().string(); }

// A render of a bundled preset against the CPU reference, `what` naming it in messages.
inline void expect_matches_reference(const compare::RenderCheck& c, const std::string& what) {
  EXPECT_TRUE(c.report.pass) << what << ": " << c.report.summary();
  // Beyond the OR of tolerances: the picture as a whole must be close (PSNR) and band edges
  // must sit where the reference puts them (sub-pixel on average).
  EXPECT_GT(c.report.psnr, 30.0) << what << ": " << c.report.summary();
  EXPECT_LT(c.report.edge_mean_px, 0.25) << what << ": " << c.report.summary();
  EXPECT_GE(c.probes.size(), 4u) << what << ": too few probe regions found";
  for (auto& p : c.probes)
    EXPECT_TRUE(p.pass) << what << " probe " << p.probe.name << " at (" << p.probe.x << "," << p.probe.y
                        << "): error " << p.error << " levels";
}

}  // namespace toonc::testing
