#include "render/vecmath.h"

namespace toonc::render {

Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 r;
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a.at(row, k) * b.at(k, col);
      r.at(row, col) = s;
    }
  return r;
}

std::array<double, 4> transform4(const Mat4& m, const std::array<double, 4>& v) {
  std::array<double, 4> r{};
  for (int row = 0; row < 4; ++row)
    for (int k = 0; k < 4; ++k) r[row] += m.at(row, k) * v[k];
  return r;
}

Vec3 transform_point(const Mat4& m, const Vec3& p) {
  auto r = transform4(m, {p.x, p.y, p.z, 1});
  double w = r[3] != 0 ? r[3] : 1;
  return {r[0] / w, r[1] / w, r[2] / w};
}

Vec3 transform_direction(const Mat4& m, const Vec3& d) {
  auto r = transform4(m, {d.x, d.y, d.z, 0});
  return {r[0], r[1], r[2]};
}

Mat4 transpose(const Mat4& a) {
  Mat4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r.at(i, j) = a.at(j, i);
  return r;
}

// Gauss-Jordan with partial pivoting; the matrices here are well-conditioned affine transforms.
Mat4 inverse(const Mat4& a) {
  double t[4][8];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      t[r][c] = a.at(r, c);
      t[r][c + 4] = r == c ? 1 : 0;
    }
  for (int c = 0; c < 4; ++c) {
    int pivot = c;
    for (int r = c + 1; r < 4; ++r)
      if (std::fabs(t[r][c]) > std::fabs(t[pivot][c])) pivot = r;
    for (int k = 0; k < 8; ++k) std::swap(t[c][k], t[pivot][k]);
    double p = t[c][c];
    if (p == 0) return Mat4::identity();  // singular: callers never pass one
    for (int k = 0; k < 8; ++k) t[c][k] /= p;
    for (int r = 0; r < 4; ++r) {
      if (r == c) continue;
      double f = t[r][c];
      for (int k = 0; k < 8; ++k) t[r][k] -= f * t[c][k];
    }
  }
  Mat4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r.at(i, j) = t[i][j + 4];
  return r;
}

Mat4 translation(const Vec3& v) {
  Mat4 r = Mat4::identity();
  r.at(0, 3) = v.x;
  r.at(1, 3) = v.y;
  r.at(2, 3) = v.z;
  return r;
}

Mat4 scaling(const Vec3& s) {
  Mat4 r = Mat4::identity();
  r.at(0, 0) = s.x;
  r.at(1, 1) = s.y;
  r.at(2, 2) = s.z;
  return r;
}

Mat4 rotation_y(double a) {
  Mat4 r = Mat4::identity();
  r.at(0, 0) = std::cos(a);
  r.at(0, 2) = std::sin(a);
  r.at(2, 0) = -std::sin(a);
  r.at(2, 2) = std::cos(a);
  return r;
}

Mat4 look_at(const Vec3& eye, const Vec3& target, const Vec3& up) {
  Vec3 f = normalize(target - eye);
  Vec3 s = normalize(cross(f, up));
  if (length(s) == 0) s = normalize(cross(f, Vec3{0, 0, 1}));  // looking straight along `up`
  Vec3 u = cross(s, f);
  Mat4 r = Mat4::identity();
  r.at(0, 0) = s.x; r.at(0, 1) = s.y; r.at(0, 2) = s.z; r.at(0, 3) = -dot(s, eye);
  r.at(1, 0) = u.x; r.at(1, 1) = u.y; r.at(1, 2) = u.z; r.at(1, 3) = -dot(u, eye);
  r.at(2, 0) = -f.x; r.at(2, 1) = -f.y; r.at(2, 2) = -f.z; r.at(2, 3) = dot(f, eye);
  return r;
}

Mat4 perspective_vulkan(double fov_y, double aspect, double n, double f) {
  double t = 1.0 / std::tan(fov_y / 2);
  Mat4 r;
  r.at(0, 0) = t / aspect;
  r.at(1, 1) = -t;             // Vulkan clip y is down
  r.at(2, 2) = f / (n - f);    // z_view = -n -> 0, z_view = -f -> 1
  r.at(2, 3) = n * f / (n - f);
  r.at(3, 2) = -1;
  return r;
}

}  // namespace toonc::render
