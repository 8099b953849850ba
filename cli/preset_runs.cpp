#include "preset_runs.h"

#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>

#include "build_options.h"
#include "concurrency/parallel_for.h"
#include "diagnostics_format.h"
#include "exit_codes.h"
#include "pipeline/targets.h"
#include "pipeline/validator_warmup.h"
#include "preset/preset_schema.h"
#include "validate/shader_file_check.h"

namespace toonc::cli {

namespace {

// Reads what decides whether `run` (its preset_path set) must be compiled: false for a toonc
// JSON Schema (skipped), a path that is no preset or gives no folder (an error), and a preset
// whose folder is already up to date. `options` gets the preset's output folder name.
bool needs_compiling(PresetRun& run, BuildOptions& options, const RunOptions& run_options) {
  const std::string& path = run.preset_path;
  if (is_toonc_schema_file(path)) {  // kept beside the presets for editors (docs/preset.md), so looks/*.json has it
    run.skipped = true;
    return false;
  }
  std::string folder_problem;
  options.folder_name = folder_for(run_options.folder_name_mode, path, &folder_problem);
  if (shader_file_kind(path) != ShaderFileKind::Unknown)  // `toonc check toon.frag`
    folder_problem = "this is a shader file, not a preset; check it with `toonc validate " + path + "`";
  if (!folder_problem.empty()) {
    run.result.diagnostics.error(path, {}, folder_problem);
    return false;
  }
  if (run_options.up_to_date) {
    BuildResult probe = read_preset_only(path, options);
    if (probe.preset_ok && run_options.up_to_date(probe)) {
      run.result = std::move(probe);
      run.up_to_date = true;
      return false;
    }
  }
  return true;
}

}  // namespace

std::vector<PresetRun> compile_presets(const std::vector<std::string>& paths, const BuildOptions& options,
                                       const std::string& out_dir, const RunOptions& run_options) {
  std::vector<PresetRun> runs(paths.size());
  std::vector<BuildOptions> preset_options(paths.size(), options);
  std::vector<char> compile(paths.size(), 0);
  std::mutex progress_mutex;
  // Presets compile on worker threads (-j), each into its own slot: the report's order is the
  // command line's at any -j.
  parallel_for(paths.size(), [&](size_t i) {
    runs[i].preset_path = paths[i];
    preset_options[i].output_dir = out_dir;  // messages name the emitted files where they would be written
    compile[i] = needs_compiling(runs[i], preset_options[i], run_options);
    if (run_options.progress && !runs[i].skipped) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      std::cerr << "[" << i + 1 << "/" << paths.size() << "] " << paths[i] << "\n" << std::flush;
    }
  });
  std::vector<size_t> to_compile;
  for (size_t i = 0; i < paths.size(); ++i)
    if (compile[i]) to_compile.push_back(i);
  // Every preset is emitted before any is validated. With a core to spare, glslang's tables
  // (~130 ms under its process-wide lock, pipeline/validator_warmup.h) are the first piece of
  // work, so one worker builds them while the others emit; a no-op build never builds them.
  size_t tables = options.validate && process_jobs() > 1 && !to_compile.empty() ? 1 : 0;
  parallel_for(tables + to_compile.size(), [&](size_t k) {
    if (k < tables) {
      prepare_validators(options.targets);
    } else {
      size_t i = to_compile[k - tables];
      runs[i].result = emit_preset_file(paths[i], preset_options[i]);
    }
  });
  parallel_for(to_compile.size(), [&](size_t k) {
    size_t i = to_compile[k];
    validate_emitted(runs[i].result, paths[i], preset_options[i]);
  });
  // Schema files are noted, in the command line's order, and leave the report.
  for (const auto& run : runs)
    if (run.skipped) std::cerr << "note: " << run.preset_path << " is a toonc JSON Schema, not a preset; skipped\n";
  std::erase_if(runs, [](const PresetRun& run) { return run.skipped; });
  std::map<std::string, std::string> seen;  // output folder -> first path
  for (auto& run : runs) {
    const std::string& path = run.preset_path;
    if (run.result.preset_ok) {
      auto [it, fresh] = seen.emplace(run.result.folder, path);
      if (!fresh) {
        run.result.preset_ok = false;
        std::string what = run_options.folder_name_mode == "file" ? "output folder `" : "preset name `";
        run.result.diagnostics.error(path, {}, what + run.result.folder + "` is also used by " +
                                                   it->second + "; each preset needs its own output folder");
      }
    }
    run.result.diagnostics.set_missing_rules("preset");
  }
  return runs;
}

int exit_code_for(const std::vector<PresetRun>& runs) {
  int code = kOk;
  for (const auto& r : runs) {
    if (!r.result.preset_ok) return kBadPreset;
    if (!r.result.shaders_ok && !r.up_to_date) code = kValidationFailed;
  }
  return code;
}

void print_diagnostics(const std::vector<PresetRun>& runs) {
  for (const auto& r : runs) std::cerr << r.result.diagnostics.format();
}

nlohmann::ordered_json diagnostics_json(const Diagnostics& diags) {
  auto out = nlohmann::ordered_json::array();
  for (const auto& d : diags.all()) {
    nlohmann::ordered_json j = {{"file", printable_text(d.file)}, {"line", d.pos.line}, {"col", d.pos.col},
                                {"severity", severity_name(d.severity)}, {"message", printable_text(d.message)}};
    SourcePos end = diagnostic_end(d);
    if (end.line > 0) {
      j["end_line"] = end.line;
      j["end_col"] = end.col;
    }
    if (!d.rule.empty()) j["rule"] = d.rule;
    out.push_back(j);
  }
  return out;
}

std::vector<Diagnostic> collect_diagnostics(const std::vector<PresetRun>& runs) {
  std::vector<Diagnostic> all;
  for (const auto& r : runs) all.insert(all.end(), r.result.diagnostics.all().begin(), r.result.diagnostics.all().end());
  return all;
}

std::string json_report(const std::vector<PresetRun>& runs, int exit_code, const std::string& out_dir,
                        const std::string& extra_error, const Diagnostics& differences,
                        const std::vector<std::string>& warnings) {
  nlohmann::ordered_json report;
  report["ok"] = exit_code == kOk;
  report["exit_code"] = exit_code;
  if (!extra_error.empty()) report["error"] = printable_text(extra_error);
  if (!warnings.empty()) {
    nlohmann::ordered_json w = nlohmann::ordered_json::array();
    for (const auto& text : warnings) w.push_back(printable_text(text));
    report["warnings"] = w;
  }
  nlohmann::ordered_json presets = nlohmann::ordered_json::array();
  for (const auto& r : runs) {
    nlohmann::ordered_json p;
    p["preset"] = printable_text(r.preset_path);
    p["name"] = r.result.style.name;
    p["preset_ok"] = r.result.preset_ok;
    p["shaders_ok"] = r.result.shaders_ok || r.up_to_date;
    if (r.up_to_date) p["up_to_date"] = true;
    if (!out_dir.empty() && exit_code == 0) p["output"] = printable_text(out_dir + "/" + r.result.folder);
    nlohmann::ordered_json files = nlohmann::ordered_json::array();
    for (const auto& f : r.result.files) files.push_back({{"path", f.path}, {"valid", f.valid}});
    p["files"] = files;
    p["diagnostics"] = diagnostics_json(r.result.diagnostics);
    presets.push_back(p);
  }
  report["presets"] = presets;
  if (!differences.all().empty()) report["differences"] = diagnostics_json(differences);
  return dump_report(report);
}

std::string dump_report(const nlohmann::ordered_json& report) {
  // Every string in a report went through printable_text; `replace` is the guarantee that no
  // byte sequence can make dump() throw and leave --json without its report.
  return report.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

std::string error_report(int exit_code, const std::string& error, const Diagnostics& diags) {
  nlohmann::ordered_json report;
  report["ok"] = false;
  report["exit_code"] = exit_code;
  if (!error.empty()) report["error"] = printable_text(error);
  report["diagnostics"] = diagnostics_json(diags);
  return dump_report(report);
}

std::set<Target> parse_targets(const std::vector<std::string>& names) {
  if (names.empty()) return all_targets();
  std::set<Target> out;
  for (const auto& n : names)
    if (auto target = target_from_name(n)) out.insert(*target);  // cmd_build checks the names
  return out;
}

}  // namespace toonc::cli
