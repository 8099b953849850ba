// `toonc build PRESET... -o DIR` and `toonc check PRESET...`.
#include <iostream>

#include "build_speed_options.h"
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
  BuildSpeedArgs speed;  // -j, --cost, --force (build_speed_options.h)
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

// The shader and material files: not the textures, the .uid sidecars or the manifest.
size_t validated_file_count(const BuildResult& r) {
  size_t n = 0;
  for (const auto& f : r.files) n += f.kind != "uid";
  return n;
}

int run_build(const BuildArgs& args, const GlobalOptions& global, bool write) {
  BuildOptions options;
  options.targets = parse_targets(args.targets);
  options.plan.bake = args.bake;
  options.preset.allow_outside_paths = args.allow_outside_paths;
  apply_build_speed_options(args.speed, write, options);
  if (!args.scene.empty()) {
    Diagnostics scene_diags;
    auto scene = read_scene_file(args.scene, scene_diags);
    if (!scene) {
      std::cerr << scene_diags.format() << "toonc: nothing written\n";
      return kBadPreset;
    }
    options.plan.scene = *scene;
  }
  IncrementalBuild incremental(args.out_dir, write, args.speed.force);
  if (!incremental.error().empty()) {
    if (global.json) std::cout << json_report({}, kInternalError, "", incremental.error()) << "\n";
    else std::cerr << "toonc: error: " << incremental.error() << "\n";
    return kInternalError;
  }
  auto runs = compile_presets(args.presets, options, write ? args.out_dir : "", incremental.up_to_date_check());
  int code = exit_code_for(runs);
  std::string write_error;
  if (write && code == kOk) {
    write_error = incremental.write(runs);
    if (!write_error.empty()) code = kInternalError;
  }
  if (global.json) {
    std::cout << json_report(runs, code, write ? args.out_dir : "", write_error, incremental.warnings()) << "\n";
  } else {
    print_diagnostics(runs);
    for (const auto& w : incremental.warnings()) std::cerr << "toonc: warning: " << w << "\n";
    if (!write_error.empty()) std::cerr << "toonc: error: " << write_error << "\n";
    for (const auto& r : runs) {
      if (code != kOk) break;
      if (r.up_to_date) std::cout << "up to date " << args.out_dir << "/" << r.result.style.name << "/\n";
      else
        std::cout << (write ? "wrote " + args.out_dir + "/" + r.result.style.name + "/" : "ok " + r.preset_path) << " ("
                  << validated_file_count(r.result) << " files validated)\n";
    }
    if (code == kBadPreset || code == kValidationFailed) std::cerr << "toonc: nothing written\n";
  }
  return code;
}

CommandRegistrar build_command(10, [](CLI::App& app, const GlobalOptions& global) -> CommandRun {
  auto args = std::make_shared<BuildArgs>();
  auto* cmd = app.add_subcommand("build", "Emit and validate shaders for each preset into DIR/<preset name>/");
  add_common_options(cmd, *args);
  add_build_speed_options(cmd, args->speed, true);
  cmd->add_option("-o,--out", args->out_dir, "Output folder")->capture_default_str();
  return [args, &global] { return run_build(*args, global, true); };
});

CommandRegistrar check_command(20, [](CLI::App& app, const GlobalOptions& global) -> CommandRun {
  auto args = std::make_shared<BuildArgs>();
  auto* cmd = app.add_subcommand("check", "Emit and validate every shader of each preset, writing nothing");
  add_common_options(cmd, *args);
  add_build_speed_options(cmd, args->speed, false);
  return [args, &global] { return run_build(*args, global, false); };
});

}  // namespace
}  // namespace toonc::cli
