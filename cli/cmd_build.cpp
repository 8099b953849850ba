// `toonc build PRESET... -o DIR [--depfile F]` and `toonc check PRESET... [--against DIR]`.
#include <algorithm>
#include <iostream>

#include "build_options.h"
#include "command_registry.h"
#include "diagnostics_format.h"
#include "exit_codes.h"
#include "io/file_io.h"
#include "pipeline/depfile.h"
#include "pipeline/output_writer.h"
#include "preset_runs.h"
#include "stale_outputs.h"

namespace toonc::cli {
namespace {

struct BuildCommandArgs {
  BuildArgs build;
  std::string depfile;  // build: write a Make-syntax depfile here
  std::string against;  // check: compare with the outputs committed in this folder
};

// The depfile of this run: every file written (each preset's outputs) depends on every file
// read. One rule for the run, as `glslc -MD` writes one per compile.
std::string write_depfile(const std::vector<PresetRun>& runs, const std::string& out_dir, const std::string& path) {
  std::vector<std::string> outputs, inputs;
  for (const auto& r : runs) {
    for (const auto& f : output_files(r.result)) outputs.push_back(out_dir + "/" + r.result.folder + "/" + f);
    for (const auto& in : build_inputs(r.result, r.preset_path))  // once each: the scene is shared
      if (std::find(inputs.begin(), inputs.end(), in) == inputs.end()) inputs.push_back(in);
  }
  if (!write_file_text(path, make_depfile(outputs, inputs))) return "cannot write the depfile " + path;
  return "";
}

int run_build(const BuildCommandArgs& args, const GlobalOptions& global, bool write) {
  Diagnostics scene_diags;
  auto options = make_build_options(args.build, &scene_diags);
  if (!options) {
    if (global.sarif()) std::cout << sarif_log(scene_diags.all(), kBadPreset) << "\n";
    else if (global.json) std::cout << error_report(kBadPreset, "", scene_diags) << "\n";
    else std::cerr << scene_diags.format() << "toonc: nothing written\n";
    return kBadPreset;
  }
  options->measure_cost = true;  // the manifest's per-stage `cost`
  // `check --against DIR` builds as if into DIR, so messages and folders match what is there.
  const std::string out_dir = write ? args.build.out_dir : args.against;
  RunOptions run_options{args.build.folder_name, global.show_progress()};
  auto runs = compile_presets(args.build.presets, *options, out_dir, run_options);
  int code = exit_code_for(runs);
  std::string write_error;
  std::vector<const BuildResult*> results;
  for (const auto& r : runs) results.push_back(&r.result);
  if (write && code == kOk) {
    write_error = write_outputs(results, args.build.out_dir);
    if (write_error.empty() && !args.depfile.empty()) write_error = write_depfile(runs, args.build.out_dir, args.depfile);
    if (!write_error.empty()) code = kInternalError;
  }
  Diagnostics differences;
  if (!args.against.empty() && code == kOk && compare_with_committed(results, args.against, &differences) > 0)
    code = kOutputsDiffer;
  if (global.sarif()) {
    std::vector<Diagnostic> all = collect_diagnostics(runs);
    all.insert(all.end(), differences.all().begin(), differences.all().end());
    std::cout << sarif_log(all, code, write_error) << "\n";
  } else if (global.json) {
    std::cout << json_report(runs, code, write ? args.build.out_dir : "", write_error, differences) << "\n";
  } else {
    print_diagnostics(runs);
    std::cerr << differences.format();
    if (!write_error.empty()) std::cerr << "toonc: error: " << printable_text(write_error) << "\n";
    for (const auto& r : runs) {
      if (code != kOk) break;
      std::cout << (write ? "wrote " + args.build.out_dir + "/" + r.result.folder + "/" : "ok " + r.preset_path) << " ("
                << r.result.files.size() << " files validated)\n";
    }
    if (code == kOutputsDiffer)
      std::cerr << "toonc: " << differences.all().size() << " committed file(s) in " << args.against
                << " differ from what toonc builds; run `toonc build` and commit\n";
    if (write && (code == kBadPreset || code == kValidationFailed)) std::cerr << "toonc: nothing written\n";
  }
  return code;
}

CommandRegistrar build_command(10, [](CLI::App& app, const GlobalOptions& global) -> CommandRun {
  auto args = std::make_shared<BuildCommandArgs>();
  auto* cmd = app.add_subcommand("build", "Emit and validate shaders for each preset into DIR/<preset name>/");
  add_build_options(cmd, args->build);
  cmd->add_option("-o,--out", args->build.out_dir, "Output folder")->capture_default_str();
  cmd->add_option("--depfile", args->depfile,
                  "Also write a Make-syntax depfile naming every input read (preset, hatch texture, scene) for Ninja/Make/CMake");
  return [args, &global] { return run_build(*args, global, true); };
});

CommandRegistrar check_command(20, [](CLI::App& app, const GlobalOptions& global) -> CommandRun {
  auto args = std::make_shared<BuildCommandArgs>();
  auto* cmd = app.add_subcommand("check", "Emit and validate every shader of each preset, writing nothing");
  add_build_options(cmd, args->build);
  cmd->add_option("--against", args->against,
                  "Also compare with the outputs committed in DIR: exit 7 naming each stale, hand-edited, missing or extra file")
      ->check(CLI::ExistingDirectory);
  return [args, &global] { return run_build(*args, global, false); };
});

}  // namespace
}  // namespace toonc::cli
