#include "reference/edge_reference.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "plan/plan_edges.h"

namespace toonc {
namespace {

struct Vec3d {
  double x = 0, y = 0, z = 0;
};

// A 3x3 (Sobel) or 2x2 (Roberts) neighbourhood of one scalar, clamped at the borders.
using Window = std::array<std::array<double, 3>, 3>;  // [dy + 1][dx + 1]

struct Context {
  const EdgeStyle& style;
  const render::GBuffer& g;
  double p22, p32, p00, p11, p20, p21;
  double eps;
  int spacing;  // the detector's taps are this many samples apart (EdgeStyle::supersampling)
};

int clamp_coord(int v, int n) { return std::clamp(v, 0, n - 1); }

size_t index(const Context& c, int x, int y) {
  return size_t(clamp_coord(y, c.g.height)) * c.g.width + clamp_coord(x, c.g.width);
}

double gray(EdgeGray method, double r, double g, double b) {
  switch (method) {
    case EdgeGray::Lightness: return (std::max({r, g, b}) + std::min({r, g, b})) / 2;
    case EdgeGray::Average: return (r + g + b) / 3;
    case EdgeGray::Bt601: return 0.299 * r + 0.587 * g + 0.114 * b;
    case EdgeGray::Bt709: return 0.2126 * r + 0.7152 * g + 0.0722 * b;
  }
  return 0;
}

Vec3d normal_at(const Context& c, int x, int y) {
  size_t i = index(c, x, y) * 4;
  Vec3d n{c.g.normal[i] * 2.0 - 1, c.g.normal[i + 1] * 2.0 - 1, c.g.normal[i + 2] * 2.0 - 1};
  double len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
  return {n.x / len, n.y / len, n.z / len};
}

double distance_at(const Context& c, int x, int y) {
  double d = c.g.depth[index(c, x, y)];
  return c.p32 / (d + c.p22);
}

// The 3x3 taps around (x, y), `spacing` samples apart (one picture pixel of a supersampled frame).
template <typename F>
Window window(const Context& c, int x, int y, F value) {
  Window w;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) w[dy + 1][dx + 1] = value(x + dx * c.spacing, y + dy * c.spacing);
  return w;
}

// (horizontal, vertical) kernel response: Sobel x = right - left column, y = bottom - top row
// (weights 1 2 1); Roberts (c - br, r - b) over this pixel and its right/lower neighbours.
std::array<double, 2> response(EdgeKernel k, const Window& w) {
  if (k == EdgeKernel::Roberts) return {w[1][1] - w[2][2], w[1][2] - w[2][1]};
  double h = (w[0][2] + 2 * w[1][2] + w[2][2]) - (w[0][0] + 2 * w[1][0] + w[2][0]);
  double v = (w[2][0] + 2 * w[2][1] + w[2][2]) - (w[0][0] + 2 * w[0][1] + w[0][2]);
  return {h, v};
}

bool near(double a, double threshold, double eps) { return std::abs(a - threshold) <= eps * std::max(1.0, std::abs(threshold)); }

// Tolerance per axis, then the magnitude; flags an axis or magnitude near its threshold.
double magnitude(std::array<double, 2> r, double tolerance, double eps, bool* ambiguous) {
  double sum = 0;
  for (double a : r) {
    if (tolerance > 0 && near(std::abs(a), tolerance, eps)) *ambiguous = true;
    if (std::abs(a) >= tolerance) sum += a * a;
  }
  return std::sqrt(sum);
}

double line(double m, const EdgeSource& s, double eps, bool* ambiguous) {
  if (near(m, s.min_magnitude, eps)) *ambiguous = true;
  return m >= s.min_magnitude ? s.weight : 0.0;
}

double color_line(const Context& c, int x, int y, bool* amb) {
  const EdgeColorSource& s = c.style.color;
  Window w = window(c, x, y, [&](int qx, int qy) {
    size_t i = index(c, qx, qy) * 4;
    return gray(s.grayscale, c.g.color[i], c.g.color[i + 1], c.g.color[i + 2]);
  });
  return line(magnitude(response(c.style.kernel, w), s.tolerance, c.eps, amb), s, c.eps, amb);
}

double normal_line(const Context& c, int x, int y, bool* amb) {
  const EdgeNormalSource& s = c.style.normal;
  double m = 0;
  if (s.mode == EdgeNormalMode::Gray) {
    Window w = window(c, x, y, [&](int qx, int qy) {
      Vec3d n = normal_at(c, qx, qy);
      return (n.x + n.y + n.z) / 3;
    });
    m = magnitude(response(c.style.kernel, w), s.tolerance, c.eps, amb);
  } else {
    for (int axis = 0; axis < 3; ++axis) {
      Window w = window(c, x, y, [&](int qx, int qy) {
        Vec3d n = normal_at(c, qx, qy);
        return axis == 0 ? n.x : axis == 1 ? n.y : n.z;
      });
      m += magnitude(response(c.style.kernel, w), s.tolerance, c.eps, amb);
    }
  }
  return line(m, s, c.eps, amb);
}

double depth_line(const Context& c, int x, int y, bool* amb) {
  const EdgeDepthSource& s = c.style.depth;
  Window w = window(c, x, y, [&](int qx, int qy) { return distance_at(c, qx, qy); });
  std::array<double, 2> r = response(c.style.kernel, w);
  if (s.scale_with_depth)
    for (double& a : r) a /= distance_at(c, x, y);
  double m = magnitude(r, s.tolerance, c.eps, amb);
  if (c.style.grazing_mask) {
    // N.V with V toward the camera along the pixel's view ray.
    double ndc_x = (x + 0.5) / c.g.width * 2 - 1, ndc_y = (y + 0.5) / c.g.height * 2 - 1;
    Vec3d ray{(ndc_x + c.p20) / c.p00, (ndc_y + c.p21) / c.p11, -1};
    double len = std::sqrt(ray.x * ray.x + ray.y * ray.y + ray.z * ray.z);
    Vec3d n = normal_at(c, x, y);
    m *= std::max(0.0, -(n.x * ray.x + n.y * ray.y + n.z * ray.z) / len);
  }
  return line(m, s, c.eps, amb);
}

double combine(EdgeCombine rule, double mask, double source) {
  return rule == EdgeCombine::Sum ? std::min(mask + source, 1.0) : std::max(mask, source);
}

}  // namespace

EdgeReference reference_edges(const EdgeStyle& style, const render::GBuffer& g, const render::Mat4& p,
                              const EdgeReferenceOptions& options) {
  // GLSL's P[col][row] is Mat4::at(row, col).
  Context c{style, g, p.at(2, 2), p.at(2, 3), p.at(0, 0), p.at(1, 1), p.at(0, 2), p.at(1, 2), options.epsilon,
            std::max(style.supersampling, 1)};
  EdgeReference out;
  out.width = g.width;
  out.height = g.height;
  const size_t n = size_t(g.width) * g.height;
  out.mask.assign(n, 0);
  out.ambiguous.assign(n, 0);
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      bool amb = false;
      double mask = 0;
      if (style.color.enabled) mask = combine(style.combine, mask, color_line(c, x, y, &amb));
      if (style.normal.enabled) mask = combine(style.combine, mask, normal_line(c, x, y, &amb));
      if (style.depth.enabled) mask = combine(style.combine, mask, depth_line(c, x, y, &amb));
      out.mask[size_t(y) * g.width + x] = mask;
      out.ambiguous[size_t(y) * g.width + x] = amb;
    }
  }
  out.dilated = out.mask;
  out.ambiguous_dilated = out.ambiguous;
  if (style.thickness_px > 1) {
    auto offsets = edge_dilation_offsets(style.thickness_px * c.spacing);  // in samples
    for (int y = 0; y < g.height; ++y) {
      for (int x = 0; x < g.width; ++x) {
        double m = 0;
        bool amb = false;
        for (auto [i, j] : offsets) {
          size_t q = size_t(clamp_coord(y + j, g.height)) * g.width + clamp_coord(x + i, g.width);
          m = std::max(m, out.mask[q]);
          amb = amb || out.ambiguous[q];
        }
        out.dilated[size_t(y) * g.width + x] = m;
        out.ambiguous_dilated[size_t(y) * g.width + x] = amb;
      }
    }
  }
  Color line = to_linear(style.line_color);
  out.composite.resize(n * 3);
  for (size_t i = 0; i < n; ++i) {
    double a = out.dilated[i] * style.opacity;
    out.composite[i * 3 + 0] = g.color[i * 4 + 0] * (1 - a) + line.r * a;
    out.composite[i * 3 + 1] = g.color[i * 4 + 1] * (1 - a) + line.g * a;
    out.composite[i * 3 + 2] = g.color[i * 4 + 2] * (1 - a) + line.b * a;
  }
  return out;
}

}  // namespace toonc
