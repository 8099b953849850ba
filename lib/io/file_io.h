// Whole-file reads and writes, the one place every stage does its small file I/O. (The atomic,
// all-or-nothing output of `toonc build` is lib/pipeline/output_writer.h, built on these.)
#pragma once

#include <string>

namespace toonc {

// The whole file as bytes; false when it cannot be opened.
bool read_file_text(const std::string& path, std::string* text);

// Writes `text` to `path`, creating its parent folders; false when any step fails.
bool write_file_text(const std::string& path, const std::string& text);

}  // namespace toonc
