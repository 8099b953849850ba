#include "compare/probes.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace toonc::compare {

using reference::PixelInfo;
using reference::Region;

namespace {

// The class must hold in a (2*margin+1)^2 window around the probe: margin 2 with a 3x3 box, or
// for thin regions (rim, outline) margin 1 with a single-pixel box. Either way a region boundary
// that moves by one pixel does not reach the box.
constexpr int kMargin = 2;

using Predicate = std::function<bool(const PixelInfo&)>;

void box_mean(const ImageRGBA8& img, int cx, int cy, int r, double out[3]) {
  double s[3] = {0, 0, 0};
  int n = 0;
  for (int y = cy - r; y <= cy + r; ++y)
    for (int x = cx - r; x <= cx + r; ++x) {
      if (x < 0 || y < 0 || x >= img.width || y >= img.height) continue;
      const uint8_t* p = img.at(x, y);
      for (int c = 0; c < 3; ++c) s[c] += p[c];
      ++n;
    }
  for (int c = 0; c < 3; ++c) out[c] = n ? s[c] / n : 0;
}

// Local variation of the reference colors in the window, in levels (smaller is steadier).
int variation(const ImageRGBA8& img, int cx, int cy, int r) {
  int lo[3] = {255, 255, 255}, hi[3] = {0, 0, 0};
  for (int y = cy - r; y <= cy + r; ++y)
    for (int x = cx - r; x <= cx + r; ++x)
      for (int c = 0; c < 3; ++c) {
        lo[c] = std::min(lo[c], int(img.at(x, y)[c]));
        hi[c] = std::max(hi[c], int(img.at(x, y)[c]));
      }
  return std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
}

// The steadiest pixel whose whole window satisfies `inside` and, when given, that lies within
// `near_radius` of a pixel satisfying `near`; ties go to the pixel nearest the class centroid.
bool pick(const reference::ReferenceImage& ref, const Predicate& inside, const Predicate* near, int near_radius,
          int margin, int* px, int* py) {
  const int W = ref.width, H = ref.height;
  auto info = [&](int x, int y) -> const PixelInfo& { return ref.info[size_t(y) * W + x]; };
  double cx = 0, cy = 0;
  int count = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      if (inside(info(x, y))) { cx += x; cy += y; ++count; }
  if (count == 0) return false;
  cx /= count;
  cy /= count;
  double best = std::numeric_limits<double>::infinity();
  for (int y = margin; y < H - margin; ++y)
    for (int x = margin; x < W - margin; ++x) {
      bool ok = true;
      for (int dy = -margin; dy <= margin && ok; ++dy)
        for (int dx = -margin; dx <= margin && ok; ++dx) ok = inside(info(x + dx, y + dy));
      if (!ok) continue;
      if (near) {
        bool close = false;
        for (int dy = -near_radius; dy <= near_radius && !close; ++dy)
          for (int dx = -near_radius; dx <= near_radius && !close; ++dx) {
            int nx = x + dx, ny = y + dy;
            if (nx >= 0 && ny >= 0 && nx < W && ny < H) close = (*near)(info(nx, ny));
          }
        if (!close) continue;
      }
      double score = variation(ref.srgb, x, y, 1) * 1000.0 + std::hypot(x - cx, y - cy);
      if (score < best) {
        best = score;
        *px = x;
        *py = y;
      }
    }
  return std::isfinite(best);
}

}  // namespace

std::vector<Probe> find_probes(const reference::ReferenceImage& ref) {
  int max_band = 0;
  for (auto& i : ref.info)
    if (i.region == Region::Surface) max_band = std::max(max_band, i.band);
  auto plain = [](const PixelInfo& i) { return i.region == Region::Surface && i.spec == 0 && i.rim == 0; };
  Predicate lit = [&](const PixelInfo& i) { return plain(i) && i.band == max_band && max_band > 0; };
  Predicate shade = [&](const PixelInfo& i) { return plain(i) && i.band == 0; };
  Predicate first_lit = [&](const PixelInfo& i) { return plain(i) && i.band == 1; };
  Predicate rim = [](const PixelInfo& i) { return i.region == Region::Surface && i.rim >= 0.999 && i.spec == 0; };
  Predicate spec = [](const PixelInfo& i) { return i.region == Region::Surface && i.spec >= 0.999; };
  Predicate outline = [](const PixelInfo& i) { return i.region == Region::Outline; };
  Predicate background = [](const PixelInfo& i) { return i.region == Region::Background; };

  std::vector<Probe> probes;
  auto add = [&](const char* name, const Predicate& inside, const Predicate* near, int near_radius) {
    Probe p;
    if (!pick(ref, inside, near, near_radius, kMargin, &p.x, &p.y)) {
      if (!pick(ref, inside, near, near_radius, 1, &p.x, &p.y)) return;
      p.radius = 0;
    }
    p.name = name;
    box_mean(ref.srgb, p.x, p.y, p.radius, p.expected);
    probes.push_back(p);
  };
  add("lit", lit, nullptr, 0);
  add("shade", shade, nullptr, 0);
  // The terminator: just on either side of the first band edge (the box 1 to 4 pixels from it).
  add("terminator_shade", shade, &first_lit, kMargin + 1);
  add("terminator_lit", first_lit, &shade, kMargin + 1);
  add("rim", rim, nullptr, 0);
  add("specular", spec, nullptr, 0);
  add("outline", outline, nullptr, 0);
  add("background", background, nullptr, 0);
  return probes;
}

std::vector<ProbeResult> check_probes(const ImageRGBA8& actual, const std::vector<Probe>& probes, double tolerance) {
  std::vector<ProbeResult> results;
  for (const Probe& p : probes) {
    ProbeResult r;
    r.probe = p;
    box_mean(actual, p.x, p.y, p.radius, r.actual);
    for (int c = 0; c < 3; ++c) r.error = std::max(r.error, std::fabs(r.actual[c] - p.expected[c]));
    r.pass = r.error <= tolerance;
    results.push_back(r);
  }
  return results;
}

}  // namespace toonc::compare
