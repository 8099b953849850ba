// The preset reader on arbitrary bytes: the JSON document (syntax, positions, depth and size
// bounds) and every field check. Any input must give a model or positioned errors, never a
// crash, a sanitizer report, or an error without a position inside the file.
#include <cstdlib>

#include "fuzz_support.h"
#include "preset/preset_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  toonc::Diagnostics diags;
  // A folder that does not exist: a hatch texture path never opens a real file.
  auto model = toonc::read_preset_text(toonc::fuzz::as_text(data, size), "/nonexistent-fuzz/p.json", diags);
  if (!model && !diags.has_errors()) std::abort();  // a refusal always says why
  for (const auto& d : diags.all()) {
    for (char c : d.message)
      if (static_cast<unsigned char>(c) < 0x20) std::abort();  // messages are escaped (lib/diag)
  }
  return 0;
}
