// A real Godot 4.6 engine as a checker: runs toonc's node harness (tools/godot-check, installed
// by scripts/install-godot-check.sh) as a subprocess on a set of .gdshader files, in ONE engine
// boot, reads its --json output and maps every message back to the emitted file and line.
//
// The harness runs Godot 4.6's web export (the compatibility renderer, WebGL2) in headless
// Chromium on SwiftShader. Godot's line numbers count every line of the file as written, and the
// files are written byte for byte as emitted, so a Godot line is the emitted file's line.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "diag/diagnostics.h"

namespace toonc::godot_engine {

// What runs the check. Found by locate_engine().
struct EngineLocation {
  std::string node;         // the node executable
  std::string harness_dir;  // holds godot-check, lib/driver.js and node_modules/
  std::string chromium;     // the Chromium the harness will launch
};

// Where the harness is looked for, in order: `explicit_dir` (a command-line option) when not
// empty, then $TOONC_GODOT_CHECK_DIR, then `<folder of the running executable>/godot-check`
// (build/godot-check for build/toonc), then ./build/godot-check.
std::vector<std::string> harness_search_dirs(const std::string& explicit_dir);

// Finds node (on PATH, or $TOONC_NODE), the installed harness and Chromium ($GODOT_CHECK_CHROMIUM,
// /usr/bin/chromium, or chromium / chromium-browser on PATH). On failure returns false and sets
// *missing to one message saying what is missing and how to install it.
bool locate_engine(const std::vector<std::string>& harness_dirs, EngineLocation* out, std::string* missing);

// The install command every "missing" message names.
inline constexpr const char* kInstallHint = "run `bash scripts/install-godot-check.sh`";

// One file for the engine.
struct CheckJob {
  std::string disk_path;     // absolute path of the file the engine reads
  std::string display_path;  // how messages name it, e.g. "anime_cel/godot/toon.gdshader"
  std::vector<std::pair<std::string, std::string>> params;  // uniform name -> value (--param forms)
  std::string screenshot;    // absolute PNG path, or empty for none
};

// A uniform as Godot reported it after loading the shader.
struct EngineUniform {
  std::string name;
  std::string type;  // Godot's name: "float", "color", "sampler2D", ...
};

struct FileResult {
  std::string display_path;
  bool ok = false;                      // Godot compiled (and drew) it with no error
  bool answered = false;                // the harness reported on this file at all
  std::vector<Diagnostic> diagnostics;  // errors and warnings, positioned in display_path
  std::vector<EngineUniform> uniforms;  // as Godot reported them (empty when not answered)
  bool uniforms_reported = false;       // Godot sent its uniform list (onShaderLoaded)
  std::string screenshot;               // the PNG written, or empty
  int ms = 0;                           // time the harness spent on this file
};

struct EngineRun {
  bool booted = false;           // Godot booted and answered (false: see `error`)
  bool environment_missing = false;  // `error` is about a missing or broken environment
  std::string error;             // why there are no results (boot failure, harness crash)
  int harness_exit = -1;         // godot-check's exit status (0 all ok, 1 some error, 2 usage/boot)
  int boot_ms = 0;               // boot of Chromium + Godot, as the harness measured it
  std::string renderer;          // the WebGL renderer string (ANGLE / SwiftShader)
  int wall_ms = 0;               // the whole subprocess, measured here
  std::vector<FileResult> files; // one per job, in job order
  std::string harness_stderr;    // what the harness printed on stderr

  bool all_ok() const;
};

// The --jobs file the harness reads: [{"file", "params": [[name, value]...], "screenshot"}].
std::string jobs_json(const std::vector<CheckJob>& jobs);

// Maps the harness's --json stdout (one JSON object per line: a {"boot": ...} line, then one per
// file) onto `jobs`. `sources[i]` is job i's text (to check the marked line and clamp lines); it
// may be empty. Pure: the unit tests feed it recorded output.
EngineRun parse_harness_output(const std::string& stdout_text, const std::vector<CheckJob>& jobs,
                               const std::vector<std::string>& sources);

// Turns one harness file record (a parsed JSON line, as text) into diagnostics at display_path.
// Exposed for tests.
FileResult map_file_record(const std::string& record_json, const CheckJob& job, const std::string& source);

// Runs `node <harness>/godot-check --json --jobs <work_dir>/jobs.json` and waits (at most
// `timeout_s` seconds, then the whole process group is killed). `sources` as above.
EngineRun run_engine(const EngineLocation& engine, const std::vector<CheckJob>& jobs,
                     const std::vector<std::string>& sources, const std::string& work_dir, int timeout_s);

// One run of a harness script (`node <args>`), stdout and stderr to files, in its own process
// group: at most `timeout_s` seconds, then the whole group (node and its Chromium) is killed.
struct HarnessProcess {
  std::string spawn_error;  // node could not be started
  bool timed_out = false;
  int exit_status = -1;     // 128 + signal when killed
  int wall_ms = 0;
};
HarnessProcess run_harness_process(const EngineLocation& engine, const std::vector<std::string>& harness_args,
                                   const std::string& out_path, const std::string& err_path, int timeout_s);

// Godot's message for a feature only the Forward+ renderer has: the web export cannot check it.
bool is_forward_plus_only_message(const std::string& message);

}  // namespace toonc::godot_engine
