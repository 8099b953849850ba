// Whole-file reads and writes, the one place every stage does its small file I/O. (The atomic,
// all-or-nothing output of `toonc build` is lib/pipeline/output_writer.h, built on these.)
//
// Every file a preset or a scene names is read with read_checked_file: once, through one file
// descriptor, with the checks made on that descriptor (regular file, size cap, inside a folder),
// so the bytes a caller checks are the bytes it ships; a path swapped for a symbolic link
// between a check and a later read cannot exist because there is no later read.
#pragma once

#include <cstddef>
#include <string>

namespace toonc {

// The whole file as bytes; false when it cannot be opened.
bool read_file_text(const std::string& path, std::string* text);

// Writes `text` to `path`, creating its parent folders; false when any step fails.
bool write_file_text(const std::string& path, const std::string& text);
// The same; on failure *error says what failed in words a user acts on ("no space left on the
// device", "the file system is read-only", "permission denied"), naming the path.
bool write_file_text(const std::string& path, const std::string& text, std::string* error);

// The reason behind an errno value from a write, as a lower-case phrase ("no space left on the
// device" rather than "Input/output error"), for every writer's messages.
std::string write_failure_reason(int errno_value);

struct CheckedReadOptions {
  // Larger files are refused from fstat's size, before any byte is read.
  size_t max_bytes = 16u << 20;
  // When set, the file must lie inside this folder once every symbolic link is resolved (checked
  // on the open descriptor), and the final path component must not be a symbolic link.
  std::string must_stay_in;
  // What the messages call the file ("the preset file", "texture \"ink.png\"").
  std::string what = "the file";
};

struct CheckedRead {
  bool ok = false;
  std::string bytes;    // exactly what was read from the checked descriptor
  std::string error;    // one lower-case sentence naming `what`, when !ok
  bool outside = false; // refused because it leaves `must_stay_in` (or is a symbolic link there)
  bool missing = false; // the path names nothing
};

// Opens `path` once (O_NOFOLLOW when `must_stay_in` is set, never blocking on a FIFO), checks the
// descriptor (fstat: a regular file no larger than `max_bytes`; its real path inside
// `must_stay_in`), and reads the whole file through it. A path with a NUL byte is refused.
CheckedRead read_checked_file(const std::string& path, const CheckedReadOptions& options);

// The largest preset or scene file toonc reads (16 MiB), and the largest PNG (64 MiB: a 4096 x
// 4096 RGBA image stored uncompressed).
constexpr size_t kMaxDocumentBytes = 16u << 20;
constexpr size_t kMaxPngBytes = 64u << 20;

}  // namespace toonc
