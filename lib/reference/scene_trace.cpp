#include "reference/scene_trace.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace toonc::reference {

using render::Mat4;
using render::MeshKind;
using render::Vec3;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

bool TracedScene::build(const render::Scene& scene, std::string* error) {
  objects_.clear();
  Mat4 view = scene.view();
  extent_ = 1e-3;
  for (const render::SceneObject& o : scene.objects) {
    if (o.mesh == MeshKind::Torus) {
      *error = "the CPU reference has no exact torus (spheres, cubes and planes only)";
      return false;
    }
    Object t;
    t.kind = o.mesh;
    t.scale = o.scale;
    t.to_view = view * render::translation(o.translate) * render::rotation_y(o.rotate_y_degrees * kPi / 180) *
                render::scaling({o.scale, o.scale, o.scale});
    t.to_object = render::inverse(t.to_view);
    t.center = render::transform_point(view, o.translate);
    extent_ = std::max(extent_, render::mesh_size(o.mesh).bound * o.scale);
    objects_.push_back(t);
  }
  return true;
}

bool TracedScene::lone_sphere(Vec3* center, double* radius) const {
  if (objects_.size() != 1 || (objects_[0].kind != MeshKind::UvSphere && objects_[0].kind != MeshKind::IcoSphere))
    return false;
  *center = objects_[0].center;
  *radius = objects_[0].scale * render::mesh_size(objects_[0].kind).size;
  return true;
}

void TracedScene::view_depth_range(size_t i, double grow, double* nearest, double* farthest) const {
  const Object& o = objects_[i];
  const double size = render::mesh_size(o.kind).size * grow;
  if (o.kind != MeshKind::Cube && o.kind != MeshKind::Plane) {
    *nearest = -o.center.z - size * o.scale;
    *farthest = -o.center.z + size * o.scale;
    return;
  }
  // Convex: the extremes are at corners.
  *nearest = std::numeric_limits<double>::infinity();
  *farthest = -*nearest;
  for (int k = 0; k < 8; ++k) {
    Vec3 corner{k & 1 ? size : -size, o.kind == MeshKind::Plane ? 0.0 : (k & 2 ? size : -size), k & 4 ? size : -size};
    double depth = -render::transform_point(o.to_view, corner).z;
    *nearest = std::min(*nearest, depth);
    *farthest = std::max(*farthest, depth);
  }
}

std::optional<SurfaceHit> TracedScene::hit(const Object& o, const Vec3& origin, const Vec3& dir, bool facing,
                                           double t_min) const {
  // In object space the shapes are at the origin with their mesh sizes; t is the same there.
  Vec3 ro = render::transform_point(o.to_object, origin), rd = render::transform_direction(o.to_object, dir);
  const double size = render::mesh_size(o.kind).size;
  double t = 0;
  Vec3 n;
  switch (o.kind) {
    case MeshKind::UvSphere:
    case MeshKind::IcoSphere: {
      double a = dot(rd, rd), b = dot(ro, rd), c = dot(ro, ro) - size * size;
      double disc = b * b - a * c;
      if (disc < 0) return std::nullopt;
      // The entry root is the face turned toward the ray, the exit root the one turned away.
      t = (facing ? -b - std::sqrt(disc) : -b + std::sqrt(disc)) / a;
      n = ro + rd * t;
      break;
    }
    case MeshKind::Cube: {
      double t_in = -std::numeric_limits<double>::infinity(), t_out = std::numeric_limits<double>::infinity();
      Vec3 n_in, n_out;
      const double ro_a[3] = {ro.x, ro.y, ro.z}, rd_a[3] = {rd.x, rd.y, rd.z};
      for (int axis = 0; axis < 3; ++axis) {
        Vec3 unit{axis == 0 ? 1.0 : 0.0, axis == 1 ? 1.0 : 0.0, axis == 2 ? 1.0 : 0.0};
        if (rd_a[axis] == 0) {
          if (std::fabs(ro_a[axis]) > size) return std::nullopt;
          continue;
        }
        double t0 = (-size - ro_a[axis]) / rd_a[axis], t1 = (size - ro_a[axis]) / rd_a[axis];
        // Entering through the face whose normal opposes the ray.
        Vec3 face0 = unit * (rd_a[axis] > 0 ? -1.0 : 1.0);
        if (t0 > t1) std::swap(t0, t1);
        if (t0 > t_in) t_in = t0, n_in = face0;
        if (t1 < t_out) t_out = t1, n_out = -face0;
      }
      if (t_in > t_out) return std::nullopt;
      t = facing ? t_in : t_out;
      n = facing ? n_in : n_out;
      break;
    }
    case MeshKind::Plane: {
      // y = 0, |x|, |z| <= size, front face +Y.
      if (rd.y == 0 || (rd.y < 0) != facing) return std::nullopt;
      t = -ro.y / rd.y;
      Vec3 q = ro + rd * t;
      if (std::fabs(q.x) > size || std::fabs(q.z) > size) return std::nullopt;
      n = {0, 1, 0};
      break;
    }
    case MeshKind::Torus: return std::nullopt;
  }
  if (!(t > t_min)) return std::nullopt;
  SurfaceHit h;
  h.t = t;
  h.p = origin + dir * t;
  // Uniform scale: the object-to-view matrix keeps normals' directions.
  h.n = render::normalize(render::transform_direction(o.to_view, n));
  return h;
}

std::optional<SurfaceHit> TracedScene::nearest(const Vec3& origin, const Vec3& dir, bool facing, double t_min,
                                               double t_max) const {
  std::optional<SurfaceHit> best;
  for (size_t i = 0; i < objects_.size(); ++i) {
    auto h = hit(objects_[i], origin, dir, facing, t_min);
    if (h && h->t < t_max && (!best || h->t < best->t)) {
      best = h;
      best->object = i;
    }
  }
  return best;
}

std::optional<SurfaceHit> TracedScene::trace(const Vec3& origin, const Vec3& dir, double t_min) const {
  return nearest(origin, dir, true, t_min, std::numeric_limits<double>::infinity());
}

double TracedScene::received_shadow(const Vec3& p, const Vec3& n, const Vec3& toward, double distance) const {
  // Start just off the surface so that the point's own face does not count.
  const double offset = extent_ * 1e-6;
  Vec3 origin = p + n * offset;
  return nearest(origin, toward, false, offset, distance) ? 0.0 : 1.0;
}

}  // namespace toonc::reference
