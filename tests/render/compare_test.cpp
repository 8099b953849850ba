// The OR of tolerances and the metrics, on synthetic images whose answers are known.
#include <gtest/gtest.h>

#include <cmath>

#include "compare/compare.h"

namespace toonc::compare {
namespace {

// A vertical band edge at column `edge` (fractional: the edge pixel gets the blend).
ImageRGBA8 edge_image(int w, int h, double edge, uint8_t left, uint8_t right) {
  ImageRGBA8 img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double cover = std::clamp(edge - x, 0.0, 1.0);  // fraction of pixel x left of the edge
      uint8_t v = uint8_t(std::lround(left * cover + right * (1 - cover)));
      uint8_t* p = img.at(x, y);
      p[0] = p[1] = p[2] = v;
      p[3] = 255;
    }
  return img;
}

TEST(Compare, IdenticalImagesPassStrictlyWithInfinitePsnr) {
  ImageRGBA8 a = edge_image(32, 32, 16, 200, 40);
  CompareReport r = compare_images(a, a, {});
  EXPECT_TRUE(r.strict_pass);
  EXPECT_EQ(r.max_abs, 0);
  EXPECT_TRUE(std::isinf(r.psnr));
  EXPECT_EQ(r.edge_max_px, 0);
}

TEST(Compare, EdgeMovedByOnePixelPassesOnlyByShift) {
  ImageRGBA8 a = edge_image(32, 32, 16, 200, 40), b = edge_image(32, 32, 17, 200, 40);
  CompareReport r = compare_images(a, b, {});
  EXPECT_FALSE(r.strict_pass);
  EXPECT_FALSE(r.fraction_pass);  // a whole column (1/32 of the pixels) differs
  EXPECT_TRUE(r.shift_pass);
  EXPECT_TRUE(r.pass);
  EXPECT_NEAR(r.edge_mean_px, 1.0, 1e-9);
}

TEST(Compare, SubPixelEdgeMovePassesByShift) {
  ImageRGBA8 a = edge_image(32, 32, 16.2, 200, 40), b = edge_image(32, 32, 16.7, 200, 40);
  EXPECT_TRUE(compare_images(a, b, {}).shift_pass);
}

TEST(Compare, EdgeMovedByThreePixelsFails) {
  ImageRGBA8 a = edge_image(32, 32, 12, 200, 40), b = edge_image(32, 32, 15, 200, 40);
  CompareReport r = compare_images(a, b, {});
  EXPECT_FALSE(r.pass) << r.summary();
  EXPECT_NEAR(r.edge_mean_px, 3.0, 1e-9);
}

TEST(Compare, WrongBandColorFailsEveryCriterion) {
  ImageRGBA8 a = edge_image(32, 32, 16, 200, 40), b = edge_image(32, 32, 16, 200, 52);
  CompareReport r = compare_images(a, b, {});
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.max_abs, 12);
  EXPECT_NEAR(r.fraction_over, 0.5, 1e-9);
}

TEST(Compare, FewBadPixelsPassByFraction) {
  ImageRGBA8 a(100, 100), b(100, 100);
  for (auto* img : {&a, &b})
    for (auto& p : img->pixels) p = 128;
  for (int i = 0; i < 30; ++i) b.at(i * 3, 50)[0] = 255;  // 0.3% of the pixels
  CompareReport r = compare_images(a, b, {});
  EXPECT_FALSE(r.strict_pass);
  EXPECT_FALSE(r.shift_pass);
  EXPECT_TRUE(r.fraction_pass);
  EXPECT_NEAR(r.psnr, 10 * std::log10(255.0 * 255 / (30.0 * 127 * 127 / 30000)), 1e-9);
}

TEST(Compare, DiffMarksShiftExplainedPixelsYellowAndOthersRed) {
  ImageRGBA8 a = edge_image(16, 4, 8, 200, 40), b = edge_image(16, 4, 9, 200, 40);
  b.at(2, 2)[0] = 0;
  ImageRGBA8 d = diff_image(a, b, {});
  EXPECT_GT(d.at(8, 1)[1], 0);  // yellow: red and green
  EXPECT_GT(d.at(2, 2)[0], 0);
  EXPECT_EQ(d.at(2, 2)[1], 0);  // red only
}

}  // namespace
}  // namespace toonc::compare
