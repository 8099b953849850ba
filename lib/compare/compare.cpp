#include "compare/compare.h"
#include "compare/away_from_edges.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

namespace toonc::compare {

int pixel_error(const ImageRGBA8& a, int ax, int ay, const ImageRGBA8& b, int bx, int by) {
  const uint8_t* p = a.at(ax, ay);
  const uint8_t* q = b.at(bx, by);
  int e = 0;
  for (int c = 0; c < 3; ++c) e = std::max(e, std::abs(int(p[c]) - int(q[c])));
  return e;
}

namespace {

// How far a's pixel (x, y) lies outside the per-channel [min, max] range of b's pixels within
// `radius`. An edge that moves by a fraction of a pixel turns an edge pixel into a blend of its
// neighbours, which lies inside that range; a wrong color does not.
int shifted_error(const ImageRGBA8& a, const ImageRGBA8& b, int x, int y, int radius) {
  int lo[3] = {255, 255, 255}, hi[3] = {0, 0, 0};
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      int bx = x + dx, by = y + dy;
      if (bx < 0 || by < 0 || bx >= b.width || by >= b.height) continue;
      const uint8_t* q = b.at(bx, by);
      for (int c = 0; c < 3; ++c) {
        lo[c] = std::min(lo[c], int(q[c]));
        hi[c] = std::max(hi[c], int(q[c]));
      }
    }
  const uint8_t* p = a.at(x, y);
  int e = 0;
  for (int c = 0; c < 3; ++c) e = std::max({e, lo[c] - int(p[c]), int(p[c]) - hi[c]});
  return e;
}

std::vector<uint8_t> edge_map(const ImageRGBA8& img, int threshold) {
  std::vector<uint8_t> edges(size_t(img.width) * img.height, 0);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      bool e = (x + 1 < img.width && pixel_error(img, x, y, img, x + 1, y) > threshold) ||
               (y + 1 < img.height && pixel_error(img, x, y, img, x, y + 1) > threshold);
      edges[size_t(y) * img.width + x] = e ? 1 : 0;
    }
  return edges;
}

// For every edge pixel of `from`, the distance to the nearest edge pixel of `to` (capped).
void edge_distances(const std::vector<uint8_t>& from, const std::vector<uint8_t>& to, int w, int h, int cap,
                    std::vector<double>* out) {
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!from[size_t(y) * w + x]) continue;
      double best = cap;
      for (int dy = -cap; dy <= cap; ++dy)
        for (int dx = -cap; dx <= cap; ++dx) {
          int tx = x + dx, ty = y + dy;
          if (tx < 0 || ty < 0 || tx >= w || ty >= h || !to[size_t(ty) * w + tx]) continue;
          best = std::min(best, std::sqrt(double(dx * dx + dy * dy)));
        }
      out->push_back(best);
    }
}

}  // namespace

CompareReport compare_images(const ImageRGBA8& a, const ImageRGBA8& e, const CompareOptions& o) {
  CompareReport r;
  if (a.width != e.width || a.height != e.height || a.empty()) {
    r.size_match = false;
    r.max_abs = 255;
    return r;
  }
  const int W = a.width, H = a.height;
  double sum = 0, sq = 0;
  size_t over = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const uint8_t* p = a.at(x, y);
      const uint8_t* q = e.at(x, y);
      int pe = 0;
      for (int c = 0; c < 3; ++c) {
        int d = std::abs(int(p[c]) - int(q[c]));
        pe = std::max(pe, d);
        sum += d;
        sq += double(d) * d;
      }
      r.max_abs = std::max(r.max_abs, pe);
      if (pe > o.fraction_tolerance) ++over;
      if (pe > o.shift_tolerance) {
        // Only pixels that fail directly need the (slower) shifted search.
        int s = std::max(shifted_error(a, e, x, y, o.shift_radius), shifted_error(e, a, x, y, o.shift_radius));
        r.max_abs_shifted = std::max(r.max_abs_shifted, s);
      }
    }
  double n = double(W) * H * 3;
  r.mean_abs = sum / n;
  double mse = sq / n;
  r.psnr = mse > 0 ? 10 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();
  r.fraction_over = double(over) / (double(W) * H);
  r.strict_pass = r.max_abs <= o.strict_tolerance;
  r.shift_pass = r.max_abs_shifted <= o.shift_tolerance;
  r.fraction_pass = r.fraction_over <= o.max_fraction;
  r.pass = r.strict_pass || r.shift_pass || r.fraction_pass;

  auto ea = edge_map(a, o.edge_threshold), ee = edge_map(e, o.edge_threshold);
  std::vector<double> dist;
  edge_distances(ea, ee, W, H, o.edge_search_radius, &dist);
  edge_distances(ee, ea, W, H, o.edge_search_radius, &dist);
  r.edge_pixels = int(dist.size());
  for (double d : dist) {
    r.edge_mean_px += d;
    r.edge_max_px = std::max(r.edge_max_px, d);
  }
  if (!dist.empty()) r.edge_mean_px /= double(dist.size());
  return r;
}

AwayFromEdges compare_away_from_edges(const ImageRGBA8& a, const ImageRGBA8& b, int edge_threshold) {
  AwayFromEdges r;
  if (a.width != b.width || a.height != b.height || a.empty()) {
    r.max_abs = 255;
    return r;
  }
  const int W = a.width, H = a.height;
  auto ea = edge_map(a, edge_threshold), eb = edge_map(b, edge_threshold);
  size_t near_edge = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      bool near = false;
      for (int dy = -1; dy <= 1 && !near; ++dy)
        for (int dx = -1; dx <= 1 && !near; ++dx) {
          int tx = x + dx, ty = y + dy;
          near = tx >= 0 && ty >= 0 && tx < W && ty < H && (ea[size_t(ty) * W + tx] || eb[size_t(ty) * W + tx]);
        }
      if (near) ++near_edge;
      else r.max_abs = std::max(r.max_abs, pixel_error(a, x, y, b, x, y));
    }
  r.near_edge_fraction = double(near_edge) / (double(W) * H);
  return r;
}

std::string CompareReport::passed_by() const {
  if (strict_pass) return "strict";
  if (shift_pass) return "shifted";
  if (fraction_pass) return "fraction";
  return "none";
}

std::string CompareReport::summary() const {
  if (!size_match) return "image sizes differ";
  char buf[320];
  char psnr_text[32];
  if (std::isinf(psnr)) std::snprintf(psnr_text, sizeof psnr_text, "inf");
  else std::snprintf(psnr_text, sizeof psnr_text, "%.1f", psnr);
  std::snprintf(buf, sizeof buf,
                "max %d, mean %.3f, PSNR %s dB, over-tolerance %.3f%%, shifted max %d, edge displacement "
                "mean %.2f px max %.1f px: %s (%s)",
                max_abs, mean_abs, psnr_text, fraction_over * 100, max_abs_shifted, edge_mean_px, edge_max_px,
                pass ? "pass" : "FAIL", passed_by().c_str());
  return buf;
}

ImageRGBA8 diff_image(const ImageRGBA8& a, const ImageRGBA8& e, const CompareOptions& o) {
  if (a.width != e.width || a.height != e.height) return ImageRGBA8();
  ImageRGBA8 out(a.width, a.height);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const uint8_t* q = e.at(x, y);
      uint8_t* d = out.at(x, y);
      int gray = (int(q[0]) * 2 + int(q[1]) * 5 + int(q[2])) / 8 / 3;
      d[0] = d[1] = d[2] = uint8_t(gray);
      d[3] = 255;
      int err = pixel_error(a, x, y, e, x, y);
      if (err > o.fraction_tolerance) {
        int s = std::max(shifted_error(a, e, x, y, o.shift_radius), shifted_error(e, a, x, y, o.shift_radius));
        int bright = std::min(255, 96 + err * 4);
        if (s <= o.shift_tolerance) {
          d[0] = uint8_t(bright); d[1] = uint8_t(bright); d[2] = 0;
        } else {
          d[0] = uint8_t(bright); d[1] = 0; d[2] = 0;
        }
      }
    }
  return out;
}

}  // namespace toonc::compare
