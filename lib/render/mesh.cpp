#include "render/mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <tuple>

namespace toonc::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The spherical layout (the uv sphere's): u = longitude / 2 pi, counter-clockwise from +X seen
// from +Y, v = colatitude / pi from +Y; the tangent points along +u.
void spherical_uv(double x, double y, double z, float uv[2], float tangent[4]) {
  double l = std::sqrt(x * x + y * y + z * z);
  double phi = std::atan2(-z, x);
  if (phi < 0) phi += 2 * kPi;
  uv[0] = float(phi / (2 * kPi));
  uv[1] = float(std::acos(std::clamp(l > 0 ? y / l : 1.0, -1.0, 1.0)) / kPi);
  tangent[0] = float(-std::sin(phi)), tangent[1] = 0, tangent[2] = float(-std::cos(phi)), tangent[3] = 1;
}

void push_vertex(Mesh& m, double px, double py, double pz, double nx, double ny, double nz) {
  double l = std::sqrt(nx * nx + ny * ny + nz * nz);
  if (l > 0) { nx /= l; ny /= l; nz /= l; }
  Vertex v{{float(px), float(py), float(pz)}, {float(nx), float(ny), float(nz)}};
  std::copy(v.normal, v.normal + 3, v.smooth_normal);
  spherical_uv(px, py, pz, v.uv, v.tangent);
  v.color[0] = float(nx * 0.5 + 0.5), v.color[1] = float(ny * 0.5 + 0.5), v.color[2] = float(nz * 0.5 + 0.5);
  m.vertices.push_back(v);
}

// Sets the last vertex's uv and tangent (w = the bitangent's sign).
void set_uv(Mesh& m, double u, double v, double tx, double ty, double tz, double w) {
  Vertex& vert = m.vertices.back();
  double l = std::sqrt(tx * tx + ty * ty + tz * tz);
  if (l > 0) { tx /= l; ty /= l; tz /= l; }
  vert.uv[0] = float(u), vert.uv[1] = float(v);
  vert.tangent[0] = float(tx), vert.tangent[1] = float(ty), vert.tangent[2] = float(tz), vert.tangent[3] = float(w);
}

// The attributes every generator derives the same way, once its positions, normals and UVs stand.
Mesh finished(Mesh m) {
  m.has_uvs = true;
  m.has_colors = true;  // painted as the object-space normal * 0.5 + 0.5 (docs/rendering.md)
  compute_smooth_normals(m);  // the tangents are each generator's own, exact (set_uv)
  return m;
}

using D3 = std::array<double, 3>;
D3 sub(const float* a, const float* b) { return {double(a[0]) - b[0], double(a[1]) - b[1], double(a[2]) - b[2]}; }
double dot3(const D3& a, const D3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
D3 cross3(const D3& a, const D3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
D3 unit_or(const D3& v, const D3& fallback) {
  double l = std::sqrt(dot3(v, v));
  return l > 1e-20 ? D3{v[0] / l, v[1] / l, v[2] / l} : fallback;
}

// Adds the two triangles of quad (a, b, c, d), given counter-clockwise seen from outside.
void push_quad(Mesh& m, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
  m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
}

}  // namespace

bool parse_mesh_kind(const std::string& t, MeshKind* kind) {
  static const std::pair<const char*, MeshKind> names[] = {
      {"uvsphere", MeshKind::UvSphere}, {"icosphere", MeshKind::IcoSphere},
      {"torus", MeshKind::Torus},       {"cube", MeshKind::Cube},
      {"plane", MeshKind::Plane}};
  for (auto& [name, k] : names)
    if (t == name) { *kind = k; return true; }
  return false;
}

const char* mesh_kind_name(MeshKind kind) {
  switch (kind) {
    case MeshKind::UvSphere: return "uvsphere";
    case MeshKind::IcoSphere: return "icosphere";
    case MeshKind::Torus: return "torus";
    case MeshKind::Cube: return "cube";
    case MeshKind::Plane: return "plane";
  }
  return "?";
}

TessRange tess_range(MeshKind kind) {
  switch (kind) {
    case MeshKind::UvSphere: return {3, 4096};  // rings = tess / 2, at least 2
    case MeshKind::IcoSphere: return {0, 7};    // 20 * 4^7 = 327680 triangles
    case MeshKind::Torus: return {3, 4096};     // tube sides = tess / 2, at least 3
    case MeshKind::Cube: return {1, 256};       // 6 * 256^2 quads
    case MeshKind::Plane: return {1, 1024};
  }
  return {};
}

MeshSize mesh_size(MeshKind kind) {
  switch (kind) {
    case MeshKind::UvSphere:
    case MeshKind::IcoSphere: return {1.0, 0.0, 1.0};
    case MeshKind::Torus: return {0.7, 0.3, 1.0};
    case MeshKind::Cube: return {0.7, 0.0, 0.7 * std::sqrt(3.0)};
    case MeshKind::Plane: return {1.0, 0.0, std::sqrt(2.0)};
  }
  return {};
}

Mesh make_mesh(MeshKind kind, int tess) {
  TessRange range = tess_range(kind);
  tess = std::clamp(tess, range.min, range.max);
  const MeshSize size = mesh_size(kind);
  switch (kind) {
    case MeshKind::UvSphere: return make_uv_sphere(size.size, tess, std::max(tess / 2, 2));
    case MeshKind::IcoSphere: return make_icosphere(size.size, tess);
    case MeshKind::Torus: return make_torus(size.size, tess, size.minor, std::max(tess / 2, 3));
    case MeshKind::Cube: return make_cube(size.size, tess);
    case MeshKind::Plane: return make_plane(size.size, tess);
  }
  return {};
}

// Poles are rows of coincident vertices (one per segment) so texture-free UV layout stays
// simple; the degenerate triangles there have zero area and are never rasterized.
Mesh make_uv_sphere(double radius, int segments, int rings) {
  Mesh m;
  m.name = "uvsphere";
  for (int r = 0; r <= rings; ++r) {
    double theta = kPi * r / rings;  // 0 at +Y
    for (int s = 0; s <= segments; ++s) {
      double phi = 2 * kPi * s / segments;
      double nx = std::sin(theta) * std::cos(phi), ny = std::cos(theta), nz = -std::sin(theta) * std::sin(phi);
      push_vertex(m, radius * nx, radius * ny, radius * nz, nx, ny, nz);
      // Exact at the seam (u = 1 beside u = 0) and per segment at the poles.
      set_uv(m, double(s) / segments, double(r) / rings, -std::sin(phi), 0, -std::cos(phi), 1);
    }
  }
  uint32_t row = segments + 1;
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      uint32_t a = r * row + s, b = (r + 1) * row + s, c = (r + 1) * row + s + 1, d = r * row + s + 1;
      push_quad(m, a, b, c, d);
    }
  return finished(std::move(m));
}

Mesh make_icosphere(double radius, int subdivisions) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<std::array<double, 3>> p = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                          {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                          {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<uint32_t, 3>> f = {
      {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  auto project = [](std::array<double, 3> v) {
    double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return std::array<double, 3>{v[0] / l, v[1] / l, v[2] / l};
  };
  for (auto& v : p) v = project(v);
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoint;
    auto mid = [&](uint32_t a, uint32_t b) {
      auto key = std::minmax(a, b);
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      p.push_back(project({(p[a][0] + p[b][0]) / 2, (p[a][1] + p[b][1]) / 2, (p[a][2] + p[b][2]) / 2}));
      uint32_t id = static_cast<uint32_t>(p.size() - 1);
      midpoint[key] = id;
      return id;
    };
    std::vector<std::array<uint32_t, 3>> next;
    for (auto& tri : f) {
      uint32_t ab = mid(tri[0], tri[1]), bc = mid(tri[1], tri[2]), ca = mid(tri[2], tri[0]);
      next.push_back({tri[0], ab, ca});
      next.push_back({tri[1], bc, ab});
      next.push_back({tri[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    f = std::move(next);
  }
  Mesh m;
  m.name = "icosphere";
  // The uv sphere's spherical layout (push_vertex); the shared vertices give a seam where u wraps
  // (texture-free renders do not see it; a textured icosphere would need split seam vertices).
  for (auto& v : p) push_vertex(m, radius * v[0], radius * v[1], radius * v[2], v[0], v[1], v[2]);
  for (auto& tri : f) m.indices.insert(m.indices.end(), {tri[0], tri[1], tri[2]});
  return finished(std::move(m));
}

Mesh make_torus(double R, int segments, double r, int sides) {
  Mesh m;
  m.name = "torus";
  for (int i = 0; i <= segments; ++i) {
    double u = 2 * kPi * i / segments;
    for (int j = 0; j <= sides; ++j) {
      double v = 2 * kPi * j / sides;
      double nx = std::cos(v) * std::cos(u), ny = std::sin(v), nz = -std::cos(v) * std::sin(u);
      double cx = R * std::cos(u), cz = -R * std::sin(u);
      push_vertex(m, cx + r * nx, r * ny, cz + r * nz, nx, ny, nz);
      // u around the ring, v around the tube; the tube's +v is image down, so w = -1.
      set_uv(m, double(i) / segments, double(j) / sides, -std::sin(u), 0, -std::cos(u), -1);
    }
  }
  uint32_t row = sides + 1;
  for (int i = 0; i < segments; ++i)
    for (int j = 0; j < sides; ++j) {
      uint32_t a = i * row + j, b = (i + 1) * row + j, c = (i + 1) * row + j + 1, d = i * row + j + 1;
      push_quad(m, a, b, c, d);
    }
  return finished(std::move(m));
}

// One face: a grid of (n+1)^2 vertices spanning origin + s*u + t*v for s, t in [-1, 1], with
// u x v pointing along the outward normal so the quads come out counter-clockwise.
static void push_grid(Mesh& m, const double origin[3], const double u[3], const double v[3], int n) {
  double nrm[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  uint32_t base = static_cast<uint32_t>(m.vertices.size());
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      double s = -1 + 2.0 * i / n, t = -1 + 2.0 * j / n;
      push_vertex(m, origin[0] + s * u[0] + t * v[0], origin[1] + s * u[1] + t * v[1],
                  origin[2] + s * u[2] + t * v[2], nrm[0], nrm[1], nrm[2]);
      // One image per face: +u to the right, +v (the face's up) to the image's top.
      set_uv(m, (s + 1) / 2, (1 - t) / 2, u[0], u[1], u[2], 1);
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      uint32_t a = base + j * (n + 1) + i;
      push_quad(m, a, a + 1, a + n + 2, a + n + 1);
    }
}

Mesh make_cube(double h, int n) {
  Mesh m;
  m.name = "cube";
  n = std::max(n, 1);
  struct Face { double o[3], u[3], v[3]; };
  const Face faces[] = {
      {{h, 0, 0}, {0, 0, -h}, {0, h, 0}},  {{-h, 0, 0}, {0, 0, h}, {0, h, 0}},
      {{0, h, 0}, {h, 0, 0}, {0, 0, -h}},  {{0, -h, 0}, {h, 0, 0}, {0, 0, h}},
      {{0, 0, h}, {h, 0, 0}, {0, h, 0}},   {{0, 0, -h}, {-h, 0, 0}, {0, h, 0}}};
  for (auto& f : faces) push_grid(m, f.o, f.u, f.v, n);
  return finished(std::move(m));
}

Mesh make_plane(double h, int n) {
  Mesh m;
  m.name = "plane";
  const double o[3] = {0, 0, 0}, u[3] = {h, 0, 0}, v[3] = {0, 0, -h};
  push_grid(m, o, u, v, std::max(n, 1));
  return finished(std::move(m));
}

Mesh smooth_normals_for_hull(const Mesh& mesh) {
  Mesh out = mesh;
  for (Vertex& v : out.vertices) std::copy(v.smooth_normal, v.smooth_normal + 3, v.normal);
  return out;
}

// Each distinct normal at a position counts once (a cube corner: its three face normals), so a
// position shared by many vertices with the same normal is not pulled toward it.
void compute_smooth_normals(Mesh& mesh) {
  std::map<std::tuple<float, float, float>, std::map<std::tuple<float, float, float>, bool>> normals;
  for (const Vertex& v : mesh.vertices)
    normals[{v.position[0], v.position[1], v.position[2]}][{v.normal[0], v.normal[1], v.normal[2]}] = true;
  std::map<std::tuple<float, float, float>, D3> sums;
  for (const auto& [position, set] : normals) {
    D3 sum{0, 0, 0};
    for (const auto& [n, unused] : set) {
      sum[0] += std::get<0>(n);
      sum[1] += std::get<1>(n);
      sum[2] += std::get<2>(n);
    }
    sums[position] = sum;
  }
  for (Vertex& v : mesh.vertices) {
    D3 n = unit_or(sums[{v.position[0], v.position[1], v.position[2]}], {v.normal[0], v.normal[1], v.normal[2]});
    for (int k = 0; k < 3; ++k) v.smooth_normal[k] = float(n[k]);
  }
}

void compute_tangents(Mesh& mesh) {
  std::vector<D3> t(mesh.vertices.size(), D3{0, 0, 0}), b(mesh.vertices.size(), D3{0, 0, 0});
  for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const uint32_t id[3] = {mesh.indices[i], mesh.indices[i + 1], mesh.indices[i + 2]};
    const Vertex &v0 = mesh.vertices[id[0]], &v1 = mesh.vertices[id[1]], &v2 = mesh.vertices[id[2]];
    D3 e1 = sub(v1.position, v0.position), e2 = sub(v2.position, v0.position);
    double du1 = double(v1.uv[0]) - v0.uv[0], dv1 = double(v1.uv[1]) - v0.uv[1];
    double du2 = double(v2.uv[0]) - v0.uv[0], dv2 = double(v2.uv[1]) - v0.uv[1];
    double det = du1 * dv2 - du2 * dv1;
    if (std::fabs(det) < 1e-20) continue;  // no UV area: this triangle says nothing
    double r = 1 / det;
    D3 ft{(e1[0] * dv2 - e2[0] * dv1) * r, (e1[1] * dv2 - e2[1] * dv1) * r, (e1[2] * dv2 - e2[2] * dv1) * r};
    D3 fb{(e2[0] * du1 - e1[0] * du2) * r, (e2[1] * du1 - e1[1] * du2) * r, (e2[2] * du1 - e1[2] * du2) * r};
    for (uint32_t k : id)
      for (int c = 0; c < 3; ++c) t[k][c] += ft[c], b[k][c] += fb[c];
  }
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    Vertex& v = mesh.vertices[i];
    D3 n{v.normal[0], v.normal[1], v.normal[2]};
    // Any unit vector perpendicular to n when the UVs give no direction.
    D3 any = unit_or(cross3(n, std::fabs(n[0]) < 0.9 ? D3{1, 0, 0} : D3{0, 1, 0}), {1, 0, 0});
    double tn = dot3(t[i], n);
    D3 tangent = unit_or({t[i][0] - n[0] * tn, t[i][1] - n[1] * tn, t[i][2] - n[2] * tn}, any);
    double w = dot3(cross3(n, tangent), b[i]) < 0 ? -1 : 1;
    for (int c = 0; c < 3; ++c) v.tangent[c] = float(tangent[c]);
    v.tangent[3] = float(w);
  }
}

}  // namespace toonc::render
