#include "diagnostics_format.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <map>
#include <sstream>

#include "io/file_io.h"

namespace toonc::cli {
namespace {

using nlohmann::ordered_json;

// Lines of the files diagnostics name, read once per process.
const std::vector<std::string>* file_lines(const std::string& path) {
  static std::map<std::string, std::vector<std::string>> cache;
  auto it = cache.find(path);
  if (it == cache.end()) {
    std::vector<std::string> lines;
    std::string text;
    if (!path.empty() && read_file_text(path, &text)) {
      std::istringstream in(text);
      for (std::string line; std::getline(in, line);) lines.push_back(line);
    }
    it = cache.emplace(path, std::move(lines)).first;
  }
  return it->second.empty() ? nullptr : &it->second;
}

bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// The index just past the token starting at `at` in `line`, or `at` when none starts there.
size_t token_end(const std::string& line, size_t at) {
  if (at >= line.size()) return at;
  char c = line[at];
  size_t i = at + 1;
  if (c == '"') {  // a JSON string, escapes included
    while (i < line.size() && line[i] != '"') i += line[i] == '\\' ? 2 : 1;
    return std::min(i + 1, line.size());
  }
  if (c == '-' || std::isdigit(static_cast<unsigned char>(c))) {
    while (i < line.size() && (std::isalnum(static_cast<unsigned char>(line[i])) || std::strchr(".+-", line[i]))) ++i;
    return i;
  }
  if (word_char(c)) {
    while (i < line.size() && word_char(line[i])) ++i;
    return i;
  }
  return at + 1;  // one punctuation character: `{`, `[`, `;`
}

// What each rule id means, for SARIF's tool.driver.rules.
const std::map<std::string, std::string>& rule_descriptions() {
  static const std::map<std::string, std::string> rules{
      {"preset", "The style preset reads and checks cleanly (JSON syntax, known fields, types, ranges, files)"},
      {"scene", "The scene description reads and checks cleanly"},
      {"shader", "An emitted GLSL/HLSL stage compiles with glslang, passes spirv-val and matches the plan's interface"},
      {"godot-lint", "An emitted or given .gdshader passes toonc's Godot checks (built-ins, render modes, hints, library)"},
      {"godot-resource", "An emitted .tres has a valid structure and names only emitted resources"},
      {"godot-scene", "An emitted .tscn follows Godot's text scene format"},
      {"godot-engine", "The real Godot 4.6 engine compiles the shader"},
      {"stale-output", "A committed output differs from what toonc builds now from its (changed) inputs"},
      {"hand-edited-output", "A committed output differs from what toonc builds although its inputs are unchanged"},
      {"missing-output", "A file toonc builds is missing from the committed outputs"},
      {"extra-output", "A committed output folder holds a file toonc does not build"},
      {"usage", "The command line is valid"},
  };
  return rules;
}

// A relative path as a URI reference (RFC 3986: unreserved characters and `/` kept), an
// absolute one as a file:// URI.
std::string path_to_uri(const std::string& path) {
  static const char* hex = "0123456789ABCDEF";
  std::string out = !path.empty() && path[0] == '/' ? "file://" : "";
  for (unsigned char c : path) {
    if (std::isalnum(c) || std::strchr("-._~/", c)) {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

}  // namespace

SourcePos diagnostic_end(const Diagnostic& d) {
  if (d.pos.line <= 0) return {};
  const auto* lines = file_lines(d.file);
  if (!lines || d.pos.line > static_cast<int>(lines->size())) return {};
  const std::string& line = (*lines)[d.pos.line - 1];
  size_t start = static_cast<size_t>(std::max(d.pos.col, 1) - 1);
  size_t end = token_end(line, start);
  if (end <= start) return {};
  return {d.pos.line, static_cast<int>(end) + 1};
}

std::string sarif_log(const std::vector<Diagnostic>& diagnostics, int exit_code, const std::string& failure) {
  std::map<std::string, int> rule_index;
  ordered_json rules = ordered_json::array();
  auto index_of = [&](const std::string& id) {
    auto [it, fresh] = rule_index.emplace(id, static_cast<int>(rules.size()));
    if (fresh) {
      auto known = rule_descriptions().find(id);
      ordered_json rule = {{"id", id}};
      if (known != rule_descriptions().end()) rule["shortDescription"] = {{"text", known->second}};
      rules.push_back(rule);
    }
    return it->second;
  };
  ordered_json results = ordered_json::array();
  for (const auto& d : diagnostics) {
    std::string rule = d.rule.empty() ? "toonc" : d.rule;
    // SARIF's levels have toonc's severity names: error, warning, note.
    ordered_json result = {{"ruleId", rule}, {"ruleIndex", index_of(rule)}, {"level", severity_name(d.severity)},
                           {"message", {{"text", d.message}}}};
    if (!d.file.empty()) {
      ordered_json physical = {{"artifactLocation", {{"uri", path_to_uri(d.file)}}}};
      if (d.pos.line > 0) {
        ordered_json region = {{"startLine", d.pos.line}, {"startColumn", std::max(d.pos.col, 1)}};
        SourcePos end = diagnostic_end(d);
        if (end.line > 0) {
          region["endLine"] = end.line;
          region["endColumn"] = end.col;
        }
        physical["region"] = region;
      }
      result["locations"] = ordered_json::array({{{"physicalLocation", physical}}});
    }
    results.push_back(result);
  }
  // Finding problems is a successful run; an internal error or a missing environment is not.
  bool found_or_clean = exit_code == 0 || exit_code == 3 || exit_code == 4 || exit_code == 6;
  ordered_json invocation = {{"executionSuccessful", found_or_clean}, {"exitCode", exit_code}};
  if (!failure.empty()) {
    invocation["executionSuccessful"] = false;
    ordered_json notification = {{"level", "error"}, {"message", {{"text", failure}}}};
    if (exit_code == 2) notification["descriptor"] = {{"id", "usage"}};
    invocation["toolExecutionNotifications"] = ordered_json::array({notification});
  }
  ordered_json driver = {{"name", "toonc"},
                         {"version", TOONC_VERSION},
                         {"semanticVersion", TOONC_VERSION},
                         {"rules", rules}};
  ordered_json log = {{"$schema", "https://json.schemastore.org/sarif-2.1.0.json"},
                      {"version", "2.1.0"},
                      {"runs", ordered_json::array({{{"tool", {{"driver", driver}}},
                                                     {"invocations", ordered_json::array({invocation})},
                                                     {"results", results}}})}};
  return log.dump(2);
}

}  // namespace toonc::cli
