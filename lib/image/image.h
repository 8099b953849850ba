// Images in memory and as PNG files (libpng). Two pixel formats are enough for toonc: 8-bit
// RGBA (renders, diffs, contact sheets) and 16-bit gray (the baked band-curve LUT). This module
// does no color management: bytes are stored and read back exactly as given.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace toonc {

struct ImageRGBA8 {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;  // row-major, top row first, 4 bytes per pixel

  ImageRGBA8() = default;
  ImageRGBA8(int w, int h) : width(w), height(h), pixels(static_cast<size_t>(w) * h * 4, 0) {}
  uint8_t* at(int x, int y) { return &pixels[(static_cast<size_t>(y) * width + x) * 4]; }
  const uint8_t* at(int x, int y) const { return &pixels[(static_cast<size_t>(y) * width + x) * 4]; }
  bool empty() const { return width <= 0 || height <= 0; }
};

struct ImageGray16 {
  int width = 0;
  int height = 0;
  std::vector<uint16_t> pixels;  // row-major, top row first
};

// Each returns false and sets *error (one lower-case sentence) on failure.
bool write_png(const std::string& path, const ImageRGBA8& image, std::string* error);
bool write_png(const std::string& path, const ImageGray16& image, std::string* error);
bool read_png(const std::string& path, ImageRGBA8* image, std::string* error);  // any PNG -> RGBA8
bool read_png(const std::string& path, ImageGray16* image, std::string* error);  // gray PNG -> 16-bit

// In-memory variants (the build writes textures/band_curve.png from bytes).
bool encode_png(const ImageRGBA8& image, std::vector<uint8_t>* bytes, std::string* error);
bool encode_png(const ImageGray16& image, std::vector<uint8_t>* bytes, std::string* error);
bool decode_png(const std::vector<uint8_t>& bytes, ImageRGBA8* image, std::string* error);
bool decode_png(const std::vector<uint8_t>& bytes, ImageGray16* image, std::string* error);

}  // namespace toonc
