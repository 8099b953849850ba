#include "texture/hatch_texture.h"

#include <algorithm>
#include <array>
#include <cmath>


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

// Distance (in tile units) from tile point (x, y) to the nearest stroke of set `s`, and that
// stroke's half width at full growth.
double stroke_value(const StrokeSet& s, int set_index, double x, double y) {
  double c = s.count;
  double along = 0, across = 0, spacing = 1.0 / c;
  switch (s.family) {
    case StrokeFamily::Horizontal: along = x, across = y * c - s.offset; break;
    case StrokeFamily::Diagonal: along = x, across = (x + y) * c - s.offset, spacing /= std::sqrt(2.0); break;
    case StrokeFamily::AntiDiagonal: along = x, across = (x - y) * c - s.offset, spacing /= std::sqrt(2.0); break;
    case StrokeFamily::Dots: {
      double dx = wrap_centered(x * c - s.offset), dy = wrap_centered(y * c - s.offset);
      double radius = std::sqrt(dx * dx + dy * dy) / 0.62;  // 1 where neighbouring dots meet
      return s.first_tone + kGrowthSpan * radius;
    }
  }
  int stroke = static_cast<int>(std::lround(across));
  // A hand-drawn wobble: whole periods across the tile, so the stroke still tiles.
  double phase = stroke_hash(set_index, stroke);
  double wobble = 0.035 * std::sin(2 * kPi * (2 * along + phase)) + 0.015 * std::sin(2 * kPi * (5 * along + 3 * phase));
  double width = 0.8 + 0.4 * stroke_hash(set_index + 17, stroke);  // strokes vary a little in weight
  double distance = std::abs(wrap_centered(across + wobble)) * spacing;  // tile units
  double full_half_width = 0.3 * spacing * width;  // full growth covers 60% of the spacing
  return s.first_tone + kGrowthSpan * distance / full_half_width;
}

// The threshold field at tile point (x, y): the lowest density at which any stroke reaches it.
double threshold_at(const std::vector<StrokeSet>& sets, double x, double y) {
  double v = 1.0;
  for (size_t i = 0; i < sets.size(); ++i) v = std::min(v, stroke_value(sets[i], int(i), x, y));
  return std::clamp(v, 0.0, 1.0);
}

uint8_t to_byte(double v) { return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

// The field box-filtered per texel (4x4 samples), so level 0 is not aliased.
std::vector<double> filtered_field(const std::vector<StrokeSet>& sets, int size) {
  std::vector<double> field(size_t(size) * size);
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      double sum = 0;
      for (int sj = 0; sj < 4; ++sj)
        for (int si = 0; si < 4; ++si)
          sum += threshold_at(sets, (i + (si + 0.5) / 4) / size, (j + (sj + 0.5) / 4) / size) / 16.0;
      field[size_t(j) * size + i] = sum;
    }
  return field;
}

// Tone calibration: each value replaced by its rank (ties share their mean rank), so that ink at
// density t covers exactly a fraction t of the tile. Order is kept, so the sets stay nested.
std::vector<double> equalized(const std::vector<double>& field) {
  std::vector<size_t> order(field.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return field[a] < field[b]; });
  std::vector<double> out(field.size());
  for (size_t start = 0; start < order.size();) {
    size_t end = start;
    while (end < order.size() && field[order[end]] == field[order[start]]) ++end;
    double rank = (start + end) / 2.0 / double(order.size());  // mean of (k + 0.5) / n over the tie
    for (size_t k = start; k < end; ++k) out[order[k]] = rank;
    start = end;
  }
  return out;
}

std::vector<double> calibrated_field(HatchPattern pattern, int size) {
  return equalized(filtered_field(stroke_sets(pattern), size));
}

}  // namespace

ImageRGBA8 generate_threshold_texture(HatchPattern pattern, int size) {
  std::vector<double> field = calibrated_field(pattern, size);
  ImageRGBA8 image(size, size);
  for (size_t i = 0; i < field.size(); ++i) {
    uint8_t v = to_byte(field[i]);
    uint8_t* p = &image.pixels[i * 4];
    p[0] = p[1] = p[2] = v, p[3] = 255;
  }
  return image;
}

ImageRGBA8 generate_rgb_texture(HatchPattern pattern, int size) {
  std::vector<double> field = calibrated_field(pattern, size);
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

bool hatch_texture_image(const HatchStyle& h, ImageRGBA8* image, std::string* error) {
  if (!h.source.generated) return decode_png(h.source.png, image, error);
  *image = h.source.kind == HatchSourceKind::RgbTexture ? generate_rgb_texture(h.source.pattern, h.source.texture_size)
                                                        : generate_threshold_texture(h.source.pattern, h.source.texture_size);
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
  ImageRGBA8 image;
  return hatch_texture_image(h, &image, error) && encode_png(image, png, error);
}

}  // namespace toonc
