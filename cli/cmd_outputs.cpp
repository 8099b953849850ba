// `toonc outputs PRESET... [-o DIR] [--update FILE]`: the files `toonc build` with the same
// options would write, one path a line, before building (emitting only, no validation), so a
// build system can declare them (cmake/toonc_add_looks.cmake does).
#include <iostream>

#include "build_options.h"
#include "command_registry.h"
#include "exit_codes.h"
#include "io/file_io.h"
#include "pipeline/output_writer.h"
#include "preset_runs.h"

namespace toonc::cli {
namespace {

struct OutputsArgs {
  BuildArgs build;
  std::string update;  // write the list here, only when it changed
};

int run_outputs(const OutputsArgs& args, const GlobalOptions& global) {
  Diagnostics scene_diags;
  auto options = make_build_options(args.build, &scene_diags);
  if (!options) {
    std::cerr << scene_diags.format();
    return kBadPreset;
  }
  options->validate = false;  // the file set is known from the plan; glslang would only cost time
  auto runs = compile_presets(args.build.presets, *options, args.build.out_dir, {args.build.folder_name, false, {}});
  int code = exit_code_for(runs);
  if (code != kOk) {
    if (global.json) std::cout << json_report(runs, code, "", "") << "\n";
    else print_diagnostics(runs);
    return code;
  }
  std::string list;
  nlohmann::ordered_json paths = nlohmann::ordered_json::array();
  for (const auto& r : runs)
    for (const auto& f : output_files(r.result)) {
      std::string path = args.build.out_dir + "/" + r.result.folder + "/" + f;
      list += path + "\n";
      paths.push_back(path);
    }
  if (!args.update.empty()) {
    std::string old;
    // Left alone when unchanged: a build system that re-configures when it changes (CMake's
    // CMAKE_CONFIGURE_DEPENDS) then does so only when the file set really changed.
    if ((!read_file_text(args.update, &old) || old != list) && !write_file_text(args.update, list)) {
      std::cerr << "toonc: error: cannot write " << args.update << "\n";
      return kInternalError;
    }
    return kOk;
  }
  if (global.json) std::cout << nlohmann::ordered_json{{"ok", true}, {"exit_code", 0}, {"outputs", paths}}.dump(2) << "\n";
  else std::cout << list;
  return kOk;
}

CommandRegistrar outputs_command(15, [](CLI::App& app, const GlobalOptions& global) -> CommandRun {
  auto args = std::make_shared<OutputsArgs>();
  auto* cmd = app.add_subcommand("outputs", "Print the files `build` would write for each preset, one a line, without building");
  add_build_options(cmd, args->build);
  cmd->add_option("-o,--out", args->build.out_dir, "Output folder, as given to build")->capture_default_str();
  cmd->add_option("--update", args->update, "Write the list to FILE instead, and only when it changed");
  return [args, &global] { return run_outputs(*args, global); };
});

}  // namespace
}  // namespace toonc::cli
