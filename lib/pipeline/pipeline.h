// The whole compile of one preset, in memory: read -> style model -> plan -> emit -> validate
// -> manifest. The CLI, the tests, the renderer and the benchmarks all call this one entry.
// Writing files to disk is build/output_writer.h's job, not this one's.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "diag/diagnostics.h"
#include "emit/emitted_file.h"
#include "plan/plan.h"
#include "preset/preset_reader.h"
#include "style/style_model.h"
#include "validate/reflection.h"

namespace toonc {

struct BuildOptions {
  std::set<Target> targets{std::begin(kAllTargets), std::end(kAllTargets)};
  bool validate = true;
  PlanOptions plan;             // the scene to specialize for, and --bake
  bool measure_cost = false;    // run spirv-opt -O on each stage and record its cost (manifest `cost`)
  // Where the files will be written, for messages: they name `<output_dir>/<preset name>/<file>`
  // (just `<preset name>/<file>` when empty).
  std::string output_dir;
  PresetReadOptions preset;     // e.g. allow hatch texture paths outside the preset's folder
  // The output folder's name under output_dir; empty: the preset's `name` (`--folder-name file`
  // sets the preset file's stem, so a build system knows it without reading the preset).
  std::string folder_name;
};

struct BuildResult {
  bool preset_ok = false;            // the preset read and checked cleanly
  bool shaders_ok = false;           // every emitted file validated
  StyleModel style;
  std::string folder;                // the output folder's name: BuildOptions::folder_name or style.name
  Plan plan;
  std::vector<EmittedFile> files;
  std::vector<BinaryFile> binaries;
  std::string manifest_json;         // contents of manifest.json
  Diagnostics diagnostics;

  const EmittedFile* find_file(Target language, PassKind pass) const;
  const StageResult* find_stage(Target language, PassKind pass, const std::string& stage) const;
};

BuildResult compile_preset_file(const std::string& path, const BuildOptions& options);
// From a style model already read (e.g. a variant made in code); `display_path` names it.
BuildResult compile_style(const StyleModel& style, const std::string& display_path, const BuildOptions& options);
BuildResult compile_preset_text(const std::string& json_text, const std::string& display_path,
                                const BuildOptions& options);

}  // namespace toonc
