#include "texture/hatch_texture.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <tuple>

#include "concurrency/parallel_for.h"

#include "image/png_fast.h"
#include "texture/large_buffer.h"

namespace toonc {
namespace {

// A family of parallel strokes, or a lattice of dots, wrapping on the unit tile.
enum class StrokeFamily { Horizontal, Diagonal, AntiDiagonal, Dots };

struct StrokeSet {
  StrokeFamily family;
  int count;           // strokes (or dots per row) across the tile: an integer, so the set tiles
  double offset;       // shift in units of the set's spacing
  double first_tone;   // the density at which the set starts to draw
};

constexpr double kPi = 3.14159265358979323846;
// Density span over which a stroke grows from nothing to its full width.
constexpr double kGrowthSpan = 0.9;

double wrap_centered(double a) { return a - std::round(a); }

// Deterministic per-stroke variation in [0, 1) (integer hash; no random state).
double stroke_hash(int set, int stroke) {
  uint32_t h = static_cast<uint32_t>(set) * 0x9E3779B1u ^ static_cast<uint32_t>(stroke) * 0x85EBCA77u;
  h ^= h >> 15;
  h *= 0x2C1B3C6Du;
  h ^= h >> 12;
  return (h & 0xFFFFFF) / double(0x1000000);
}

std::vector<StrokeSet> stroke_sets(HatchPattern pattern) {
  switch (pattern) {
    case HatchPattern::Lines:
      return {{StrokeFamily::Horizontal, 4, 0.0, 0.0},
              {StrokeFamily::Horizontal, 4, 0.5, 0.18},
              {StrokeFamily::Horizontal, 8, 0.5, 0.36}};
    case HatchPattern::CrossHatch:
      return {{StrokeFamily::Horizontal, 4, 0.0, 0.0},      {StrokeFamily::Horizontal, 4, 0.5, 0.12},
              {StrokeFamily::Diagonal, 4, 0.0, 0.26},       {StrokeFamily::Diagonal, 4, 0.5, 0.38},
              {StrokeFamily::AntiDiagonal, 4, 0.25, 0.5},   {StrokeFamily::Horizontal, 8, 0.5, 0.6}};
    case HatchPattern::Dots:
      return {{StrokeFamily::Dots, 4, 0.0, 0.0}, {StrokeFamily::Dots, 4, 0.5, 0.2}, {StrokeFamily::Dots, 8, 0.25, 0.4}};
  }
  return {};
}

// The wobble of stroke `stroke` of set `set_index` at `along`: a hand-drawn waver of whole
// periods across the tile, so the stroke still tiles.
double stroke_wobble(int set_index, int stroke, double along) {
  double phase = stroke_hash(set_index, stroke);
  return 0.035 * std::sin(2 * kPi * (2 * along + phase)) + 0.015 * std::sin(2 * kPi * (5 * along + 3 * phase));
}

uint8_t to_byte(double v) { return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

// One stroke set, prepared for a tile sampled at `samples` points per side: everything that
// depends only on the column or only on the stroke is computed once here, so the per-sample
// work is a few additions and one table read (no sin, no hash).
class SampledSet {
 public:
  SampledSet(const StrokeSet& s, int set_index, int samples) : set_(s), samples_(samples) {
    c_ = s.count;
    if (s.family == StrokeFamily::Dots) {
      dot_dx2_.resize(samples);
      for (int x = 0; x < samples; ++x) {
        double dx = wrap_centered(coord(x) * c_ - s.offset);
        dot_dx2_[x] = dx * dx;
      }
      return;
    }
    // across = y * c (Horizontal), (x + y) * c (Diagonal) or (x - y) * c (AntiDiagonal), less
    // the offset: the strokes it can round to, with one to spare on each side.
    double lowest = (s.family == StrokeFamily::AntiDiagonal ? -c_ : 0.0) - s.offset;
    double highest = (s.family == StrokeFamily::Diagonal ? 2 * c_ : c_) - s.offset;
    first_stroke_ = static_cast<int>(std::lround(lowest)) - 1;
    int last = static_cast<int>(std::lround(highest)) + 1;
    int strokes = last - first_stroke_ + 1;
    wobble_.resize(size_t(strokes) * samples);
    growth_.resize(strokes);
    for (int k = 0; k < strokes; ++k) {
      int stroke = first_stroke_ + k;
      // growth per unit of |across|: kGrowthSpan * distance / full half width, where the
      // spacing cancels (distance = |a| * spacing, full half width = 0.3 * spacing * width).
      double width = 0.8 + 0.4 * stroke_hash(set_index + 17, stroke);
      growth_[k] = kGrowthSpan / (0.3 * width);
      for (int x = 0; x < samples; ++x) wobble_[size_t(k) * samples + x] = stroke_wobble(set_index, stroke, coord(x));
    }
  }

  // Lowers row[x] to this set's value wherever it is lower, for the sample row at tile y.
  void lower_row(double y, double* row) const {
    const double ft = set_.first_tone;
    if (set_.family == StrokeFamily::Dots) {
      double dy = wrap_centered(y * c_ - set_.offset), dy2 = dy * dy;
      for (int x = 0; x < samples_; ++x) {
        double radius = std::sqrt(dot_dx2_[x] + dy2) / 0.62;  // 1 where neighbouring dots meet
        row[x] = std::min(row[x], ft + kGrowthSpan * radius);
      }
      return;
    }
    const double slope = set_.family == StrokeFamily::Horizontal ? 0.0 : c_;  // d across / dx
    const double base = (set_.family == StrokeFamily::AntiDiagonal ? -y : y) * c_ - set_.offset;
    for (int x = 0; x < samples_; ++x) {
      double across = base + slope * coord(x);
      int k = nearest(across) - first_stroke_;
      double a = across + wobble_[size_t(k) * samples_ + x];
      row[x] = std::min(row[x], ft + growth_[k] * std::abs(a - nearest(a)));
    }
  }

 private:
  double coord(int x) const { return (x + 0.5) / samples_; }
  // Round to nearest for the small values `across` takes (|a| < 64): a truncating conversion of
  // a positive number, which compiles to one instruction where std::lround is a library call.
  static int nearest(double a) { return static_cast<int>(a + 64.5) - 64; }

  StrokeSet set_;
  int samples_;
  double c_ = 1;
  int first_stroke_ = 0;
  std::vector<double> wobble_;   // [stroke - first_stroke_][column]
  std::vector<double> growth_;   // [stroke - first_stroke_]
  std::vector<double> dot_dx2_;  // [column]
};

// Samples per texel side for the box filter. The field is continuous and piecewise smooth
// (its kinks are the stroke centres and where two sets meet), so what matters is samples
// across the finest stroke spacing (1/16 of the tile), not per texel: 4 x 4 per texel up to
// 128², then fewer, keeping at least 512 samples across the tile (32 per finest spacing).
int samples_per_texel(int size) { return std::clamp(512 / std::max(size, 1), 1, 4); }

// The field box-filtered per texel, so level 0 is not aliased, as the 32-bit fixed-point keys
// `equalized` ranks (steps of 2^-32, far finer than any difference the field's tie structure
// depends on): 4 bytes a texel, not 8, because at 1024² first touching the memory costs more than
// drawing the field. Rows run on worker threads; each writes only its own texels, so the result
// does not depend on the thread count.
LargeBuffer<uint32_t> filtered_field_keys(const std::vector<StrokeSet>& sets, int size) {
  const int s = samples_per_texel(size), samples = size * s;
  std::vector<SampledSet> prepared;
  for (size_t i = 0; i < sets.size(); ++i) prepared.emplace_back(sets[i], int(i), samples);
  LargeBuffer<uint32_t> keys(size_t(size) * size);  // every texel written below
  parallel_for(size_t(size), [&](size_t j) {
    std::vector<double> row(samples), sum(size, 0.0);
    for (int sj = 0; sj < s; ++sj) {
      std::fill(row.begin(), row.end(), 1.0);
      double y = (double(j) * s + sj + 0.5) / samples;
      for (const auto& set : prepared) set.lower_row(y, row.data());
      for (int x = 0; x < samples; ++x) sum[x / s] += std::clamp(row[x], 0.0, 1.0);
    }
    for (int i = 0; i < size; ++i)
      keys[j * size + i] = static_cast<uint32_t>(std::clamp(sum[i] / (s * s), 0.0, 1.0) * 4294967295.0);
  });
  return keys;
}

// Tone calibration: each value replaced by its rank (ties share their mean rank), so that ink at
// density t covers exactly a fraction t of the tile. Order is kept, so the sets stay nested.
// Ranked with a two-pass radix sort of the keys, linear time (a comparison sort was most of a
// 1024² texture's cost). A rank is (2k + m) / 2n for integers k, m: exact in a float while
// 2n < 2^24 (up to 2048² texels), so floats give the same bytes as doubles at half the memory.
LargeBuffer<float> equalized(const LargeBuffer<uint32_t>& key) {
  const size_t n = key.size();
  LargeBuffer<uint32_t> order(n), scratch(n);
  for (size_t i = 0; i < n; ++i) order[i] = uint32_t(i);
  // Stable counting sorts by digits, lowest first: 16-bit digits (two passes) for large tiles,
  // 8-bit (four passes) below 2^18 texels, where a 16-bit pass's 256 KiB count table would cost
  // more than the keys. Any digit width sorts the same way, so the ranks are the same.
  const int digit = n >= (size_t(1) << 18) ? 16 : 8;
  const uint32_t mask = (uint32_t(1) << digit) - 1;
  std::vector<uint32_t> count(size_t(mask) + 2);
  for (int shift = 0; shift < 32; shift += digit) {
    std::fill(count.begin(), count.end(), 0);
    for (size_t i = 0; i < n; ++i) ++count[((key[order[i]] >> shift) & mask) + 1];
    for (size_t b = 1; b < count.size(); ++b) count[b] += count[b - 1];
    for (size_t i = 0; i < n; ++i) scratch[count[(key[order[i]] >> shift) & mask]++] = order[i];
    order.swap(scratch);
  }
  LargeBuffer<float> out(n);  // every texel gets its rank below
  for (size_t start = 0; start < n;) {
    size_t end = start;
    while (end < n && key[order[end]] == key[order[start]]) ++end;
    float rank = static_cast<float>((start + end) / 2.0 / double(n));  // mean of (k + 0.5) / n over the tie
    for (size_t k = start; k < end; ++k) out[order[k]] = rank;
    start = end;
  }
  return out;
}

LargeBuffer<float> calibrated_field(HatchPattern pattern, int size) {
  return equalized(filtered_field_keys(stroke_sets(pattern), size));
}

}  // namespace

ImageRGBA8 generate_threshold_texture(HatchPattern pattern, int size) {
  LargeBuffer<float> field = calibrated_field(pattern, size);
  ImageRGBA8 image(size, size);
  for (size_t i = 0; i < field.size(); ++i) {
    uint8_t v = to_byte(field[i]);
    uint8_t* p = &image.pixels[i * 4];
    p[0] = p[1] = p[2] = v, p[3] = 255;
  }
  return image;
}

ImageRGBA8 generate_rgb_texture(HatchPattern pattern, int size) {
  LargeBuffer<float> field = calibrated_field(pattern, size);
  ImageRGBA8 image(size, size);
  for (size_t i = 0; i < field.size(); ++i) {
    uint8_t* p = &image.pixels[i * 4];
    for (int c = 0; c < 3; ++c) p[c] = field[i] < kRgbChannelDensity[c] ? 0 : 255;  // dark = stroke
    p[3] = 255;
  }
  return image;
}

std::vector<ImageRGBA8> box_mip_chain(const ImageRGBA8& image) {
  std::vector<ImageRGBA8> chain{image};
  while (chain.back().width > 1 && chain.back().height > 1 && chain.back().width % 2 == 0 &&
         chain.back().height % 2 == 0) {
    const ImageRGBA8& up = chain.back();
    ImageRGBA8 down(up.width / 2, up.height / 2);
    for (int j = 0; j < down.height; ++j)
      for (int i = 0; i < down.width; ++i)
        for (int c = 0; c < 4; ++c) {
          int sum = up.at(2 * i, 2 * j)[c] + up.at(2 * i + 1, 2 * j)[c] + up.at(2 * i, 2 * j + 1)[c] +
                    up.at(2 * i + 1, 2 * j + 1)[c];
          down.at(i, j)[c] = static_cast<uint8_t>((sum + 2) / 4);
        }
    chain.push_back(std::move(down));
  }
  return chain;
}

namespace {

// One generated texture per (kind, pattern, size) and process: a batch of presets that share
// a pattern draws it once. Entries are never removed, so the references handed out stay valid.
struct GeneratedTexture {
  ImageRGBA8 image;
  std::vector<uint8_t> png;
  std::string png_error;  // empty when `png` holds the encoding
};

const GeneratedTexture& generated_texture(const HatchSource& source) {
  static std::mutex mutex;
  static std::map<std::tuple<HatchSourceKind, HatchPattern, int>, std::unique_ptr<GeneratedTexture>> cache;
  auto key = std::make_tuple(source.kind, source.pattern, source.texture_size);
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (auto it = cache.find(key); it != cache.end()) return *it->second;
  }
  // Drawn outside the lock (two threads may both draw the same one; the first stored wins).
  auto made = std::make_unique<GeneratedTexture>();
  made->image = source.kind == HatchSourceKind::RgbTexture ? generate_rgb_texture(source.pattern, source.texture_size)
                                                           : generate_threshold_texture(source.pattern, source.texture_size);
  if (!encode_png_fast(made->image, &made->png, &made->png_error) && made->png_error.empty())
    made->png_error = "cannot encode the hatch texture";
  std::lock_guard<std::mutex> lock(mutex);
  return *cache.emplace(key, std::move(made)).first->second;
}

}  // namespace

bool hatch_texture_image(const HatchStyle& h, ImageRGBA8* image, std::string* error) {
  if (!h.source.generated) return decode_png(h.source.png, image, error);
  *image = generated_texture(h.source).image;
  return true;
}

bool hatch_texture_png(const HatchStyle& h, std::vector<uint8_t>* png, std::string* error) {
  if (!h.source.generated) {
    if (h.source.png.empty()) {  // a style made in code that names a file but never read it
      *error = "the hatch texture " + h.source.resolved_path + " was not read by the preset reader";
      return false;
    }
    *png = h.source.png;  // the bytes the reader checked, not a second read of the path
    return true;
  }
  const GeneratedTexture& t = generated_texture(h.source);
  if (!t.png_error.empty()) {
    *error = t.png_error;
    return false;
  }
  *png = t.png;
  return true;
}

}  // namespace toonc
