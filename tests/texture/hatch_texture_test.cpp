// The generated hatch textures: deterministic, tileable, tone-calibrated, nested across tones,
// and still patterned a few mip levels down.
#include <gtest/gtest.h>

#include <cmath>

#include "texture/hatch_texture.h"

namespace toonc {
namespace {

double value(const ImageRGBA8& img, int x, int y, int c = 0) { return img.at(x, y)[c] / 255.0; }

// Mean absolute difference between adjacent columns a and b.
double column_step(const ImageRGBA8& img, int a, int b) {
  double sum = 0;
  for (int y = 0; y < img.height; ++y) sum += std::abs(value(img, a, y) - value(img, b, y));
  return sum / img.height;
}

double row_step(const ImageRGBA8& img, int a, int b) {
  double sum = 0;
  for (int x = 0; x < img.width; ++x) sum += std::abs(value(img, x, a) - value(img, x, b));
  return sum / img.width;
}

const HatchPattern kPatterns[] = {HatchPattern::Lines, HatchPattern::CrossHatch, HatchPattern::Dots};

TEST(HatchTexture, SameRequestSameBytes) {
  for (HatchPattern p : kPatterns) {
    EXPECT_EQ(generate_threshold_texture(p, 64).pixels, generate_threshold_texture(p, 64).pixels);
    EXPECT_EQ(generate_rgb_texture(p, 64).pixels, generate_rgb_texture(p, 64).pixels);
  }
}

TEST(HatchTexture, TilesWithoutASeam) {
  for (HatchPattern p : kPatterns) {
    ImageRGBA8 t = generate_threshold_texture(p, 128);
    double interior = 0;
    for (int x = 1; x + 1 < t.width; ++x) interior = std::max(interior, column_step(t, x, x + 1));
    // Across the wrap (last column to the first) the field changes no more than between any two
    // interior neighbours: the strokes continue.
    EXPECT_LE(column_step(t, t.width - 1, 0), interior * 1.01 + 1e-9);
    double interior_rows = 0;
    for (int y = 1; y + 1 < t.height; ++y) interior_rows = std::max(interior_rows, row_step(t, y, y + 1));
    EXPECT_LE(row_step(t, t.height - 1, 0), interior_rows * 1.01 + 1e-9);
  }
}

// Tone-calibrated: ink at density t covers a fraction t of the tile (the values are ranks).
TEST(HatchTexture, DensityEqualsCoverage) {
  for (HatchPattern p : kPatterns) {
    ImageRGBA8 t = generate_threshold_texture(p, 128);
    for (double density : {0.1, 0.3, 0.5, 0.7, 0.9}) {
      int covered = 0;
      for (int y = 0; y < t.height; ++y)
        for (int x = 0; x < t.width; ++x) covered += value(t, x, y) < density ? 1 : 0;
      EXPECT_NEAR(covered / double(t.width * t.height), density, 0.03) << int(p) << " at " << density;
    }
  }
}

// Nested stroke sets: every texel inked in the light-shade channel (R) is inked in the middle
// one (G) and the deep one (B).
TEST(HatchTexture, RgbChannelsAreNested) {
  for (HatchPattern p : kPatterns) {
    ImageRGBA8 t = generate_rgb_texture(p, 128);
    int r_ink = 0;
    for (int y = 0; y < t.height; ++y)
      for (int x = 0; x < t.width; ++x) {
        const uint8_t* px = t.at(x, y);
        if (px[0] == 0) {
          ++r_ink;
          EXPECT_EQ(px[1], 0);
          EXPECT_EQ(px[2], 0);
        }
        if (px[1] == 0) EXPECT_EQ(px[2], 0);
      }
    EXPECT_NEAR(r_ink / double(t.width * t.height), kRgbChannelDensity[0], 0.03);
  }
}

// Mip-friendly: three levels down (256 -> 32) the pattern still has contrast, it has not
// averaged into gray.
TEST(HatchTexture, PatternSurvivesThreeMipLevels) {
  for (HatchPattern p : kPatterns) {
    std::vector<ImageRGBA8> chain = box_mip_chain(generate_threshold_texture(p, 256));
    ASSERT_EQ(chain.size(), 9u);  // 256 .. 1
    EXPECT_EQ(chain.back().width, 1);
    const ImageRGBA8& level3 = chain[3];
    double lo = 1, hi = 0;
    for (int y = 0; y < level3.height; ++y)
      for (int x = 0; x < level3.width; ++x) lo = std::min(lo, value(level3, x, y)), hi = std::max(hi, value(level3, x, y));
    EXPECT_GT(hi - lo, 0.4) << int(p);
  }
}

}  // namespace
}  // namespace toonc
