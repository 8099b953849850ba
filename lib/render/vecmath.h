// Small double-precision vector and matrix helpers for the renderer's scene setup (camera,
// lights, model transforms). Matrices are column-major like GLSL and std140: m[c][r].
// Not used for shading: the GPU shades, and the CPU reference has its own shading code.
#pragma once

#include <array>
#include <cmath>

namespace toonc::render {

struct Vec3 {
  double x = 0, y = 0, z = 0;
  Vec3 operator+(const Vec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  Vec3 operator-(const Vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  Vec3 operator*(double s) const { return {x * s, y * s, z * s}; }
  Vec3 operator-() const { return {-x, -y, -z}; }
};

inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double length(const Vec3& v) { return std::sqrt(dot(v, v)); }
inline Vec3 normalize(const Vec3& v) {
  double l = length(v);
  return l > 0 ? v * (1.0 / l) : Vec3{};
}

struct Mat4 {
  std::array<std::array<double, 4>, 4> m{};  // m[column][row]
  static Mat4 identity() {
    Mat4 r;
    for (int i = 0; i < 4; ++i) r.m[i][i] = 1;
    return r;
  }
  double& at(int row, int col) { return m[col][row]; }
  double at(int row, int col) const { return m[col][row]; }
};

Mat4 operator*(const Mat4& a, const Mat4& b);
Vec3 transform_point(const Mat4& m, const Vec3& p);     // w = 1, divides by w
Vec3 transform_direction(const Mat4& m, const Vec3& d);  // w = 0, upper 3x3
std::array<double, 4> transform4(const Mat4& m, const std::array<double, 4>& v);
Mat4 inverse(const Mat4& m);
Mat4 transpose(const Mat4& m);
Mat4 translation(const Vec3& t);
Mat4 scaling(const Vec3& s);
Mat4 rotation_y(double radians);

// Right-handed view matrix looking from `eye` at `target` (view space looks down -Z, +Y up).
Mat4 look_at(const Vec3& eye, const Vec3& target, const Vec3& up);
// Vulkan perspective: clip y points down (so the image is upright in a y-down framebuffer),
// depth in [0, 1] with 0 at `near_z`.
Mat4 perspective_vulkan(double fov_y_radians, double aspect, double near_z, double far_z);

}  // namespace toonc::render
