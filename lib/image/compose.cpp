#include "image/compose.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <map>
#include <string>

namespace toonc {

ImageRGBA8 tile_images(const std::vector<ImageRGBA8>& images, int columns, int scale, int gap,
                       const uint8_t background[4]) {
  if (images.empty()) return ImageRGBA8();
  columns = std::max(1, std::min<int>(columns, int(images.size())));
  scale = std::max(1, scale);
  int cw = 0, ch = 0;
  for (auto& im : images) {
    cw = std::max(cw, im.width * scale);
    ch = std::max(ch, im.height * scale);
  }
  int rows = (int(images.size()) + columns - 1) / columns;
  ImageRGBA8 out(columns * cw + (columns + 1) * gap, rows * ch + (rows + 1) * gap);
  for (size_t i = 0; i < out.pixels.size(); i += 4) std::memcpy(&out.pixels[i], background, 4);
  for (size_t i = 0; i < images.size(); ++i) {
    int ox = gap + int(i % columns) * (cw + gap), oy = gap + int(i / columns) * (ch + gap);
    const ImageRGBA8& im = images[i];
    for (int y = 0; y < im.height * scale; ++y)
      for (int x = 0; x < im.width * scale; ++x) std::memcpy(out.at(ox + x, oy + y), im.at(x / scale, y / scale), 4);
  }
  return out;
}

namespace {

// 5x7 glyphs, one string of 7 rows x 5 columns ('#' = ink) per character.
const std::map<char, const char*>& font() {
  static const std::map<char, const char*> f = {
      {'A', " ### #   ##   #######   ##   ##   #"}, {'B', "#### #   ##### #   ##   ##   ##### "},
      {'C', " ### #   ##    #    #    #   # ### "}, {'D', "#### #   ##   ##   ##   ##   ##### "},
      {'E', "######    #### #    #    #    #####"}, {'F', "######    #### #    #    #    #    "},
      {'G', " ### #   ##    # ####   ##   # ####"}, {'H', "#   ##   #######   ##   ##   ##   #"},
      {'I', " ###   #    #    #    #    #   ### "}, {'J', "  ###   #    #    # #  # #  #  ##  "},
      {'K', "#   ##  # # #  ##   # #  #  # #   #"}, {'L', "#    #    #    #    #    #    #####"},
      {'M', "#   ### ### # ##   ##   ##   ##   #"}, {'N', "#   ###  ## # ##  ###   ##   ##   #"},
      {'O', " ### #   ##   ##   ##   ##   # ### "}, {'P', "#### #   ##   ##### #    #    #    "},
      {'Q', " ### #   ##   ##   ## # ##  #  ## #"}, {'R', "#### #   ##   ##### # #  #  # #   #"},
      {'S', " ### #   ##     ###     ##   # ### "}, {'T', "#####  #    #    #    #    #    #  "},
      {'U', "#   ##   ##   ##   ##   ##   # ### "}, {'V', "#   ##   ##   ##   ##   # # #   #  "},
      {'W', "#   ##   ##   ##   ## # ## # # # # "}, {'X', "#   ##   # # #   #   # # #   ##   #"},
      {'Y', "#   ##   # # #   #    #    #    #  "}, {'Z', "#####    #   #   #   #   #    #####"},
      {'0', " ### #   ##  ### # ###  ##   # ### "},  {'1', "  #   ##    #    #    #    #   ### "},
      {'2', " ### #   #    #   #   #   #   #####"}, {'3', " ### #   #    #  ##     ##   # ### "},
      {'4', "   #   ##  # # #  #####   #    #   "}, {'5', "######    ####     #    ##   # ### "},
      {'6', " ### #    #    #### #   ##   # ### "}, {'7', "#####    #   #   #    #    #    #  "},
      {'8', " ### #   ##   # ### #   ##   # ### "}, {'9', " ### #   ##   # ####    #    # ### "},
      {' ', "                                   "}, {'-', "               ###                 "},
      {'_', "                              #####"}, {'.', "                               #   "},
      {'/', "    #    #   #   #   #   #    #    "}, {':', "       #              #            "},
      {'+', "       #    #  #####  #    #       "}, {'%', "##   ##  #   #   #   #   #  ##   ##"},
      {'(', "  #   #   #    #    #     #     #  "}, {')', "  #     #     #    #    #   #   #  "},
      {',', "                           #   #   "}, {'*', "       #  # # # ### # # #  #       "},
      {';', "            #         #   #        "}, {'=', "          #####     #####          "},
      {'<', "   #   #   #   #     #     #     # "}, {'>', " #     #     #     #   #   #   #   "}};
  return f;
}

}  // namespace

bool font_has_glyph(char c) { return font().count(char(std::toupper(static_cast<unsigned char>(c)))) > 0; }

void draw_text(ImageRGBA8* image, int x, int y, const std::string& text, const uint8_t color[4], int scale) {
  scale = std::max(1, scale);
  int cx = x;
  for (char ch : text) {
    char up = char(std::toupper(static_cast<unsigned char>(ch)));
    auto it = font().find(up);
    std::string glyph = it != font().end() ? it->second : "######   ##   ##   ##   ##   ######";
    glyph.resize(35, ' ');
    for (int gy = 0; gy < 7; ++gy)
      for (int gx = 0; gx < 5; ++gx) {
        if (glyph[gy * 5 + gx] != '#') continue;
        for (int sy = 0; sy < scale; ++sy)
          for (int sx = 0; sx < scale; ++sx) {
            int px = cx + gx * scale + sx, py = y + gy * scale + sy;
            if (px >= 0 && py >= 0 && px < image->width && py < image->height) std::memcpy(image->at(px, py), color, 4);
          }
      }
    cx += 6 * scale;
  }
}

ImageRGBA8 resize_box(const ImageRGBA8& image, int width, int height) {
  ImageRGBA8 out(width, height);
  if (image.empty()) return out;
  for (int y = 0; y < height; ++y) {
    int y0 = y * image.height / height, y1 = std::max(y0 + 1, (y + 1) * image.height / height);
    for (int x = 0; x < width; ++x) {
      int x0 = x * image.width / width, x1 = std::max(x0 + 1, (x + 1) * image.width / width);
      unsigned sum[4] = {0, 0, 0, 0};
      for (int sy = y0; sy < y1; ++sy)
        for (int sx = x0; sx < x1; ++sx)
          for (int c = 0; c < 4; ++c) sum[c] += image.at(sx, sy)[c];
      unsigned n = unsigned((y1 - y0) * (x1 - x0));
      for (int c = 0; c < 4; ++c) out.at(x, y)[c] = uint8_t((sum[c] + n / 2) / n);
    }
  }
  return out;
}

}  // namespace toonc
