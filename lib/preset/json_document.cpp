#include "preset/json_document.h"

#include <set>
#include <vector>

namespace toonc {

std::string json_pointer_append(const std::string& pointer, const std::string& key) {
  std::string escaped;
  for (char c : key) {
    if (c == '~') escaped += "~0";
    else if (c == '/') escaped += "~1";
    else escaped += c;
  }
  return pointer + "/" + escaped;
}

// Builds the json through nlohmann's SAX interface while walking the same text token by token,
// so each event can be paired with the offset where its token starts. Events arrive in document
// order, one per token (keys, scalars, brackets), so the walk stays in step.
class PositionRecorder : public nlohmann::json_sax<nlohmann::json> {
 public:
  PositionRecorder(JsonDocument& doc, const std::string& text, Diagnostics& diags)
      : doc_(doc), text_(text), diags_(diags), builder_(doc.root_, false) {}

  bool duplicate_key_found() const { return duplicate_; }

  bool null() override { record_value(next_token()); return builder_.null(); }
  bool boolean(bool v) override { record_value(next_token()); return builder_.boolean(v); }
  bool number_integer(number_integer_t v) override { record_value(next_token()); return builder_.number_integer(v); }
  bool number_unsigned(number_unsigned_t v) override { record_value(next_token()); return builder_.number_unsigned(v); }
  bool number_float(number_float_t v, const string_t& s) override { record_value(next_token()); return builder_.number_float(v, s); }
  bool string(string_t& v) override { record_value(next_token()); return builder_.string(v); }
  bool binary(binary_t& v) override { record_value(next_token()); return builder_.binary(v); }

  bool start_object(std::size_t n) override {
    frames_.push_back({record_value(next_token()), false, 0, {}});
    return builder_.start_object(n);
  }
  bool key(string_t& k) override {
    size_t at = next_token();
    Frame& f = frames_.back();
    if (!f.keys.insert(k).second) {
      diags_.error(doc_.file_, doc_.offset_to_pos(at), "key `" + k + "` is given twice in this object");
      duplicate_ = true;
    }
    pending_key_ = json_pointer_append(f.pointer, k);
    doc_.key_offsets_[pending_key_] = at;
    return builder_.key(k);
  }
  bool end_object() override { next_token(); frames_.pop_back(); return builder_.end_object(); }
  bool start_array(std::size_t n) override {
    frames_.push_back({record_value(next_token()), true, 0, {}});
    return builder_.start_array(n);
  }
  bool end_array() override { next_token(); frames_.pop_back(); return builder_.end_array(); }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) override {
    // nlohmann's message starts with "[json.exception.parse_error.101] parse error at line ..":
    // keep only the reason after the last ": ".
    std::string what = ex.what();
    auto cut = what.rfind(": ");
    std::string reason = cut == std::string::npos ? what : what.substr(cut + 2);
    size_t at = position > 0 ? position - 1 : 0;
    diags_.error(doc_.file_, doc_.offset_to_pos(at), "invalid JSON: " + reason);
    return false;
  }

 private:
  struct Frame {
    std::string pointer;
    bool is_array;
    size_t next_index;
    std::set<std::string> keys;
  };

  // The pointer of the value that starts now: after a key inside an object, or the next
  // element inside an array. Advances the array index.
  std::string path_for_next_value() {
    if (frames_.empty()) return "";
    Frame& f = frames_.back();
    if (f.is_array) return json_pointer_append(f.pointer, std::to_string(f.next_index++));
    return pending_key_;
  }
  // Records where the value that starts now begins, and returns its pointer.
  std::string record_value(size_t offset) {
    std::string pointer = path_for_next_value();
    doc_.value_offsets_[pointer] = offset;
    return pointer;
  }

  // Offset of the next token's first character; moves past the token.
  size_t next_token() {
    auto is_separator = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == ',' || c == ':'; };
    while (cursor_ < text_.size() && is_separator(text_[cursor_])) ++cursor_;
    size_t start = cursor_;
    if (cursor_ >= text_.size()) return start;
    char c = text_[cursor_];
    if (c == '{' || c == '}' || c == '[' || c == ']') {
      ++cursor_;
    } else if (c == '"') {
      ++cursor_;
      while (cursor_ < text_.size() && text_[cursor_] != '"') cursor_ += text_[cursor_] == '\\' ? 2 : 1;
      ++cursor_;
    } else {
      while (cursor_ < text_.size() && !is_separator(text_[cursor_]) && text_[cursor_] != ']' &&
             text_[cursor_] != '}')
        ++cursor_;
    }
    return start;
  }

  JsonDocument& doc_;
  const std::string& text_;
  Diagnostics& diags_;
  nlohmann::detail::json_sax_dom_parser<nlohmann::json> builder_;
  std::vector<Frame> frames_;
  std::string pending_key_;
  size_t cursor_ = 0;
  bool duplicate_ = false;
};

bool JsonDocument::parse(const std::string& text, const std::string& file, Diagnostics& diags) {
  file_ = file;
  text_ = text;
  root_ = nlohmann::json();
  value_offsets_.clear();
  key_offsets_.clear();
  PositionRecorder recorder(*this, text_, diags);
  bool ok = nlohmann::json::sax_parse(text_, &recorder, nlohmann::json::input_format_t::json, true);
  return ok && !recorder.duplicate_key_found();
}

SourcePos JsonDocument::offset_to_pos(size_t offset) const {
  SourcePos pos{1, 1};
  for (size_t i = 0; i < offset && i < text_.size(); ++i) {
    if (text_[i] == '\n') {
      ++pos.line;
      pos.col = 1;
    } else if ((static_cast<unsigned char>(text_[i]) & 0xC0) != 0x80) {
      ++pos.col;  // count code points, not UTF-8 continuation bytes
    }
  }
  return pos;
}

SourcePos JsonDocument::value_pos(const std::string& pointer) const {
  std::string p = pointer;
  while (true) {
    auto it = value_offsets_.find(p);
    if (it != value_offsets_.end()) return offset_to_pos(it->second);
    if (p.empty()) return {1, 1};
    p = p.substr(0, p.rfind('/'));
  }
}

SourcePos JsonDocument::key_pos(const std::string& pointer) const {
  auto it = key_offsets_.find(pointer);
  if (it != key_offsets_.end()) return offset_to_pos(it->second);
  return value_pos(pointer);
}

}  // namespace toonc
