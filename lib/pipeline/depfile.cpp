#include "pipeline/depfile.h"

#include "pipeline/build_inputs.h"

namespace toonc {
namespace {

// Make's rules: a space or `#` is escaped with a backslash, `$` doubled; a backslash before one
// of those is doubled first (GNU make, and what Ninja's depfile parser undoes).
std::string escape_make_path(const std::string& path) {
  std::string out;
  for (size_t i = 0; i < path.size(); ++i) {
    char c = path[i];
    if (c == ' ' || c == '#') {
      for (size_t j = i; j > 0 && path[j - 1] == '\\'; --j) out += '\\';
      out += '\\';
      out += c;
    } else if (c == '$') {
      out += "$$";
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> build_inputs(const BuildResult& r, const std::string& preset_path) {
  std::vector<std::string> inputs{preset_path};
  // The same list the incremental build fingerprints (pipeline/build_inputs.h).
  for (const auto& path : preset_referenced_files(r.style)) inputs.push_back(path);
  if (!r.plan.scene.source_file.empty()) inputs.push_back(r.plan.scene.source_file);
  return inputs;
}

std::string make_depfile(const std::vector<std::string>& targets, const std::vector<std::string>& inputs) {
  std::string out;
  for (size_t i = 0; i < targets.size(); ++i) out += (i ? " \\\n  " : "") + escape_make_path(targets[i]);
  out += ":";
  for (const auto& in : inputs) out += " \\\n  " + escape_make_path(in);
  out += "\n";
  return out;
}

}  // namespace toonc
