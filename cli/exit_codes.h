// toonc's exit codes. Scripts and CI depend on them; docs/cli.md lists them.
#pragma once

namespace toonc::cli {

enum ExitCode : int {
  kOk = 0,
  kInternalError = 1,        // an I/O failure or a bug: the message says which
  kUsageError = 2,           // bad command line
  kBadPreset = 3,            // a preset (or scene file) did not read or check cleanly
  kValidationFailed = 4,     // an emitted shader failed glslang / spirv-val / reflection / lint
  kEnvironmentMissing = 5,   // a needed outside part is absent (no Vulkan device, no Chromium)
  kCompareFailed = 6,        // a render did not match its reference within tolerance
  kOutputsDiffer = 7,        // `check --against DIR`: committed outputs are stale, hand-edited, missing or extra
};

}  // namespace toonc::cli
