// The whole compile without validation: preset -> style -> plan -> emit for every target ->
// textures -> manifest, on arbitrary bytes. Validation (glslang, SPIRV-Tools) is left out: it is
// not ours to fuzz and it would make each run a hundred times slower.
#include <cstdlib>

#include "fuzz_support.h"
#include "pipeline/pipeline.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  toonc::BuildOptions options;
  options.validate = false;
  toonc::BuildResult r = toonc::compile_preset_text(toonc::fuzz::as_text(data, size), "/nonexistent-fuzz/p.json", options);
  if (!r.preset_ok && !r.diagnostics.has_errors()) std::abort();
  if (r.preset_ok) {
    // Preset strings never reach shader source: every emitted file is printable text.
    for (const auto& f : r.files)
      for (char c : f.text)
        if (c == '\0') std::abort();
    if (r.manifest_json.empty()) std::abort();
  }
  return 0;
}
