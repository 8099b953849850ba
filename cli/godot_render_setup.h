// What `render --target godot` and `sheet` share for Godot renders (lib/godot_render): finding
// the engine with the documented "environment missing" exit, a work folder, and printing a
// parity report.
#pragma once

#include <string>

#include "godot_engine/godot_engine.h"
#include "godot_render/godot_parity.h"
#include "pipeline/pipeline.h"

namespace toonc::cli {

// Compiles a preset for GLSL, HLSL and Godot. Prints diagnostics; false with *exit_code set.
bool compile_for_godot_render(const std::string& preset, BuildResult* result, int* exit_code);

// Finds the installed harness; prints `toonc: error: ...` and sets kEnvironmentMissing if absent.
bool locate_godot(const std::string& engine_dir, godot_engine::EngineLocation* engine, int* exit_code);

// A work folder for the pack and the harness output: `keep` when given (created, kept), else a
// temporary one removed when this goes out of scope.
class GodotWorkDir {
 public:
  explicit GodotWorkDir(const std::string& keep);
  ~GodotWorkDir();
  GodotWorkDir(const GodotWorkDir&) = delete;
  GodotWorkDir& operator=(const GodotWorkDir&) = delete;
  bool ok() const { return !path_.empty(); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  bool temporary_ = false;
};

// "godot vs glsl: max 1, mean ..." plus Godot's messages and the probes, one preset.
void print_parity(const godot_render::PresetParity& p);

}  // namespace toonc::cli
