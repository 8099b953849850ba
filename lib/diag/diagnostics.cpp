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
  items_.push_back({Severity::Error, std::move(file), pos, std::move(message)});
}
void Diagnostics::warning(std::string file, SourcePos pos, std::string message) {
  items_.push_back({Severity::Warning, std::move(file), pos, std::move(message)});
}
void Diagnostics::note(std::string file, SourcePos pos, std::string message) {
  items_.push_back({Severity::Note, std::move(file), pos, std::move(message)});
}
void Diagnostics::add(Diagnostic d) { items_.push_back(std::move(d)); }
void Diagnostics::append(const Diagnostics& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

void Diagnostics::set_missing_rules(const std::string& rule) {
  for (auto& d : items_)
    if (d.rule.empty()) d.rule = rule;
}

bool Diagnostics::has_errors() const { return error_count() > 0; }

int Diagnostics::error_count() const {
  return static_cast<int>(std::count_if(items_.begin(), items_.end(),
                                        [](const Diagnostic& d) { return d.severity == Severity::Error; }));
}

std::string Diagnostics::format() const {
  std::string out;
  for (const auto& d : items_) out += format_diagnostic(d) + "\n";
  return out;
}

}  // namespace toonc
