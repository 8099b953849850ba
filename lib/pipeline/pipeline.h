// The whole compile of one preset, in memory: read -> style model -> plan -> emit -> validate
// -> manifest. The CLI, the tests, the renderer and the benchmarks all call this one entry.
// Writing files to disk is build/output_writer.h's job, not this one's.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <string_view>
#include <utility>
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
  bool textures = true;         // make the generated textures' bytes (`check` needs only their names)
  // Where the files will be written, for messages: they name `<output_dir>/<preset name>/<file>`
  // (just `<preset name>/<file>` when empty).
  std::string output_dir;
  PresetReadOptions preset;     // e.g. allow hatch texture paths outside the preset's folder
  // The output folder's name under output_dir; empty: the preset's `name` (`--folder-name file`
  // sets the preset file's stem, so a build system knows it without reading the preset).
  std::string folder_name;
  std::string inputs_fingerprint;  // set by compile_preset_text (pipeline/build_inputs.h)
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
  std::string inputs_fingerprint;    // pipeline/build_inputs.h; empty for a style made in code
  Diagnostics diagnostics;
  // Emitted but not yet validated (emit_preset_file): validate_emitted finishes it.
  bool validation_pending = false;

  // Every file of the preset's folder but the manifest, in a fixed order: path and bytes
  // (a deferred texture is left out). The manifest lists these; the output writer writes them.
  std::vector<std::pair<std::string, std::string_view>> outputs() const;

  const EmittedFile* find_file(Target language, PassKind pass) const;
  const StageResult* find_stage(Target language, PassKind pass, const std::string& stage) const;
};

BuildResult compile_preset_file(const std::string& path, const BuildOptions& options);
// From a style model already read (e.g. a variant made in code); `display_path` names it.
BuildResult compile_style(const StyleModel& style, const std::string& display_path, const BuildOptions& options);
BuildResult compile_preset_text(const std::string& json_text, const std::string& display_path,
                                const BuildOptions& options);
// The two halves of each call above: emit_* reads, plans, emits and makes the textures, which
// needs no glslang; validate_emitted validates and writes the manifest (nothing when the emit
// half stopped on an error). A batch emits presets while glslang builds its built-in tables on
// another thread (cli/preset_runs.cpp), so no worker waits on glslang's lock with nothing to do.
// compile_preset_file(p, o) is validate_emitted(emit_preset_file(p, o), p, o).
BuildResult emit_preset_file(const std::string& path, const BuildOptions& options);
BuildResult emit_preset_text(const std::string& json_text, const std::string& display_path, const BuildOptions& options);
BuildResult emit_style(const StyleModel& style, const std::string& display_path, const BuildOptions& options);
void validate_emitted(BuildResult& result, const std::string& display_path, const BuildOptions& options);
// Reads and checks the preset and fingerprints its inputs, compiling nothing: what an
// incremental build needs to decide whether the preset's folder is up to date.
BuildResult read_preset_only(const std::string& path, const BuildOptions& options);

}  // namespace toonc
