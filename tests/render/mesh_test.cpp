// Procedural meshes: unit normals, outward counter-clockwise winding, tessellation counts.
#include <gtest/gtest.h>

#include <cmath>

#include "render/mesh.h"
#include "render/scene.h"

namespace toonc::render {
namespace {

// For a closed convex mesh around the origin, every face's CCW normal points away from it.
void expect_outward_ccw(const Mesh& m, double min_dot) {
  for (size_t i = 0; i < m.indices.size(); i += 3) {
    const float* a = m.vertices[m.indices[i]].position;
    const float* b = m.vertices[m.indices[i + 1]].position;
    const float* c = m.vertices[m.indices[i + 2]].position;
    Vec3 ab{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, ac{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    Vec3 n = cross(ab, ac);
    if (length(n) < 1e-9) continue;  // degenerate pole triangles of the UV sphere
    Vec3 centroid{(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0, (a[2] + b[2] + c[2]) / 3.0};
    ASSERT_GT(dot(normalize(n), normalize(centroid)), min_dot) << m.name << " triangle " << i / 3;
  }
  for (auto& v : m.vertices) {
    double l = std::sqrt(v.normal[0] * v.normal[0] + v.normal[1] * v.normal[1] + v.normal[2] * v.normal[2]);
    ASSERT_NEAR(l, 1.0, 1e-5) << m.name;
  }
}

TEST(Mesh, SpheresAndCubeWindOutward) {
  expect_outward_ccw(make_mesh(MeshKind::UvSphere, 24), 0.5);
  expect_outward_ccw(make_mesh(MeshKind::IcoSphere, 2), 0.5);
  expect_outward_ccw(make_mesh(MeshKind::Cube, 3), 0.1);
}

TEST(Mesh, TessellationSetsTheCounts) {
  EXPECT_EQ(make_mesh(MeshKind::UvSphere, 16).indices.size(), size_t(16 * 8 * 6));
  EXPECT_EQ(make_mesh(MeshKind::IcoSphere, 0).indices.size(), size_t(20 * 3));
  EXPECT_EQ(make_mesh(MeshKind::IcoSphere, 2).indices.size(), size_t(20 * 16 * 3));
  EXPECT_EQ(make_mesh(MeshKind::Cube, 2).indices.size(), size_t(6 * 4 * 6));
  EXPECT_EQ(make_mesh(MeshKind::Plane, 4).indices.size(), size_t(16 * 6));
  EXPECT_EQ(make_mesh(MeshKind::Torus, 12).vertices.size(), size_t(13 * 7));
}

TEST(Mesh, CubeHasHardNormalsAndTheHullVariantSmoothsThem) {
  Mesh cube = make_cube(0.7, 1);
  EXPECT_EQ(cube.vertices.size(), 24u);  // 4 per face: corners are split
  Mesh hull = smooth_normals_for_hull(cube);
  // a corner's smoothed normal points along the diagonal
  const Vertex& v = hull.vertices[0];
  double expected = 1 / std::sqrt(3.0);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(std::fabs(v.normal[k]), expected, 1e-5);
}

TEST(Mesh, TorusNormalsPointAwayFromTheTubeCenter) {
  Mesh t = make_torus(0.7, 16, 0.3, 8);
  for (auto& v : t.vertices) {
    double ring = std::hypot(v.position[0], v.position[2]);
    Vec3 center{v.position[0] * 0.7 / ring, 0, v.position[2] * 0.7 / ring};
    Vec3 off{v.position[0] - center.x, v.position[1], v.position[2] - center.z};
    EXPECT_GT(dot(normalize(off), Vec3{v.normal[0], v.normal[1], v.normal[2]}), 0.999);
  }
}

TEST(Scene, JsonOverridesDefaults) {
  Scene s;
  std::string error;
  ASSERT_TRUE(parse_scene_json(R"({"size": 32, "camera": {"eye": [0, 1, 5], "fov_y": 30},
      "lights": [{"type": "directional", "direction": [0, 1, 0], "color": [2, 2, 2]},
                 {"type": "point", "position": [1, 1, 1], "color": [1, 0, 0], "range": 3}],
      "objects": [{"mesh": "torus", "tess": 24}]})",
                               make_sphere_scene(64), &s, &error))
      << error;
  EXPECT_EQ(s.width, 32);
  EXPECT_EQ(s.camera.eye.z, 5);
  EXPECT_EQ(s.camera.fov_y_degrees, 30);
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_FALSE(s.lights[1].directional);
  EXPECT_EQ(s.lights[1].range, 3);
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].mesh, MeshKind::Torus);
  EXPECT_FALSE(parse_scene_json(R"({"objects": [{"mesh": "teapot"}]})", make_sphere_scene(8), &s, &error));
  EXPECT_EQ(error, "scene.json:1:23: error: unknown mesh `teapot`");  // at the value
  EXPECT_FALSE(parse_scene_json("[1]", make_sphere_scene(8), &s, &error));
}

TEST(VecMath, ProjectionMapsNearAndFarAndFlipsY) {
  Mat4 p = perspective_vulkan(1.0, 1.0, 0.5, 10);
  auto n = transform4(p, {0, 0, -0.5, 1});
  auto f = transform4(p, {0, 0, -10, 1});
  EXPECT_NEAR(n[2] / n[3], 0.0, 1e-12);
  EXPECT_NEAR(f[2] / f[3], 1.0, 1e-12);
  auto up = transform4(p, {0, 1, -2, 1});
  EXPECT_LT(up[1] / up[3], 0.0);  // view-space up is toward the top row (clip y down)
  Mat4 v = look_at({1, 2, 3}, {0, 0, 0}, {0, 1, 0});
  Mat4 i = inverse(v) * v;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(i.at(r, c), r == c ? 1 : 0, 1e-12);
}

}  // namespace
}  // namespace toonc::render
