// Composing images: grids (contact sheets, side-by-side actual/reference/diff) and upscaling
// for inspection. Nearest-neighbour only; no filtering that would hide a speckle pixel.
#pragma once

#include <string>
#include <vector>

#include "image/image.h"

namespace toonc {

// Places images in a grid, `columns` wide, each cell as large as the largest image, with
// `gap` pixels of `background` between cells, every image magnified by `scale`.
ImageRGBA8 tile_images(const std::vector<ImageRGBA8>& images, int columns, int scale, int gap,
                       const uint8_t background[4]);

// `image` shrunk (or grown) to width x height by averaging the source pixels each target pixel
// covers: for putting a 512 px engine screenshot beside small renders, not for comparisons.
ImageRGBA8 resize_box(const ImageRGBA8& image, int width, int height);

// Draws `text` (letters shown upper case, digits, space and - _ . / : + % ( ) , * ; = < >) with a built-in 5x7 pixel
// font at (x, y), `scale` pixels per font pixel; other characters show as a box.
void draw_text(ImageRGBA8* image, int x, int y, const std::string& text, const uint8_t color[4], int scale);
// Whether draw_text has a glyph for `c` (letters of either case count as their upper case).
bool font_has_glyph(char c);

}  // namespace toonc
