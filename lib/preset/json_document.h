// A JSON document with the source position of every value and key, so that semantic errors
// can point at the offending value. nlohmann-json does the parsing and all syntax checks; this
// file only records where each parsed value began (nlohmann 3.11 does not report positions of
// values, only of syntax errors).
//
// Bounds, so any input costs time and memory in proportion to its size: a document nests at
// most kMaxJsonDepth levels and holds at most kMaxJsonValues values (each refused at the
// position where it is crossed); an offset becomes line:col by binary search in a line index
// built once, not by rescanning the text.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "diag/diagnostics.h"

namespace toonc {

// Far beyond any preset or scene (they nest 5 levels and hold a few hundred values), far below
// what costs memory: each open level keeps its JSON pointer, each value one position entry.
constexpr int kMaxJsonDepth = 64;
constexpr size_t kMaxJsonValues = 100000;

class JsonDocument {
 public:
  // Parses `text`; on a syntax error, or a key given twice in one object, appends an error to
  // `diags` (positioned) and returns false.
  bool parse(const std::string& text, const std::string& file, Diagnostics& diags);

  const nlohmann::json& root() const { return root_; }
  const std::string& file() const { return file_; }

  // Position of the value at `pointer` (e.g. "/diffuse/bands/1/threshold"); of the closest
  // parent when that value is absent.
  SourcePos value_pos(const std::string& pointer) const;
  // Position of the key that names the member at `pointer`; the value's position otherwise.
  SourcePos key_pos(const std::string& pointer) const;

  SourcePos offset_to_pos(size_t offset) const;

  // The value at `pointer` as written in the file ("64.0000001", "18446744073709551615"), for
  // messages that quote it; "" when absent. Strings come back with their quotes.
  std::string value_source(const std::string& pointer) const;

 private:
  void index_lines();
  size_t continuation_bytes_before(size_t offset) const;

  nlohmann::json root_;
  std::string file_;
  std::string text_;
  std::map<std::string, size_t> value_offsets_;
  std::map<std::string, size_t> key_offsets_;
  size_t bom_ = 0;                     // 3 when the text starts with a UTF-8 byte order mark
  std::vector<size_t> line_starts_;    // offset of each line's first byte
  std::vector<uint32_t> continuation_checkpoints_;  // UTF-8 continuation bytes before each 256-byte block
  friend class PositionRecorder;
};

// Appends `/key` to a JSON pointer, escaping `~` and `/` as RFC 6901 says.
std::string json_pointer_append(const std::string& pointer, const std::string& key);

}  // namespace toonc
