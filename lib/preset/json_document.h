// A JSON document with the source position of every value and key, so that semantic errors
// can point at the offending value. nlohmann-json does the parsing and all syntax checks; this
// file only records where each parsed value began (nlohmann 3.11 does not report positions of
// values, only of syntax errors).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "diag/diagnostics.h"

namespace toonc {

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

 private:
  nlohmann::json root_;
  std::string file_;
  std::string text_;
  std::map<std::string, size_t> value_offsets_;
  std::map<std::string, size_t> key_offsets_;
  friend class PositionRecorder;
};

// Appends `/key` to a JSON pointer, escaping `~` and `/` as RFC 6901 says.
std::string json_pointer_append(const std::string& pointer, const std::string& key);

}  // namespace toonc
