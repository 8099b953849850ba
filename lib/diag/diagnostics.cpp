#include "diag/diagnostics.h"

#include <algorithm>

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
