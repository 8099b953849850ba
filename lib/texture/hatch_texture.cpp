#include "texture/hatch_texture.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstring>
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

// The tile coordinate of sample `i` of `samples` across the tile (its centre).
double sample_coord(int i, int samples) { return (i + 0.5) / samples; }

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
    if (s.family != StrokeFamily::Horizontal) {
      column_across_.resize(samples);
      for (int x = 0; x < samples; ++x) column_across_[x] = c_ * coord(x);
    }
    // Tables for exactly the strokes some sample rounds to (a third of the sines went to strokes
    // no sample reaches). `across` only grows or only shrinks along a row and down a column, and
    // rounding keeps that order, so the extremes are at the tile's corners.
    int lowest = INT_MAX, highest = INT_MIN;
    for (int row : {0, samples - 1})
      for (int column : {0, samples - 1}) {
        int k = nearest(across(row_base(coord(row)), column));
        lowest = std::min(lowest, k), highest = std::max(highest, k);
      }
    first_stroke_ = lowest;
    int strokes = highest - lowest + 1;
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
    switch (set_.family) {
      case StrokeFamily::Dots: return lower_row_dots(y, row);
      case StrokeFamily::Horizontal: return lower_row_horizontal(y, row);
      case StrokeFamily::Diagonal:
      case StrokeFamily::AntiDiagonal: return lower_row_slanted(y, row);
    }
  }

 private:
  void lower_row_dots(double y, double* __restrict row) const {
    const double ft = set_.first_tone;
    double dy = wrap_centered(y * c_ - set_.offset), dy2 = dy * dy;
    for (int x = 0; x < samples_; ++x) {
      double radius = std::sqrt(dot_dx2_[x] + dy2) / 0.62;  // 1 where neighbouring dots meet
      row[x] = std::min(row[x], ft + kGrowthSpan * radius);
    }
  }

  // One stroke across the whole row (across is the row's base, whatever the column), so its
  // wobble and growth are read once, not per sample.
  void lower_row_horizontal(double y, double* __restrict row) const {
    const double ft = set_.first_tone, across = row_base(y);
    const int k = nearest(across) - first_stroke_;
    const double* __restrict wobble = &wobble_[size_t(k) * samples_];
    const double growth = growth_[k];
    for (int x = 0; x < samples_; ++x) {
      double a = across + wobble[x];
      row[x] = std::min(row[x], ft + growth * std::abs(a - nearest(a)));
    }
  }

  void lower_row_slanted(double y, double* __restrict row) const {
    const double ft = set_.first_tone, base = row_base(y);
    for (int x = 0; x < samples_; ++x) {
      double across = base + column_across_[x];  // across(base, x), inlined by hand for the vectorizer
      int k = nearest(across) - first_stroke_;
      double a = across + wobble_[size_t(k) * samples_ + x];
      row[x] = std::min(row[x], ft + growth_[k] * std::abs(a - nearest(a)));
    }
  }

  double coord(int x) const { return sample_coord(x, samples_); }
  // The position across the strokes, in stroke spacings: y * c (Horizontal), (x + y) * c
  // (Diagonal) or (x - y) * c (AntiDiagonal), less the offset; rounded, the nearest stroke.
  double row_base(double y) const { return (set_.family == StrokeFamily::AntiDiagonal ? -y : y) * c_ - set_.offset; }
  double across(double base, int x) const { return column_across_.empty() ? base : base + column_across_[x]; }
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
  std::vector<double> column_across_;  // [column]: c * coord(x), what a slanted stroke's across gains
};

// Samples per texel side for the box filter. The field is continuous and piecewise smooth
// (its kinks are the stroke centres and where two sets meet), so what matters is samples
// across the finest stroke spacing (1/16 of the tile), not per texel: 4 x 4 per texel up to
// 128², then fewer, keeping at least 512 samples across the tile (32 per finest spacing).
int samples_per_texel(int size) { return std::clamp(512 / std::max(size, 1), 1, 4); }

// The field box-filtered per texel, so level 0 is not aliased, as the 32-bit fixed-point keys
// the calibration ranks (steps of 2^-32, far finer than any difference the field's tie structure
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
      double y = sample_coord(int(j) * s + sj, samples);
      for (const auto& set : prepared) set.lower_row(y, row.data());
      for (int i = 0; i < size; ++i)  // each texel's samples added in the same order as ever
        for (int sx = 0; sx < s; ++sx) sum[i] += std::clamp(row[i * s + sx], 0.0, 1.0);
    }
    for (int i = 0; i < size; ++i)
      keys[j * size + i] = static_cast<uint32_t>(std::clamp(sum[i] / (s * s), 0.0, 1.0) * 4294967295.0);
  });
  return keys;
}

// Tone calibration: each value is replaced by its rank (ties share their mean rank), so that ink
// at density t covers exactly a fraction t of the tile. Order is kept, so the sets stay nested.
// A rank is (2k + m) / 2n for integers k, m: exact in a float while 2n < 2^24 (up to 2048²
// texels); the texture has always been made from this float, so it stays the rank's type.
float tie_rank(size_t first, size_t end, size_t n) { return static_cast<float>((first + end) / 2.0 / double(n)); }

// What a texture kind makes of a rank: a one-byte code (threshold: the gray value; RGB: bit c
// set where channel c inks) and the RGBA texel of each code. Every bit of a code, and a gray
// value as a whole, only ever moves one way as the rank grows: ToneTable relies on it.
struct TexelKind {
  uint8_t (*code_of_rank)(float rank);
  std::array<uint32_t, 256> texel;  // RGBA bytes in memory order
};

uint8_t gray_code(float rank) { return to_byte(rank); }

uint8_t rgb_ink_code(float rank) {
  uint8_t inked = 0;
  for (int c = 0; c < 3; ++c) inked |= uint8_t(rank < kRgbChannelDensity[c] ? 1 << c : 0);
  return inked;
}

uint32_t rgba(uint8_t r, uint8_t g, uint8_t b) {
  const uint8_t bytes[4] = {r, g, b, 255};
  uint32_t texel;
  std::memcpy(&texel, bytes, 4);
  return texel;
}

const TexelKind& threshold_kind() {
  static const TexelKind kind = [] {
    TexelKind k{gray_code, {}};
    for (int v = 0; v < 256; ++v) k.texel[v] = rgba(uint8_t(v), uint8_t(v), uint8_t(v));
    return k;
  }();
  return kind;
}

const TexelKind& rgb_kind() {
  static const TexelKind kind = [] {
    TexelKind k{rgb_ink_code, {}};
    auto channel = [](int code, int c) { return uint8_t(code >> c & 1 ? 0 : 255); };  // dark = stroke
    for (int v = 0; v < 256; ++v) k.texel[v] = rgba(channel(v, 0), channel(v, 1), channel(v, 2));
    return k;
  }();
  return kind;
}

// The code of every key's rank, without sorting the keys. Bucketed by their top bits, the keys
// of bucket b take the sorted positions first[b] .. first[b + 1] - 1, so a key there has a rank
// between those of the bucket's first and last position; where those two ranks give the same
// code, so does every key of the bucket (codes are monotone). Only the few buckets that straddle
// a change of code (at most one per code value) have their keys sorted, to rank them exactly.
// The codes are those of the full ranking: a sort of the whole tile, as before, gave the same
// bytes, at several times the cost (the keys read in sorted order, 12 MB more memory).
class ToneTable {
 public:
  ToneTable(const LargeBuffer<uint32_t>& keys, uint8_t (*code_of_rank)(float)) {
    const size_t n = keys.size();
    const int bits = bucket_bits(n);
    shift_ = 32 - bits;
    std::vector<uint32_t> first = bucket_starts(keys, bits);
    entry_.assign(first.size() - 1, 0);
    for (size_t b = 0; b + 1 < first.size(); ++b) {
      if (first[b] == first[b + 1]) continue;  // no key falls here
      uint8_t lowest = code_of_rank(tie_rank(first[b], first[b] + 1, n));
      uint8_t highest = code_of_rank(tie_rank(first[b + 1] - 1, first[b + 1], n));
      if (lowest == highest) {
        entry_[b] = lowest;
      } else {
        entry_[b] = uint16_t(kStraddling + straddling_.size());
        straddling_.push_back({first[b], {}, {}});
        straddling_.back().keys.reserve(first[b + 1] - first[b]);  // gathered below, no regrowth
      }
    }
    if (!straddling_.empty()) rank_straddling_buckets(keys, code_of_rank);
  }

  uint8_t code_of(uint32_t key) const {
    uint16_t e = entry_[key >> shift_];
    if (e < kStraddling) return uint8_t(e);
    const Straddling& s = straddling_[e - kStraddling];
    return s.codes[std::lower_bound(s.keys.begin(), s.keys.end(), key) - s.keys.begin()];
  }

 private:
  static constexpr uint16_t kStraddling = 256;  // entries from here on index straddling_
  struct Straddling {
    uint32_t first;              // the sorted position of the bucket's lowest key
    std::vector<uint32_t> keys;  // the bucket's keys: gathered, then sorted and made distinct
    std::vector<uint8_t> codes;  // [i]: the code of keys[i]
  };

  // About 16 keys a bucket (fewer, down to 256 buckets, for tiny tiles): enough buckets that few
  // keys need sorting, a count table small beside the keys (2^16 buckets at 1024²).
  static int bucket_bits(size_t n) {
    int log2n = 0;
    while ((size_t(2) << log2n) <= n) ++log2n;
    return std::clamp(log2n - 4, 8, 16);
  }

  // first[b]: how many keys lie in the buckets below b (first.back() = n).
  static std::vector<uint32_t> bucket_starts(const LargeBuffer<uint32_t>& keys, int bits) {
    std::vector<uint32_t> first((size_t(1) << bits) + 1, 0);
    const int shift = 32 - bits;
    for (size_t i = 0; i < keys.size(); ++i) ++first[(keys[i] >> shift) + 1];
    for (size_t b = 1; b < first.size(); ++b) first[b] += first[b - 1];
    return first;
  }

  void rank_straddling_buckets(const LargeBuffer<uint32_t>& keys, uint8_t (*code_of_rank)(float)) {
    for (size_t i = 0; i < keys.size(); ++i)
      if (uint16_t e = entry_[keys[i] >> shift_]; e >= kStraddling) straddling_[e - kStraddling].keys.push_back(keys[i]);
    for (Straddling& s : straddling_) {
      std::sort(s.keys.begin(), s.keys.end());
      size_t distinct = 0;
      for (size_t start = 0; start < s.keys.size();) {
        size_t end = start;
        while (end < s.keys.size() && s.keys[end] == s.keys[start]) ++end;
        s.codes.push_back(code_of_rank(tie_rank(s.first + start, s.first + end, keys.size())));
        s.keys[distinct++] = s.keys[start];
        start = end;
      }
      s.keys.resize(distinct);
    }
  }

  int shift_ = 32;
  std::vector<uint16_t> entry_;  // per bucket: the code of all its keys, or kStraddling + index
  std::vector<Straddling> straddling_;
};

// A generated texture, calibrated: its texels made a row at a time, for the PNG encoder or an
// image, never as a whole second copy of the tile.
class CalibratedTexture {
 public:
  CalibratedTexture(HatchPattern pattern, int size, const TexelKind& kind)
      : size_(size), kind_(kind), keys_(filtered_field_keys(stroke_sets(pattern), size)),
        tones_(keys_, kind.code_of_rank) {}

  int size() const { return size_; }
  // Row y's texels, `size` of them (RGBA bytes in memory order). Stored as whole words, which
  // cannot alias the tables read here, so the loop keeps them in registers.
  void write_row(int y, uint32_t* texels) const {
    const uint32_t* key = &keys_[size_t(y) * size_];
    for (int x = 0; x < size_; ++x) texels[x] = kind_.texel[tones_.code_of(key[x])];
  }

 private:
  int size_;
  const TexelKind& kind_;
  LargeBuffer<uint32_t> keys_;
  ToneTable tones_;
};

ImageRGBA8 calibrated_image(HatchPattern pattern, int size, const TexelKind& kind) {
  CalibratedTexture texture(pattern, size, kind);
  ImageRGBA8 image(size, size);
  std::vector<uint32_t> row(size);
  for (int y = 0; y < size; ++y) {
    texture.write_row(y, row.data());
    std::memcpy(image.at(0, y), row.data(), row.size() * 4);
  }
  return image;
}

const TexelKind& texel_kind(HatchSourceKind kind) {
  return kind == HatchSourceKind::RgbTexture ? rgb_kind() : threshold_kind();
}

}  // namespace

ImageRGBA8 generate_threshold_texture(HatchPattern pattern, int size) { return calibrated_image(pattern, size, threshold_kind()); }

ImageRGBA8 generate_rgb_texture(HatchPattern pattern, int size) { return calibrated_image(pattern, size, rgb_kind()); }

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
// Only the PNG is kept: the build writes it, and the renderer and the reference, which need the
// pixels, decode it (exactly the file's texels, and no image a build would never read).
struct GeneratedTexture {
  std::vector<uint8_t> png;
  std::string png_error;  // empty when `png` holds the encoding
};

// The texture's PNG, its rows made as the encoder asks for them.
void encode_generated(const HatchSource& source, GeneratedTexture* out) {
  CalibratedTexture texture(source.pattern, source.texture_size, texel_kind(source.kind));
  std::vector<uint32_t> row(texture.size());
  auto next_row = [&](int y) {
    texture.write_row(y, row.data());
    return reinterpret_cast<const uint8_t*>(row.data());
  };
  if (!encode_png_fast(texture.size(), texture.size(), next_row, &out->png, &out->png_error) && out->png_error.empty())
    out->png_error = "cannot encode the hatch texture";
}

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
  encode_generated(source, made.get());
  std::lock_guard<std::mutex> lock(mutex);
  return *cache.emplace(key, std::move(made)).first->second;
}

}  // namespace

bool hatch_texture_image(const HatchStyle& h, ImageRGBA8* image, std::string* error) {
  if (!h.source.generated) return decode_png(h.source.png, image, error);
  const GeneratedTexture& t = generated_texture(h.source);
  if (!t.png_error.empty()) {
    *error = t.png_error;
    return false;
  }
  return decode_png(t.png, image, error);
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
