#include "pipeline/lut_texture.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "image/image.h"

namespace toonc {

std::vector<uint8_t> encode_lut_png16(const std::vector<float>& lut) {
  ImageGray16 image;
  image.width = static_cast<int>(lut.size());
  image.height = 1;
  image.pixels.resize(lut.size());
  for (size_t i = 0; i < lut.size(); ++i)
    image.pixels[i] = static_cast<uint16_t>(std::lround(std::clamp(lut[i], 0.0f, 1.0f) * 65535.0f));
  std::vector<uint8_t> bytes;
  std::string error;
  if (!encode_png(image, &bytes, &error)) throw std::runtime_error("encoding the band curve: " + error);
  return bytes;
}

}  // namespace toonc
