// Diagnostics: a list of positioned messages that every stage appends to.
// Printing is `file:line:col: severity: message`, one per line, lower-case message with no
// trailing period (the Tint style). Nothing here decides whether a build stops.
#pragma once

#include <string>
#include <vector>

namespace toonc {

enum class Severity { Error, Warning, Note };

struct SourcePos {
  int line = 0;  // 1-based; 0 means "the whole file"
  int col = 0;   // 1-based
};

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string file;
  SourcePos pos;
  std::string message;
  // A stable id for the check that produced it ("preset", "shader", "godot-lint", ...), for
  // SARIF's ruleId and --json; empty where no stage set one.
  std::string rule;
};

// A runaway input (a megabyte of unknown keys) must neither bury the first errors under
// thousands more nor cost memory and output per error: after kErrorLimit errors one list keeps
// counting errors but stops keeping them, and one note at the end says how many were left out
// (clang's -ferror-limit). Warnings and notes are kept as before.
constexpr int kErrorLimit = 100;

class Diagnostics {
 public:
  void error(std::string file, SourcePos pos, std::string message);
  void warning(std::string file, SourcePos pos, std::string message);
  void note(std::string file, SourcePos pos, std::string message);
  void add(Diagnostic d);  // keeps its severity
  void append(const Diagnostics& other);
  // Gives `rule` to every diagnostic that has none yet (a stage tags what it added).
  void set_missing_rules(const std::string& rule);

  bool has_errors() const;
  int error_count() const;  // every error added, the ones left out past kErrorLimit included
  const std::vector<Diagnostic>& all() const { return items_; }

  // Every diagnostic, one `file:line:col: severity: message` per line.
  std::string format() const;

 private:
  std::vector<Diagnostic> items_;
  int errors_ = 0;                 // errors added (kept or left out)
  int left_out_ = 0;               // errors past kErrorLimit, counted only
  size_t left_out_note_ = 0;       // index in items_ of the note that counts them
};

std::string format_diagnostic(const Diagnostic& d);
// The inverse: a validator's `path:line:col: severity: text` (or `path: severity: text`) back
// into a diagnostic; anything else is an error with no file.
Diagnostic parse_diagnostic(const std::string& message);
const char* severity_name(Severity s);

// `text` made safe to print on one line of a terminal, a CI log or a JSON string: control
// characters (C0, DEL, C1) become `\n`, `\t`, `\r`, `\0` or `\xNN`, and bytes that are not
// valid UTF-8 become `\xNN`; everything else is kept. A backslash is kept as is, so applying it
// twice changes nothing. Every diagnostic passes through it when it is added (Diagnostics::add),
// so no renderer (text, JSON, SARIF) can print a forged `file:1:1: error:` line or a terminal
// escape from a preset's strings; other untrusted text a command prints (file names) uses it too.
std::string printable_text(const std::string& text);

}  // namespace toonc
