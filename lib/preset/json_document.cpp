#include "preset/json_document.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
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
  bool limit_hit() const { return limit_hit_; }

  bool null() override { record_value(next_token()); return !limit_hit_ && builder_.null(); }
  bool boolean(bool v) override { record_value(next_token()); return !limit_hit_ && builder_.boolean(v); }
  bool number_integer(number_integer_t v) override { record_value(next_token()); return !limit_hit_ && builder_.number_integer(v); }
  bool number_unsigned(number_unsigned_t v) override { record_value(next_token()); return !limit_hit_ && builder_.number_unsigned(v); }
  bool number_float(number_float_t v, const string_t& s) override { record_value(next_token()); return !limit_hit_ && builder_.number_float(v, s); }
  bool string(string_t& v) override { record_value(next_token()); return !limit_hit_ && builder_.string(v); }
  bool binary(binary_t& v) override { record_value(next_token()); return !limit_hit_ && builder_.binary(v); }

  bool start_object(std::size_t n) override {
    size_t at = next_token();
    if (!open_level(at)) return false;
    frames_.push_back({record_value(at), false, 0, {}});
    return !limit_hit_ && builder_.start_object(n);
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
    if (!count(at, pending_key_.size())) return false;
    return builder_.key(k);
  }
  bool end_object() override { next_token(); frames_.pop_back(); return builder_.end_object(); }
  bool start_array(std::size_t n) override {
    size_t at = next_token();
    if (!open_level(at)) return false;
    frames_.push_back({record_value(at), true, 0, {}});
    return !limit_hit_ && builder_.start_array(n);
  }
  bool end_array() override { next_token(); frames_.pop_back(); return builder_.end_array(); }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) override {
    std::string reason = syntax_error_reason(ex.what());
    size_t at = offending_offset(position, reason);
    bool literal = reason.rfind("invalid literal", 0) == 0 || reason.rfind("invalid number", 0) == 0 ||
                   reason.find("number overflow") != std::string::npos;
    if (literal && at < text_.size()) {
      at = literal_start(at);
      std::string token = literal_at(at);
      reason = reason.find("number overflow") != std::string::npos
                   ? "the number " + token + " is too large (beyond a double's range)"
                   : insert_token(reason, token);
    }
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
    count(offset, pointer.size());
    return pointer;
  }

  // Counts one more value (or key) and the pointer bytes kept for it; past a bound, reports at
  // `offset` and stops the parse. The pointer bound matters for long keys nested deep.
  bool count(size_t offset, size_t pointer_bytes) {
    if (limit_hit_) return false;
    ++values_;
    pointer_bytes_ += pointer_bytes;
    if (values_ > kMaxJsonValues) {
      limit(offset, "the document holds more than " + std::to_string(kMaxJsonValues) +
                        " values; a preset or scene needs a few hundred");
    } else if (pointer_bytes_ > kMaxPointerBytes) {
      limit(offset, "the document's keys are too long and too deeply nested (more than " +
                        std::to_string(kMaxPointerBytes >> 20) + " MiB of key paths)");
    }
    return !limit_hit_;
  }
  bool open_level(size_t offset) {
    if (frames_.size() >= static_cast<size_t>(kMaxJsonDepth))
      limit(offset, "nesting deeper than " + std::to_string(kMaxJsonDepth) + " levels; a preset or scene nests 5");
    return !limit_hit_;
  }
  void limit(size_t offset, const std::string& message) {
    diags_.error(doc_.file_, doc_.offset_to_pos(offset), message);
    limit_hit_ = true;
  }

  // Where a syntax error points. nlohmann's `position` is just past the character that broke
  // the parse; its own "last read" text is not used (for literals it starts at the previous
  // token). Points at the end when the text ran out, at an unexpected string's opening quote.
  size_t offending_offset(size_t position, const std::string& reason) const {
    bool ran_out = reason.find("unexpected end of input") != std::string::npos;
    if (ran_out) return text_.size();
    size_t at = std::min(position > 0 ? position - 1 : 0, text_.size());
    if (at == text_.size() && at > 0) --at;  // the lexer read past the last byte
    if (reason.rfind("unexpected string literal", 0) == 0 && at < text_.size() && text_[at] == '"') {
      while (at > 0 && !(text_[at - 1] == '"' && (at < 2 || text_[at - 2] != '\\'))) --at;
      if (at > 0) --at;
    }
    return at;
  }
  bool literal_char(size_t i) const {
    unsigned char c = static_cast<unsigned char>(text_[i]);
    return std::isalnum(c) || c == '+' || c == '-' || c == '.';
  }
  // The first character of the literal or number that contains (or just precedes) `at`: the
  // `t` of `tru}`, the `1` of `1e400`.
  size_t literal_start(size_t at) const {
    if (at > 0 && !literal_char(at) && literal_char(at - 1)) --at;
    while (at > 0 && literal_char(at - 1)) --at;
    return at;
  }
  // The literal that starts at `at` (at most 40 bytes; at least the one byte there).
  std::string literal_at(size_t at) const {
    size_t end = at;
    while (end < text_.size() && end - at < 40 && literal_char(end)) ++end;
    return text_.substr(at, std::max<size_t>(end - at, 1));
  }

  // nlohmann's message without its internal id, its position (ours is better) and its "last
  // read" text: "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error
  // while parsing value - invalid literal; last read: 'tru}'" becomes "invalid literal (while
  // parsing value)".
  static std::string syntax_error_reason(std::string what) {
    size_t id_end = what.find("] ");
    if (what.rfind("[json.exception.", 0) == 0 && id_end != std::string::npos) what = what.substr(id_end + 2);
    size_t column = what.find(", column ");
    if (what.rfind("parse error", 0) == 0 && column != std::string::npos) {
      size_t colon = what.find(": ", column);
      if (colon != std::string::npos) what = what.substr(colon + 2);
    }
    if (what.rfind("syntax error ", 0) == 0) what = what.substr(13);
    const std::string last_read = "; last read: '";
    size_t lr = what.find(last_read);
    if (lr != std::string::npos) {
      size_t close = what.find("'; ", lr + last_read.size());
      what.erase(lr, close == std::string::npos ? std::string::npos : close + 1 - lr);
    }
    size_t dash = what.find(" - ");
    if (dash == std::string::npos) return what;
    return what.substr(dash + 3) + " (" + what.substr(0, dash) + ")";
  }
  // "invalid literal (while parsing value)" -> "invalid literal `tru` (while parsing value)".
  static std::string insert_token(const std::string& reason, const std::string& token) {
    size_t cut = reason.find_first_of(";(");
    if (cut == std::string::npos) return reason + " `" + token + "`";
    size_t at = cut > 0 && reason[cut - 1] == ' ' ? cut - 1 : cut;
    return reason.substr(0, at) + " `" + token + "`" + reason.substr(at);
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
  bool limit_hit_ = false;
  size_t values_ = 0;
  size_t pointer_bytes_ = 0;
  static constexpr size_t kMaxPointerBytes = 64u << 20;

 public:
  void start_at(size_t offset) { cursor_ = offset; }
};

bool JsonDocument::parse(const std::string& text, const std::string& file, Diagnostics& diags) {
  file_ = file;
  text_ = text;
  root_ = nlohmann::json();
  value_offsets_.clear();
  key_offsets_.clear();
  bom_ = text_.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
  index_lines();
  // nlohmann reads a NUL byte as the end of the text and would ignore what follows it; a JSON
  // text has no NUL byte anywhere (inside a string it must be written \u0000).
  size_t nul = text_.find('\0');
  if (nul != std::string::npos) {
    diags.error(file_, offset_to_pos(nul), "invalid JSON: a NUL byte (a JSON text has none; write \\u0000 inside a string)");
    return false;
  }
  PositionRecorder recorder(*this, text_, diags);
  recorder.start_at(bom_);  // nlohmann skips the byte order mark itself
  bool ok = nlohmann::json::sax_parse(text_, &recorder, nlohmann::json::input_format_t::json, true);
  return ok && !recorder.duplicate_key_found() && !recorder.limit_hit();
}

void JsonDocument::index_lines() {
  line_starts_.assign(1, 0);
  continuation_checkpoints_.clear();
  uint32_t continuation = 0;
  for (size_t i = 0; i < text_.size(); ++i) {
    if (i % 256 == 0) continuation_checkpoints_.push_back(continuation);
    unsigned char c = static_cast<unsigned char>(text_[i]);
    if (c == '\n') line_starts_.push_back(i + 1);
    if ((c & 0xC0) == 0x80) ++continuation;
  }
  continuation_checkpoints_.push_back(continuation);
}

// UTF-8 continuation bytes in text_[0, offset): a checkpoint plus at most 255 bytes.
size_t JsonDocument::continuation_bytes_before(size_t offset) const {
  size_t block = offset / 256;
  size_t n = continuation_checkpoints_[std::min(block, continuation_checkpoints_.size() - 1)];
  for (size_t i = block * 256; i < offset; ++i) n += (static_cast<unsigned char>(text_[i]) & 0xC0) == 0x80;
  return n;
}

SourcePos JsonDocument::offset_to_pos(size_t offset) const {
  if (line_starts_.empty()) return {1, 1};
  offset = std::min(offset, text_.size());
  size_t line = static_cast<size_t>(std::upper_bound(line_starts_.begin(), line_starts_.end(), offset) -
                                    line_starts_.begin()) - 1;
  size_t start = line == 0 ? std::min(bom_, offset) : line_starts_[line];  // the BOM is no column
  // Columns count code points, not UTF-8 continuation bytes.
  size_t col = 1 + (offset - start) - (continuation_bytes_before(offset) - continuation_bytes_before(start));
  return {static_cast<int>(std::min<size_t>(line + 1, INT32_MAX)), static_cast<int>(std::min<size_t>(col, INT32_MAX))};
}

std::string JsonDocument::value_source(const std::string& pointer) const {
  auto it = value_offsets_.find(pointer);
  if (it == value_offsets_.end()) return "";
  size_t start = it->second, end = start;
  if (end < text_.size() && text_[end] == '"') {
    for (++end; end < text_.size() && text_[end] != '"'; end += text_[end] == '\\' ? 2 : 1) {}
    end = std::min(end + 1, text_.size());
  } else {
    auto stops = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == ',' || c == ':' || c == ']' || c == '}'; };
    while (end < text_.size() && !stops(text_[end])) ++end;
  }
  return text_.substr(start, std::min<size_t>(end - start, 200));  // a message quotes at most 200 bytes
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
