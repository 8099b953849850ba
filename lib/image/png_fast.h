// The generated hatch textures' PNG writer: the same format as encode_png (8-bit RGBA), written
// with zlib level 1 and one fixed row filter instead of libpng's filter search, 5-10x faster for
// the same pixels, the file about 1.5x larger. Implemented in png_io.cpp.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "image/image.h"

namespace toonc {

bool encode_png_fast(const ImageRGBA8& image, std::vector<uint8_t>* bytes, std::string* error);

}  // namespace toonc
