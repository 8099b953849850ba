// Every emitted Godot shader of a set of built presets, compiled by the real Godot 4.6 engine in
// one boot (godot_engine.h), with Godot's messages mapped to `<preset>/godot/<file>` and a
// cross-check that the uniforms Godot sees are the plan's (the ones the .tres sets).
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "pipeline/pipeline.h"
#include "diag/diagnostics.h"
#include "godot_engine/godot_engine.h"

namespace toonc::godot_engine {

struct PresetCheckOptions {
  std::string work_dir;        // where the shaders are written for the engine (must exist)
  std::string screenshot_dir;  // empty: no screenshots; else <dir>/<preset>.png of the toon pass
  int timeout_s = 0;           // 0: 90 s + 30 s per file
};

// What the engine gets for one preset set: a job per Godot shader file, in preset order.
struct PlannedCheck {
  std::vector<CheckJob> jobs;
  std::vector<std::string> sources;            // job i's text
  std::vector<const BuildResult*> job_result;  // job i's preset
  std::vector<const EmittedFile*> job_file;    // job i's emitted file
  std::vector<const Plan*> job_plan;           // the plan whose uniforms job i must show
  // Compatibility variants of edge shaders that read the Forward+-only normal buffer
  // (godot_engine/edges_variant.h): they own the files such jobs point at.
  std::deque<BuildResult> variants;
  std::vector<Diagnostic> notes;               // what could not be checked, and what was checked instead
};

// Writes every Godot shader (kind "shader", any pass) of every result to
// <work_dir>/<preset>/godot/<file>, and, with a screenshot dir, sets the toon pass's uniforms to
// the plan's values (colors sRGB-encoded, as source_color expects) and the band curve to a PNG
// laid out like Godot's CurveTexture. Returns an empty string on success, else what failed.
std::string plan_godot_check(const std::vector<const BuildResult*>& results, const PresetCheckOptions& options,
                             PlannedCheck* out);

// The value strings the harness passes to Godot's setParameter for a pass's uniforms.
std::vector<std::pair<std::string, std::string>> uniform_params(const PassPlan& pass);

// Godot's uniform list against the plan's: a plan uniform Godot does not see (the .tres would set
// a parameter that does not exist), or of another type, is an error.
void cross_check_uniforms(const FileResult& file, const PassPlan* pass, Diagnostics* diagnostics);

struct GodotCheckReport {
  EngineRun run;
  PlannedCheck planned;
  Diagnostics diagnostics;  // the engine's messages and the uniform cross-check, per file
  bool ok() const { return run.error.empty() && run.booted && !diagnostics.has_errors(); }
};

GodotCheckReport check_godot_shaders(const std::vector<const BuildResult*>& results, const EngineLocation& engine,
                                     const PresetCheckOptions& options);

// The renderer limitation every report states.
inline constexpr const char* kRendererNote =
    "checked by Godot 4.6's web export: the compatibility renderer (GLES3/WebGL2 on SwiftShader); "
    "Forward+-only features such as hint_normal_roughness_texture cannot be checked there";

}  // namespace toonc::godot_engine
