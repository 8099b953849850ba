// The generated hatch textures' PNG writer: the same format as encode_png (8-bit RGBA), written
// with zlib level 1 and one fixed row filter instead of libpng's filter search, 5-10x faster for
// the same pixels, the file about 1.5x larger. Implemented in png_io.cpp.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "image/image.h"

namespace toonc {

// Row y of an image, top first, in PNG byte order; the pointer need only stay valid until the
// next call (the encoder copies each row before asking for the next).
using PngRowSource = std::function<const uint8_t*(int y)>;

bool encode_png_fast(const ImageRGBA8& image, std::vector<uint8_t>* bytes, std::string* error);
// The same, from rows made on demand (4 * width bytes each): a generated texture is encoded
// without ever holding its whole RGBA image.
bool encode_png_fast(int width, int height, const PngRowSource& row, std::vector<uint8_t>* bytes, std::string* error);

}  // namespace toonc
