// The options `build`, `check`, `outputs` and `watch` share, and turning them into the
// library's BuildOptions. One place, so the four commands cannot drift apart.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/pipeline.h"

namespace toonc::cli {

struct BuildArgs {
  std::vector<std::string> presets;
  std::string out_dir = "out";
  std::vector<std::string> targets;
  std::string scene;
  bool bake = false;
  bool allow_outside_paths = false;
  std::string folder_name = "name";  // "name": the preset's `name`; "file": the preset file's stem
};

// PRESET... (unless `with_presets` is false), --target, --scene, --bake, --allow-outside-paths,
// --folder-name.
void add_build_options(CLI::App* cmd, BuildArgs& args, bool with_presets = true);

// The library's options for `args`; nullopt (the scene's diagnostics in *diags) when the scene
// file does not read.
std::optional<BuildOptions> make_build_options(const BuildArgs& args, Diagnostics* diags);

// The output folder's name for `preset_path` under `--folder-name` ("" means the preset's
// `name`); sets *problem when the file's stem cannot name a folder.
std::string folder_for(const std::string& folder_name_mode, const std::string& preset_path, std::string* problem);

}  // namespace toonc::cli
