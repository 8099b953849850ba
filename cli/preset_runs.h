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
  bool skipped = false;      // a toonc JSON Schema kept beside the presets: not a preset
};

struct RunOptions {
  std::string folder_name_mode = "name";  // --folder-name: "name" or "file"
  bool progress = false;                  // `[i/N] preset` on stderr as each preset starts
  // Incremental builds: a preset it accepts (asked after reading the preset, with its inputs'
  // fingerprint and its output folder) is not compiled.
  std::function<bool(const BuildResult&)> up_to_date;
};

// Compiles each preset on worker threads (-j); the runs are in `paths` order at any -j.
std::vector<PresetRun> compile_presets(const std::vector<std::string>& paths, const BuildOptions& options,
                                       const std::string& out_dir, const RunOptions& run_options = {});

// kOk, kBadPreset or kValidationFailed, from the worst preset.
int exit_code_for(const std::vector<PresetRun>& runs);

void print_diagnostics(const std::vector<PresetRun>& runs);
// Every run's diagnostics, in run order (for SARIF).
std::vector<Diagnostic> collect_diagnostics(const std::vector<PresetRun>& runs);
// `differences`: what `check --against` found, as the report's top-level "differences".
std::string json_report(const std::vector<PresetRun>& runs, int exit_code, const std::string& out_dir,
                        const std::string& extra_error, const Diagnostics& differences = {},
                        const std::vector<std::string>& warnings = {});

// A --json report of a run that stopped before any preset ran (a bad scene file, an internal
// error): {ok: false, exit_code, error, diagnostics}.
std::string error_report(int exit_code, const std::string& error, const Diagnostics& diags);
// Every --json report is printed through this (2-space indent; never throws on odd bytes).
std::string dump_report(const nlohmann::ordered_json& report);

// Diagnostics as a JSON array of {file, line, col, severity, message}, for --json reports.
nlohmann::ordered_json diagnostics_json(const Diagnostics& diags);

std::set<Target> parse_targets(const std::vector<std::string>& names);

}  // namespace toonc::cli
