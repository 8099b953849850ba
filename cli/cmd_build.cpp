// `toonc build PRESET... -o DIR [--depfile F]` and `toonc check PRESET... [--against DIR]`.
#include <algorithm>
#include <iostream>

#include "build_options.h"
#include "build_speed_options.h"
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
  BuildSpeedArgs speed;  // -j, --cost, --force (build_speed_options.h)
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
  std::string error;
  if (!write_file_text(path, make_depfile(outputs, inputs), &error)) return "cannot write the depfile: " + error;
  return "";
}

// The shader and material files: not the textures, the .uid sidecars or the manifest.
size_t validated_file_count(const BuildResult& r) {
  size_t n = 0;
  for (const auto& f : r.files) n += f.kind != "uid";
  return n;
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
  apply_build_speed_options(args.speed, write, *options);  // -j, --cost
  if (!args.against.empty()) options->textures = true;   // compared byte for byte with DIR's
  // `check --against DIR` builds as if into DIR, so messages and folders match what is there.
  const std::string out_dir = write ? args.build.out_dir : args.against;
  // A depfile names every output and input of each preset, which an up-to-date preset (read, not
  // compiled) does not know: with --depfile every preset is compiled (unchanged files are still
  // left alone by the writer).
  IncrementalBuild incremental(args.build.out_dir, write, args.speed.force || !args.depfile.empty());
  if (!incremental.error().empty()) {
    if (global.sarif()) std::cout << sarif_log({}, kInternalError, incremental.error()) << "\n";
    else if (global.json) std::cout << error_report(kInternalError, incremental.error(), {}) << "\n";
    else std::cerr << "toonc: error: " << printable_text(incremental.error()) << "\n";
    return kInternalError;
  }
  RunOptions run_options{args.build.folder_name, global.show_progress(), incremental.up_to_date_check()};
  auto runs = compile_presets(args.build.presets, *options, out_dir, run_options);
  int code = exit_code_for(runs);
  std::string write_error;
  std::vector<const BuildResult*> results;
  for (const auto& r : runs) results.push_back(&r.result);
  if (write && code == kOk) {
    write_error = incremental.write(runs);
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
    std::cout << json_report(runs, code, write ? args.build.out_dir : "", write_error, differences, incremental.warnings())
              << "\n";
  } else {
    print_diagnostics(runs);
    std::cerr << differences.format();
    for (const auto& w : incremental.warnings()) std::cerr << "toonc: warning: " << printable_text(w) << "\n";
    if (!write_error.empty()) std::cerr << "toonc: error: " << printable_text(write_error) << "\n";
    for (const auto& r : runs) {
      if (code != kOk) break;
      if (r.up_to_date) std::cout << "up to date " << args.build.out_dir << "/" << r.result.folder << "/\n";
      else
        std::cout << (write ? "wrote " + args.build.out_dir + "/" + r.result.folder + "/" : "ok " + r.preset_path) << " ("
                  << validated_file_count(r.result) << " files validated)\n";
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
  add_build_speed_options(cmd, args->speed, true);
  cmd->add_option("-o,--out", args->build.out_dir, "Output folder")->capture_default_str();
  cmd->add_option("--depfile", args->depfile,
                  "Also write a Make-syntax depfile naming every input read (preset, hatch texture, scene) for Ninja/Make/CMake");
  return [args, &global] { return run_build(*args, global, true); };
});

CommandRegistrar check_command(20, [](CLI::App& app, const GlobalOptions& global) -> CommandRun {
  auto args = std::make_shared<BuildCommandArgs>();
  auto* cmd = app.add_subcommand("check", "Emit and validate every shader of each preset, writing nothing");
  add_build_options(cmd, args->build);
  add_build_speed_options(cmd, args->speed, false);
  cmd->add_option("--against", args->against,
                  "Also compare with the outputs committed in DIR: exit 7 naming each stale, hand-edited, missing or extra file")
      ->check(CLI::ExistingDirectory);
  return [args, &global] { return run_build(*args, global, false); };
});

}  // namespace
}  // namespace toonc::cli
