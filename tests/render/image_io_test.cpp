// PNG round trips through libpng, bit-exact, for both formats toonc writes.
#include <gtest/gtest.h>

#include "image/compose.h"
#include "image/image.h"
#include "render_test_util.h"

namespace toonc {
namespace {

TEST(ImageIo, Rgba8RoundTripIsExact) {
  ImageRGBA8 img(7, 5);
  for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = uint8_t(i * 37 + 11);
  std::string path = testing::test_output_dir() + "/roundtrip_rgba8.png", error;
  ASSERT_TRUE(write_png(path, img, &error)) << error;
  ImageRGBA8 back;
  ASSERT_TRUE(read_png(path, &back, &error)) << error;
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.pixels, img.pixels);
}

TEST(ImageIo, Gray16RoundTripIsExact) {
  ImageGray16 img{256, 1, {}};
  for (int i = 0; i < 256; ++i) img.pixels.push_back(uint16_t(i * 257 ^ 0x1234));
  std::vector<uint8_t> bytes;
  std::string error;
  ASSERT_TRUE(encode_png(img, &bytes, &error)) << error;
  ImageGray16 back;
  ASSERT_TRUE(decode_png(bytes, &back, &error)) << error;
  EXPECT_EQ(back.pixels, img.pixels);
  ImageRGBA8 as_rgba;  // a gray16 file also reads as RGBA8 (high byte)
  ASSERT_TRUE(decode_png(bytes, &as_rgba, &error)) << error;
  EXPECT_EQ(as_rgba.at(10, 0)[0], uint8_t(img.pixels[10] >> 8));
  EXPECT_EQ(as_rgba.at(10, 0)[3], 255);
}

TEST(ImageIo, RejectsGarbage) {
  ImageRGBA8 img;
  std::string error;
  EXPECT_FALSE(decode_png(std::vector<uint8_t>{1, 2, 3, 4, 5, 6, 7, 8, 9}, &img, &error));
  EXPECT_EQ(error, "not a png file");
  EXPECT_FALSE(read_png("/nonexistent/x.png", &img, &error));
}

TEST(ImageCompose, TilesAndMagnifies) {
  ImageRGBA8 a(2, 2), b(1, 1);
  for (auto& p : a.pixels) p = 200;
  b.pixels = {10, 20, 30, 255};
  uint8_t bg[4] = {0, 0, 0, 255};
  ImageRGBA8 t = tile_images({a, b}, 2, 2, 1, bg);
  EXPECT_EQ(t.width, 2 * 4 + 3);
  EXPECT_EQ(t.height, 4 + 2);
  EXPECT_EQ(t.at(1, 1)[0], 200);
  EXPECT_EQ(t.at(6, 1)[0], 10);
  EXPECT_EQ(t.at(7, 2)[1], 20);
  EXPECT_EQ(t.at(6, 4)[0], 0);  // b is 2x2 after magnifying; below it is background
}

}  // namespace
}  // namespace toonc
