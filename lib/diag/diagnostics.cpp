#include "diag/diagnostics.h"

#include <algorithm>
#include <regex>

namespace toonc {

const char* severity_name(Severity s) {
  switch (s) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    case Severity::Note: return "note";
  }
  return "error";
}

std::string format_diagnostic(const Diagnostic& d) {
  std::string out = d.file;
  if (d.pos.line > 0) {
    out += ":" + std::to_string(d.pos.line) + ":" + std::to_string(std::max(d.pos.col, 1));
  }
  out += ": ";
  out += severity_name(d.severity);
  out += ": ";
  out += d.message;
  return out;
}

namespace {

// Length of the well-formed UTF-8 sequence at `s[i]` (2 to 4 bytes), or 0 when it is not one
// (overlong forms, surrogates and code points above U+10FFFF are not well-formed).
size_t utf8_sequence_length(const std::string& s, size_t i) {
  auto byte = [&](size_t k) { return k < s.size() ? static_cast<unsigned char>(s[k]) : 0u; };
  auto tail = [&](size_t k, unsigned lo = 0x80, unsigned hi = 0xBF) { return byte(k) >= lo && byte(k) <= hi; };
  unsigned c = byte(i);
  if (c >= 0xC2 && c <= 0xDF) return tail(i + 1) ? 2 : 0;
  if (c == 0xE0) return tail(i + 1, 0xA0) && tail(i + 2) ? 3 : 0;
  if (c == 0xED) return tail(i + 1, 0x80, 0x9F) && tail(i + 2) ? 3 : 0;
  if (c >= 0xE1 && c <= 0xEF) return tail(i + 1) && tail(i + 2) ? 3 : 0;
  if (c == 0xF0) return tail(i + 1, 0x90) && tail(i + 2) && tail(i + 3) ? 4 : 0;
  if (c >= 0xF1 && c <= 0xF3) return tail(i + 1) && tail(i + 2) && tail(i + 3) ? 4 : 0;
  if (c == 0xF4) return tail(i + 1, 0x80, 0x8F) && tail(i + 2) && tail(i + 3) ? 4 : 0;
  return 0;
}

void append_hex_escape(std::string& out, unsigned byte) {
  static const char digits[] = "0123456789abcdef";
  out += "\\x";
  out += digits[(byte >> 4) & 0xF];
  out += digits[byte & 0xF];
}

}  // namespace

std::string printable_text(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    unsigned c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7F) {
      out += static_cast<char>(c);
      ++i;
    } else if (c < 0x80 || c == 0x7F) {  // C0 controls and DEL
      if (c == '\n') out += "\\n";
      else if (c == '\t') out += "\\t";
      else if (c == '\r') out += "\\r";
      else if (c == 0) out += "\\0";
      else append_hex_escape(out, c);
      ++i;
    } else if (size_t n = utf8_sequence_length(text, i)) {
      // C1 controls (U+0080..U+009F, e.g. CSI) are escaped like the C0 ones.
      if (n == 2 && c == 0xC2 && static_cast<unsigned char>(text[i + 1]) < 0xA0) {
        append_hex_escape(out, c), append_hex_escape(out, static_cast<unsigned char>(text[i + 1]));
      } else {
        out.append(text, i, n);
      }
      i += n;
    } else {
      append_hex_escape(out, c);
      ++i;
    }
  }
  return out;
}

Diagnostic parse_diagnostic(const std::string& message) {
  static const std::regex re(R"(^(.*?):(\d+):(\d+): (error|warning|note): (.*)$)");
  static const std::regex file_only(R"(^(.*?): (error|warning|note): (.*)$)");
  std::smatch m;
  auto severity = [&](const std::string& s) {
    return s == "error" ? Severity::Error : s == "warning" ? Severity::Warning : Severity::Note;
  };
  if (std::regex_match(message, m, re)) return {severity(m[4]), m[1], {std::stoi(m[2]), std::stoi(m[3])}, m[5], {}};
  if (std::regex_match(message, m, file_only)) return {severity(m[2]), m[1], {}, m[3], {}};
  return {Severity::Error, "", {}, message, {}};
}

void Diagnostics::error(std::string file, SourcePos pos, std::string message) {
  add({Severity::Error, std::move(file), pos, std::move(message)});
}
void Diagnostics::warning(std::string file, SourcePos pos, std::string message) {
  add({Severity::Warning, std::move(file), pos, std::move(message)});
}
void Diagnostics::note(std::string file, SourcePos pos, std::string message) {
  add({Severity::Note, std::move(file), pos, std::move(message)});
}
void Diagnostics::add(Diagnostic d) {
  if (d.severity == Severity::Error && ++errors_ > kErrorLimit) {
    if (left_out_++ == 0) {
      left_out_note_ = items_.size();
      items_.push_back({Severity::Note, printable_text(d.file), {}, "", d.rule});
    }
    items_[left_out_note_].message = std::to_string(left_out_) + " more error" + (left_out_ == 1 ? "" : "s") +
                                     " after the first " + std::to_string(kErrorLimit) + " not shown";
    return;
  }
  // The one place untrusted text enters a message: escape it here, for every renderer.
  d.file = printable_text(d.file);
  d.message = printable_text(d.message);
  items_.push_back(std::move(d));
}
void Diagnostics::append(const Diagnostics& other) {
  for (const auto& d : other.items_) add(d);  // the limit holds for the merged list too
  errors_ += other.left_out_;                  // counted there but not kept: errors all the same
}

void Diagnostics::set_missing_rules(const std::string& rule) {
  for (auto& d : items_)
    if (d.rule.empty()) d.rule = rule;
}

bool Diagnostics::has_errors() const { return error_count() > 0; }

int Diagnostics::error_count() const { return errors_; }

std::string Diagnostics::format() const {
  std::string out;
  for (const auto& d : items_) out += format_diagnostic(d) + "\n";
  return out;
}

}  // namespace toonc
