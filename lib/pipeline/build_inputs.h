// What an incremental `toonc build` compares: a fingerprint of everything one preset's outputs
// depend on (the preset's bytes, every file it names, the scene file, the options, toonc's
// version and its compiled-in templates), and a content hash per written file. Both go into the
// manifest's `build` record; a rebuild whose fingerprint matches, and whose listed files are
// still on disk unchanged, compiles nothing.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace toonc {

struct BuildOptions;
struct StyleModel;

// A 64-bit non-cryptographic content hash (change detection, not security), as 16 hex digits.
std::string content_hash(std::string_view bytes);

// The files a preset names, read as inputs (today: a hatch texture that is not generated).
std::vector<std::string> preset_referenced_files(const StyleModel& style);

std::string inputs_fingerprint(const std::string& preset_bytes, const StyleModel& style, const BuildOptions& options);

}  // namespace toonc
