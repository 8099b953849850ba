#include "build_options.h"

#include <cctype>
#include <filesystem>

#include "pipeline/targets.h"
#include "preset_runs.h"
#include "scene/scene_model.h"

namespace toonc::cli {

namespace {

// Every registered target's name (pipeline/targets.h), for --target.
std::vector<std::string> target_names() {
  std::vector<std::string> names;
  for (const Backend* b : backends()) names.push_back(target_name(b->target()));
  return names;
}

}  // namespace

void add_build_options(CLI::App* cmd, BuildArgs& args, bool with_presets) {
  if (with_presets) cmd->add_option("presets", args.presets, "Preset files (JSON)")->required()->check(CLI::ExistingFile);
  // One value per --target, so `--target glsl PRESET` leaves PRESET to the positional arguments.
  cmd->add_option("--target", args.targets, "Only these targets (repeatable)")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->check(CLI::IsMember(target_names()));
  cmd->add_option("--scene", args.scene, "Scene description (JSON) to specialize for; see docs/scene.md")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--bake", args.bake, "Fold the preset's values into constants (no uniforms; same image)");
  cmd->add_flag("--allow-outside-paths", args.allow_outside_paths,
                "Let a preset's hatch texture path leave the preset's folder");
  cmd->add_option("--folder-name", args.folder_name,
                  "Name each output folder after the preset's `name` (name) or its file (file: looks/hero.json -> hero)")
      ->check(CLI::IsMember({"name", "file"}))
      ->capture_default_str();
}

std::optional<BuildOptions> make_build_options(const BuildArgs& args, Diagnostics* diags) {
  BuildOptions options;
  options.targets = parse_targets(args.targets);
  options.plan.bake = args.bake;
  options.preset.allow_outside_paths = args.allow_outside_paths;
  if (!args.scene.empty()) {
    auto scene = read_scene_file(args.scene, *diags);
    if (!scene) {
      diags->set_missing_rules("scene");
      return std::nullopt;
    }
    options.plan.scene = *scene;
  }
  return options;
}

std::string folder_for(const std::string& folder_name_mode, const std::string& preset_path, std::string* problem) {
  if (folder_name_mode != "file") return "";
  std::string stem = std::filesystem::path(preset_path).stem().string();
  // A plain file name: never `..`, a separator or a hidden folder, so it stays inside DIR.
  bool plain = !stem.empty() && stem.size() <= 64 && stem[0] != '.' && stem[0] != '-';
  for (char c : stem) plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.');
  if (!plain)
    *problem = "--folder-name file: the file name `" + stem +
               "` cannot name an output folder (letters, digits, `_`, `-`, `.`; at most 64; not starting with `.` or `-`)";
  return stem;
}

}  // namespace toonc::cli
