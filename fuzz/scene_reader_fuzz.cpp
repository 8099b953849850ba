// The scene reader (--scene files) on arbitrary bytes; same contract as the preset reader.
#include <cstdlib>

#include "fuzz_support.h"
#include "scene/scene_model.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  toonc::Diagnostics diags;
  auto scene = toonc::read_scene_text(toonc::fuzz::as_text(data, size), "s.json", diags);
  if (!scene && !diags.has_errors()) std::abort();
  return 0;
}
