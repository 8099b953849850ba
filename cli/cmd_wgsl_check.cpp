// `toonc wgsl-check PRESET... [--json]`: every emitted WGSL module of every preset, compiled by
// Tint (Chromium's WebGPU, headless) in one browser boot. The work is in lib/wgsl_check/; this
// file parses arguments and prints.
#include <stdlib.h>

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command_registry.h"
#include "exit_codes.h"
#include "preset_runs.h"
#include "wgsl_check/wgsl_check.h"

namespace toonc::cli {
namespace {
namespace fs = std::filesystem;
namespace ge = toonc::godot_engine;

struct WgslCheckArgs {
  std::vector<std::string> presets;
  std::string engine_dir;
  std::string work_dir;
  int timeout_s = 0;
  bool json = false;
};

std::string make_work_dir(const std::string& requested, bool* temporary) {
  *temporary = requested.empty();
  if (!*temporary) {
    std::error_code ec;
    fs::create_directories(requested, ec);
    return requested;
  }
  std::string tmpl = (fs::temp_directory_path() / "toonc-wgsl-check-XXXXXX").string();
  return mkdtemp(tmpl.data()) ? tmpl : std::string();
}

int run_wgsl_check(const WgslCheckArgs& args, const GlobalOptions& global) {
  const bool json = args.json || global.json;
  BuildOptions options;
  options.targets = {Target::Wgsl};
  auto runs = compile_presets(args.presets, options, "");
  Diagnostics diags;
  for (const auto& r : runs) diags.append(r.result.diagnostics);
  int code = exit_code_for(runs);
  auto report = [&](const std::string& error, const wgsl_check::WgslRun* run) {
    if (!json) {
      std::cerr << diags.format();
      if (!error.empty()) std::cerr << "toonc: error: " << error << "\n";
      if (run && run->booted)
        std::cout << "Tint (Chromium WebGPU, " << run->adapter << "): " << run->answered.size() << " WGSL modules, "
                  << run->diagnostics.error_count() << " errors; whole check " << run->wall_ms << " ms\n";
      return code;
    }
    nlohmann::ordered_json j;
    j["ok"] = code == kOk;
    j["exit_code"] = code;
    if (!error.empty()) j["error"] = error;
    j["compiler"] = {{"name", "Tint (Chromium WebGPU, headless)"}, {"adapter", run ? run->adapter : ""}};
    if (run) j["files"] = run->answered;
    j["diagnostics"] = diagnostics_json(diags);
    std::cout << dump_report(j);
    return code;
  };
  if (code == kBadPreset) return report("nothing checked", nullptr);

  ge::EngineLocation engine;
  std::string missing;
  if (!ge::locate_engine(ge::harness_search_dirs(args.engine_dir), &engine, &missing)) {
    code = kEnvironmentMissing;
    return report(missing, nullptr);
  }
  bool temporary = false;
  std::string work = make_work_dir(args.work_dir, &temporary);
  if (work.empty()) {
    code = kInternalError;
    return report("cannot create a temporary folder", nullptr);
  }
  std::vector<const BuildResult*> results;
  for (const auto& r : runs) results.push_back(&r.result);
  wgsl_check::WgslRun run = wgsl_check::check_wgsl_shaders(results, engine, work, args.timeout_s);
  if (temporary) {
    std::error_code ec;
    fs::remove_all(work, ec);
  }
  diags.append(run.diagnostics);
  if (!run.error.empty()) code = run.environment_missing ? kEnvironmentMissing : kInternalError;
  else if (run.diagnostics.has_errors()) code = kValidationFailed;
  return report(run.error, &run);
}

CommandRegistrar wgsl_check_command(46, [](CLI::App& app, const GlobalOptions& global) -> CommandRun {
  auto args = std::make_shared<WgslCheckArgs>();
  auto* cmd = app.add_subcommand(
      "wgsl-check",
      "Compile every emitted WGSL module of each preset with Tint (Chromium's WebGPU, headless; install it with "
      "scripts/install-godot-check.sh). Any Tint error or warning fails");
  cmd->add_option("presets", args->presets, "Preset files (JSON)")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--json", args->json, "Print a machine-readable JSON report on stdout");
  cmd->add_option("--engine-dir", args->engine_dir,
                  "The installed harness (default: $TOONC_GODOT_CHECK_DIR, else godot-check/ beside toonc)");
  cmd->add_option("--work-dir", args->work_dir,
                  "Write the modules the compiler reads here and keep them (default: a temporary folder)");
  cmd->add_option("--timeout", args->timeout_s, "Seconds for the whole run (default: 60 + 5 per file)")
      ->check(CLI::PositiveNumber);
  return [args, &global] { return run_wgsl_check(*args, global); };
});

}  // namespace
}  // namespace toonc::cli
