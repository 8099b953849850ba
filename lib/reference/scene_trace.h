// The scene's objects as exact shapes for the CPU reference's rays (docs/rendering.md, "The CPU
// reference"): spheres (uvsphere, icosphere), cubes and planes, placed by each object's
// translate, rotate_y and uniform scale, in view space. It shares no code with the renderer's
// meshes beyond their sizes (render::mesh_size).
//
// Faces are one-sided like the GPU's, which culls back faces in every pass:
// - a camera ray sees a face turned toward it (the nearest such hit);
// - a shadow ray is blocked by a face turned toward the light, because those are the faces the
//   shadow pass stores (render/shadow_pass.h). So a point on a sphere's dark side is shadowed
//   by the sphere's own lit front, and an open plane casts only onto what lies behind its front.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "render/scene.h"

namespace toonc::reference {

struct SurfaceHit {
  double t = 0;      // along the ray (in units of its direction's length)
  render::Vec3 p;    // view space
  render::Vec3 n;    // unit normal, view space
  size_t object = 0;
};

class TracedScene {
 public:
  // False with *error set for a mesh it has no exact shape for (the torus).
  bool build(const render::Scene& scene, std::string* error);

  // The nearest face turned toward the ray, with t > t_min.
  std::optional<SurfaceHit> trace(const render::Vec3& origin, const render::Vec3& dir, double t_min = 0) const;
  // 1 when nothing lies between view-space point p (normal n) and light 0, else 0. `toward` is
  // the unit vector toward the light; `distance` how far it is (infinity: directional).
  double received_shadow(const render::Vec3& p, const render::Vec3& n, const render::Vec3& toward,
                         double distance) const;

  size_t size() const { return objects_.size(); }
  // The nearest and farthest view depth (-z) of object i, grown by `grow` about its center
  // (a sphere's model outline hull is the sphere scaled by 1 + width).
  void view_depth_range(size_t i, double grow, double* nearest, double* farthest) const;
  // The lone sphere's center and radius (view space), when the scene is one sphere.
  bool lone_sphere(render::Vec3* center, double* radius) const;

 private:
  struct Object {
    render::MeshKind kind;
    render::Mat4 to_object;  // view -> object space (unscaled shape sizes)
    render::Mat4 to_view;    // object -> view
    render::Vec3 center;     // view space
    double scale = 1;
  };
  // Hits of one object along a ray: the face turned toward the ray (`facing`) or away from it.
  std::optional<SurfaceHit> hit(const Object& o, const render::Vec3& origin, const render::Vec3& dir, bool facing,
                                double t_min) const;
  std::optional<SurfaceHit> nearest(const render::Vec3& origin, const render::Vec3& dir, bool facing, double t_min,
                                    double t_max) const;
  std::vector<Object> objects_;
  double extent_ = 1;  // the scene's size, for the shadow ray's start offset
};

}  // namespace toonc::reference
