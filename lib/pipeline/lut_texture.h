// The band curve LUT as a 16-bit grayscale PNG (lut_size x 1), for GLSL/HLSL hosts to upload.
#pragma once

#include <cstdint>
#include <vector>

namespace toonc {

std::vector<uint8_t> encode_lut_png16(const std::vector<float>& lut);

}  // namespace toonc
