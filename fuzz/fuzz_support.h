// What the fuzz targets share. Each target is one LLVMFuzzerTestOneInput over one reader, built
// only with -DTOONC_FUZZ=ON (cmake/fuzzing.cmake; docs/fuzzing.md). A target must never write
// files, print, or keep state between inputs: libFuzzer runs millions of them in one process.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace toonc::fuzz {

inline std::string as_text(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace toonc::fuzz
