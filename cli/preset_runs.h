// What `build` and `check` share: compile each preset, print diagnostics (or a JSON report),
// and choose the exit code. Printing lives here; all compiling is in lib/pipeline/pipeline.h.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/pipeline.h"

namespace toonc::cli {

struct PresetRun {
  std::string preset_path;
  BuildResult result;        // up to date: only the preset read (no files, no manifest)
  bool up_to_date = false;   // its folder already holds this build: nothing compiled
};

// Compiles each preset on worker threads (-j). With `up_to_date`, a preset it accepts (asked
// after reading the preset, with its inputs' fingerprint) is not compiled.
std::vector<PresetRun> compile_presets(const std::vector<std::string>& paths, const BuildOptions& options,
                                       const std::string& out_dir,
                                       const std::function<bool(const BuildResult&)>& up_to_date = {});

// kOk, kBadPreset or kValidationFailed, from the worst preset.
int exit_code_for(const std::vector<PresetRun>& runs);

void print_diagnostics(const std::vector<PresetRun>& runs);
std::string json_report(const std::vector<PresetRun>& runs, int exit_code, const std::string& out_dir,
                        const std::string& extra_error, const std::vector<std::string>& warnings = {});

// Diagnostics as a JSON array of {file, line, col, severity, message}, for --json reports.
nlohmann::ordered_json diagnostics_json(const Diagnostics& diags);

std::set<Target> parse_targets(const std::vector<std::string>& names);

}  // namespace toonc::cli
