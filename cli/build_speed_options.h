// What makes `build` and `check` fast, kept apart from their other options: -j (presets and
// stages on worker threads), --cost (spirv-opt per stage, only when asked), --force, and the
// incremental build (a preset whose folder already holds this build is not compiled; see
// lib/pipeline/output_writer.h).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "pipeline/output_writer.h"
#include "preset_runs.h"

namespace toonc::cli {

struct BuildSpeedArgs {
  int jobs = 0;        // 0: the machine's cores
  bool cost = false;   // the manifest's per-stage `cost` (spirv-opt -O on every stage)
  bool force = false;  // build: compile and compare every preset, even up-to-date ones
};

void add_build_speed_options(CLI::App* cmd, BuildSpeedArgs& args, bool build);
// Sets the process-wide -j and the options they imply (`check` makes no texture bytes).
void apply_build_speed_options(const BuildSpeedArgs& args, bool write, BuildOptions& options);

// One `build` into DIR: holds DIR's lock from before the first old manifest is read until the
// last file is written, finishes a stopped build's journal, skips up-to-date presets.
class IncrementalBuild {
 public:
  IncrementalBuild(const std::string& out_dir, bool write, bool force);
  const std::string& error() const { return error_; }
  // For compile_presets: null when nothing can be up to date (check, --force, no DIR yet).
  std::function<bool(const BuildResult&)> up_to_date_check();
  // Writes the presets that were compiled; an empty string on success.
  std::string write(const std::vector<PresetRun>& runs);
  const std::vector<std::string>& warnings() const { return summary_.warnings; }

 private:
  std::string out_dir_;
  bool write_ = false, force_ = false;
  std::unique_ptr<OutputLock> lock_;
  std::string error_;
  std::mutex mutex_;
  WriteSummary summary_;
};

}  // namespace toonc::cli
