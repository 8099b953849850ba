// `toonc build PRESET... -o DIR` and `toonc check PRESET...`.
#include <iostream>

#include "pipeline/output_writer.h"
#include "command_registry.h"
#include "exit_codes.h"
#include "preset_runs.h"
#include "scene/scene_model.h"

namespace toonc::cli {
namespace {

struct BuildArgs {
  std::vector<std::string> presets;
  std::string out_dir = "out";
  std::vector<std::string> targets;
  std::string scene;
  bool bake = false;
  bool allow_outside_paths = false;
};

void add_common_options(CLI::App* cmd, BuildArgs& args) {
  cmd->add_option("presets", args.presets, "Preset files (JSON)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--target", args.targets, "Only these targets (repeatable)")
      ->check(CLI::IsMember({"godot", "glsl", "hlsl"}));
  cmd->add_option("--scene", args.scene, "Scene description (JSON) to specialize for; see docs/scene.md")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--bake", args.bake, "Fold the preset's values into constants (no uniforms; same image)");
  cmd->add_flag("--allow-outside-paths", args.allow_outside_paths,
                "Let a preset's hatch texture path leave the preset's folder");
}

int run_build(const BuildArgs& args, const GlobalOptions& global, bool write) {
  BuildOptions options;
  options.targets = parse_targets(args.targets);
  options.plan.bake = args.bake;
  options.preset.allow_outside_paths = args.allow_outside_paths;
  options.measure_cost = true;  // the manifest's per-stage `cost`
  if (!args.scene.empty()) {
    Diagnostics scene_diags;
    auto scene = read_scene_file(args.scene, scene_diags);
    if (!scene) {
      if (global.json) std::cout << error_report(kBadPreset, "", scene_diags) << "\n";
      else std::cerr << scene_diags.format() << "toonc: nothing written\n";
      return kBadPreset;
    }
    options.plan.scene = *scene;
  }
  auto runs = compile_presets(args.presets, options, write ? args.out_dir : "");
  int code = exit_code_for(runs);
  std::string write_error;
  if (write && code == kOk) {
    std::vector<const BuildResult*> results;
    for (const auto& r : runs) results.push_back(&r.result);
    write_error = write_outputs(results, args.out_dir);
    if (!write_error.empty()) code = kInternalError;
  }
  if (global.json) {
    std::cout << json_report(runs, code, write ? args.out_dir : "", write_error) << "\n";
  } else {
    print_diagnostics(runs);
    if (!write_error.empty()) std::cerr << "toonc: error: " << printable_text(write_error) << "\n";
    for (const auto& r : runs) {
      if (code != kOk) break;
      std::cout << (write ? "wrote " + args.out_dir + "/" + r.result.style.name + "/" : "ok " + r.preset_path) << " ("
                << r.result.files.size() << " files validated)\n";
    }
    if (code == kBadPreset || code == kValidationFailed) std::cerr << "toonc: nothing written\n";
  }
  return code;
}

CommandRegistrar build_command(10, [](CLI::App& app, const GlobalOptions& global) -> CommandRun {
  auto args = std::make_shared<BuildArgs>();
  auto* cmd = app.add_subcommand("build", "Emit and validate shaders for each preset into DIR/<preset name>/");
  add_common_options(cmd, *args);
  cmd->add_option("-o,--out", args->out_dir, "Output folder")->capture_default_str();
  return [args, &global] { return run_build(*args, global, true); };
});

CommandRegistrar check_command(20, [](CLI::App& app, const GlobalOptions& global) -> CommandRun {
  auto args = std::make_shared<BuildArgs>();
  auto* cmd = app.add_subcommand("check", "Emit and validate every shader of each preset, writing nothing");
  add_common_options(cmd, *args);
  return [args, &global] { return run_build(*args, global, false); };
});

}  // namespace
}  // namespace toonc::cli
