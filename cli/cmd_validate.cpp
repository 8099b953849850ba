// `toonc validate FILE... [--entry NAME:STAGE]... [--godot]`: shader files on disk — emitted
// ones, perhaps edited by hand, or any other — through the validators `build` uses
// (lib/validate/shader_file_check.h); with --godot the .gdshader files also go to the real
// Godot 4.6 engine (lib/godot_engine/), as `toonc godot-check` does for a preset's shaders.
#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "command_registry.h"
#include "diagnostics_format.h"
#include "exit_codes.h"
#include "godot_engine/godot_engine.h"
#include "io/file_io.h"
#include "preset_runs.h"
#include "validate/shader_file_check.h"

namespace toonc::cli {
namespace {
namespace fs = std::filesystem;
namespace ge = toonc::godot_engine;

struct ValidateArgs {
  std::vector<std::string> files;
  std::vector<std::string> entries;  // NAME:STAGE, for HLSL files
  bool godot = false;
};

struct FileReport {
  std::string path;
  int checked = 0;  // stages (GLSL/HLSL) or 1 (Godot)
  bool ok = false;
};

// The real engine on every .gdshader of the run, in one boot; its diagnostics go to *diags.
// Returns kOk, or kEnvironmentMissing with *error saying what is missing.
int run_real_godot(const std::vector<std::string>& godot_files, Diagnostics* diags, std::string* error) {
  ge::EngineLocation engine;
  if (!ge::locate_engine(ge::harness_search_dirs(""), &engine, error)) return kEnvironmentMissing;
  std::vector<ge::CheckJob> jobs;
  std::vector<std::string> sources;
  for (const auto& f : godot_files) {
    jobs.push_back({fs::absolute(f).string(), f, {}, ""});
    std::string text;
    read_file_text(f, &text);
    sources.push_back(text);
  }
  fs::path work = fs::temp_directory_path() / ("toonc-validate-" + std::to_string(::getpid()));
  fs::create_directories(work);
  int timeout = 90 + 30 * static_cast<int>(jobs.size());  // as godot-check's default
  ge::EngineRun run = ge::run_engine(engine, jobs, sources, work.string(), timeout);
  std::error_code ignored;
  fs::remove_all(work, ignored);
  if (!run.booted) {
    *error = run.error;
    return run.environment_missing ? kEnvironmentMissing : kInternalError;
  }
  for (const auto& f : run.files) {
    for (Diagnostic d : f.diagnostics) {
      d.rule = "godot-engine";
      diags->add(d);
    }
    if (!f.answered) diags->error(f.display_path, {}, "the Godot engine did not report on this file");
  }
  return kOk;
}

int run_validate(const ValidateArgs& args, const GlobalOptions& global) {
  std::vector<EntryPoint> entries;
  for (const auto& spec : args.entries) {
    EntryPoint e;
    if (!parse_entry_point(spec, &e)) {
      std::cerr << "toonc: error: --entry " << spec << ": expected NAME:vertex or NAME:pixel\n";
      return kUsageError;
    }
    entries.push_back(e);
  }
  Diagnostics diags;
  std::vector<FileReport> reports;
  std::vector<std::string> godot_files;
  for (const auto& path : args.files) {
    ShaderFileKind kind = shader_file_kind(path);
    if (kind == ShaderFileKind::Unknown) {
      std::cerr << "toonc: error: " << path << ": not a shader file toonc validates (.gdshader, .vert, .frag, .hlsl)\n";
      return kUsageError;
    }
    std::string text;
    FileReport report{path};
    size_t before = diags.error_count();
    if (!read_file_text(path, &text)) diags.error(path, {}, "cannot open the file");
    else report.checked = validate_shader_file(text, path, kind, entries, &diags);
    report.ok = static_cast<size_t>(diags.error_count()) == before;
    if (kind == ShaderFileKind::Godot) godot_files.push_back(path);
    reports.push_back(report);
  }
  int code = diags.has_errors() ? kValidationFailed : kOk;
  std::string engine_error;
  if (args.godot && !godot_files.empty()) {
    size_t before = diags.all().size();
    int engine_code = run_real_godot(godot_files, &diags, &engine_error);
    if (engine_code != kOk) code = engine_code;
    else if (diags.has_errors()) code = kValidationFailed;
    for (size_t i = before; i < diags.all().size(); ++i)
      for (auto& r : reports)
        if (r.path == diags.all()[i].file && diags.all()[i].severity == Severity::Error) r.ok = false;
  }
  if (global.sarif()) {
    std::cout << sarif_log(diags.all(), code, engine_error) << "\n";
  } else if (global.json) {
    nlohmann::ordered_json j = {{"ok", code == kOk}, {"exit_code", code}};
    if (!engine_error.empty()) j["error"] = engine_error;
    auto files = nlohmann::ordered_json::array();
    for (const auto& r : reports) files.push_back({{"path", r.path}, {"valid", r.ok}, {"checked", r.checked}});
    j["files"] = files;
    j["diagnostics"] = diagnostics_json(diags);
    std::cout << j.dump(2) << "\n";
  } else {
    std::cerr << diags.format();
    if (!engine_error.empty()) std::cerr << "toonc: error: " << engine_error << "\n";
    for (const auto& r : reports)
      if (r.ok) std::cout << "ok " << r.path << (args.godot && shader_file_kind(r.path) == ShaderFileKind::Godot ? " (and Godot 4.6)" : "") << "\n";
  }
  return code;
}

CommandRegistrar validate_command(22, [](CLI::App& app, const GlobalOptions& global) -> CommandRun {
  auto args = std::make_shared<ValidateArgs>();
  auto* cmd = app.add_subcommand("validate", "Validate shader files on disk (.gdshader, .vert, .frag, .hlsl), e.g. edited outputs");
  cmd->add_option("files", args->files, "Shader files")->required()->check(CLI::ExistingFile);
  cmd->add_option("--entry", args->entries,
                  "HLSL entry point NAME:vertex or NAME:pixel (repeatable; default: found from the function names)")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_flag("--godot", args->godot, "Also compile each .gdshader with the real Godot 4.6 engine (scripts/install-godot-check.sh)");
  return [args, &global] { return run_validate(*args, global); };
});

}  // namespace
}  // namespace toonc::cli
