#include "preset_runs.h"

#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "exit_codes.h"
#include "preset/preset_schema.h"

namespace toonc::cli {

std::vector<PresetRun> compile_presets(const std::vector<std::string>& paths, const BuildOptions& options,
                                       const std::string& out_dir) {
  std::vector<PresetRun> runs;
  std::map<std::string, std::string> seen;  // preset name -> first path
  for (const auto& path : paths) {
    if (is_toonc_schema_file(path)) {  // kept beside the presets for editors (docs/preset.md), so looks/*.json has it
      std::cerr << "note: " << path << " is a toonc JSON Schema, not a preset; skipped\n";
      continue;
    }
    BuildOptions o = options;
    o.output_dir = out_dir;  // messages name the emitted files where they would be written
    PresetRun run{path, compile_preset_file(path, o)};
    if (run.result.preset_ok) {
      auto [it, fresh] = seen.emplace(run.result.style.name, path);
      if (!fresh) {
        run.result.preset_ok = false;
        run.result.diagnostics.error(path, {}, "preset name `" + run.result.style.name + "` is also used by " +
                                                   it->second + "; each preset needs its own output folder");
      }
    }
    runs.push_back(std::move(run));
  }
  return runs;
}

int exit_code_for(const std::vector<PresetRun>& runs) {
  int code = kOk;
  for (const auto& r : runs) {
    if (!r.result.preset_ok) return kBadPreset;
    if (!r.result.shaders_ok) code = kValidationFailed;
  }
  return code;
}

void print_diagnostics(const std::vector<PresetRun>& runs) {
  for (const auto& r : runs) std::cerr << r.result.diagnostics.format();
}

nlohmann::ordered_json diagnostics_json(const Diagnostics& diags) {
  auto out = nlohmann::ordered_json::array();
  for (const auto& d : diags.all()) {
    out.push_back({{"file", d.file}, {"line", d.pos.line}, {"col", d.pos.col},
                   {"severity", severity_name(d.severity)}, {"message", d.message}});
  }
  return out;
}

std::string json_report(const std::vector<PresetRun>& runs, int exit_code, const std::string& out_dir,
                        const std::string& extra_error) {
  nlohmann::ordered_json report;
  report["ok"] = exit_code == kOk;
  report["exit_code"] = exit_code;
  if (!extra_error.empty()) report["error"] = extra_error;
  nlohmann::ordered_json presets = nlohmann::ordered_json::array();
  for (const auto& r : runs) {
    nlohmann::ordered_json p;
    p["preset"] = r.preset_path;
    p["name"] = r.result.style.name;
    p["preset_ok"] = r.result.preset_ok;
    p["shaders_ok"] = r.result.shaders_ok;
    if (!out_dir.empty() && exit_code == 0) p["output"] = out_dir + "/" + r.result.style.name;
    nlohmann::ordered_json files = nlohmann::ordered_json::array();
    for (const auto& f : r.result.files) files.push_back({{"path", f.path}, {"valid", f.valid}});
    p["files"] = files;
    p["diagnostics"] = diagnostics_json(r.result.diagnostics);
    presets.push_back(p);
  }
  report["presets"] = presets;
  return report.dump(2);
}

std::set<Target> parse_targets(const std::vector<std::string>& names) {
  if (names.empty()) return {Target::Godot, Target::Glsl, Target::Hlsl};
  std::set<Target> out;
  for (const auto& n : names) out.insert(n == "godot" ? Target::Godot : n == "glsl" ? Target::Glsl : Target::Hlsl);
  return out;
}

}  // namespace toonc::cli
