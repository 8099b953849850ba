// Every emitted WGSL module of a set of built presets, compiled by Tint, the shader compiler of
// Chromium's WebGPU (Dawn), in one headless browser boot: the node harness
// tools/godot-check/wgsl-check (installed with the Godot check by scripts/install-godot-check.sh)
// runs getCompilationInfo() on each module and makes a render pipeline of each entry-point
// pair. Tint's line and column are the emitted file's own (the file is checked byte for byte as
// emitted), so messages map to `<preset>/wgsl/<file>:line:col`. A warning fails the check as an
// error does; WebGPU unavailable fails it loudly.
#pragma once

#include <string>
#include <vector>

#include "diag/diagnostics.h"
#include "godot_engine/godot_engine.h"
#include "pipeline/pipeline.h"

namespace toonc::wgsl_check {

struct WgslJob {
  std::string disk_path;     // what the harness reads
  std::string display_path;  // how messages name it, e.g. "anime_cel/wgsl/toon.wgsl"
};

struct WgslRun {
  bool booted = false;               // the browser gave a WebGPU device
  bool environment_missing = false;  // `error` is about a missing node, harness, Chromium or WebGPU
  std::string error;                 // why there are no (or not all) results
  std::string adapter;               // WebGPU's adapter, e.g. "google swiftshader"
  int boot_ms = 0, wall_ms = 0;
  std::vector<std::string> answered;  // display paths the harness reported on, in job order
  Diagnostics diagnostics;            // Tint's messages and pipeline errors, positioned
  bool ok() const { return booted && error.empty() && !diagnostics.has_errors(); }
};

// Maps the harness's --json stdout (a {"boot": ...} line, then one object per file) onto `jobs`.
// Pure: the unit tests feed it recorded output. Tint's warnings become errors (the check holds
// every preset to no warning), its infos notes.
WgslRun parse_wgsl_output(const std::string& stdout_text, const std::vector<WgslJob>& jobs);

// Runs `node <harness>/wgsl-check --json <files>` (at most `timeout_s` seconds).
WgslRun run_wgsl_check(const godot_engine::EngineLocation& engine, const std::vector<WgslJob>& jobs,
                       const std::string& work_dir, int timeout_s);

// Writes each result's WGSL files to <work_dir>/<preset>/wgsl/ and checks them all in one boot.
WgslRun check_wgsl_shaders(const std::vector<const BuildResult*>& results, const godot_engine::EngineLocation& engine,
                           const std::string& work_dir, int timeout_s);

}  // namespace toonc::wgsl_check
