// Godot parity: each preset's emitted Godot material rendered by the real Godot 4.6 engine
// (godot_render.h, Compatibility renderer) on the same scene as the lavapipe GLSL render,
// compared with that render by toonc's rule (compare.h: strict OR shifted OR fraction) and,
// on the lone-sphere scene, the probes of the CPU reference (probes.h). One engine boot for all
// presets.
#pragma once

#include <string>
#include <vector>

#include "compare/compare.h"
#include "compare/probes.h"
#include "godot_render/godot_render.h"
#include "render/renderer.h"

namespace toonc::godot_render {

// The tolerance Godot is held to against the GLSL render: toonc's default rule, unchanged
// (docs/godot.md, "Godot parity", gives the measured margins).
struct ParityOptions {
  int samples = 1;
  compare::CompareOptions compare;
  double probe_tolerance = 4.0;  // compare::kProbeTolerance
  std::string work_dir;          // where the pack and the harness output go (must exist)
  int timeout_s = 0;
  // More jobs for the same engine boot (an example project's scene), and their files: their
  // frames follow the presets' in ParityRun::godot.frames.
  std::vector<GodotRenderJob> extra_jobs;
  ProjectOptions project;
};

struct PresetParity {
  const BuildResult* build = nullptr;
  ImageRGBA8 glsl;                 // lavapipe, the GLSL target
  GodotFrame godot;
  compare::CompareReport report;   // Godot against GLSL
  std::vector<compare::ProbeResult> probes;  // Godot against the CPU reference (sphere scene)
  bool probes_pass = true;
  bool pass() const { return godot.rendered && !godot.has_errors() && report.pass && probes_pass; }
};

struct ParityRun {
  GodotRenderRun godot;
  std::vector<PresetParity> presets;
  bool ok() const;
};

// The Godot job of one preset on a scene (its toon material, with the next_pass chain).
GodotRenderJob parity_job(const BuildResult& build, const render::Scene& scene, int samples);

// Renders every build with lavapipe (GLSL) and in Godot, and compares. False with *error when
// something could not run at all (no Godot, no Vulkan, a scene Godot cannot mirror).
bool check_godot_parity(render::Renderer& renderer, const std::vector<const BuildResult*>& builds,
                        const render::Scene& scene, const godot_engine::EngineLocation& engine,
                        const ParityOptions& options, ParityRun* out, std::string* error, bool* environment_missing);

}  // namespace toonc::godot_render
