// The PNG reader (libpng behind lib/image) on arbitrary bytes: header size first, then both
// decoders. A decode must fail cleanly or give exactly width x height pixels.
#include <cstdlib>
#include <vector>

#include "fuzz_support.h"
#include "image/image.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<uint8_t> bytes(data, data + size);
  std::string error;
  int w = 0, h = 0;
  bool header = toonc::png_dimensions(bytes, &w, &h, &error);
  // The hatch reader decodes only sides up to 4096; keep the fuzzer's memory to that too.
  if (header && (w > 4096 || h > 4096)) return 0;
  toonc::ImageRGBA8 rgba;
  if (toonc::decode_png(bytes, &rgba, &error)) {
    if (!header || rgba.width != w || rgba.height != h) std::abort();
    if (rgba.pixels.size() != static_cast<size_t>(w) * h * 4) std::abort();
  }
  toonc::ImageGray16 gray;
  if (toonc::decode_png(bytes, &gray, &error)) {
    if (gray.pixels.size() != static_cast<size_t>(gray.width) * gray.height) std::abort();
  }
  return 0;
}
