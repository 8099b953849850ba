// What an emitter produces: shader and material text per target, later filled in with the
// validation results (SPIR-V, reflection, messages) by validate/.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "plan/plan.h"
#include "shader_interface/reflection.h"
#include "shader_interface/shader_cost.h"

namespace toonc {

struct StageResult {
  std::string stage;                 // "vertex", "fragment" (GLSL) / "vertex", "pixel" (HLSL)
  std::string entry;                 // "main" for GLSL; the HLSL entry point
  // The program the stage belongs to, the same name in every target: its pass, or e.g.
  // "edges_dilate" for the edge pass's second program. Stages of one program and stage kind are
  // cross-checked between targets.
  std::string program;
  std::vector<uint32_t> spirv;       // empty when it did not compile
  Reflection reflection;
  bool valid = false;                // compiled and passed spirv-val
  std::vector<std::string> messages; // glslang / spirv-val messages, already positioned
  // What checked it, for the manifest, where that is not SPIR-V's glslang + spirv-val + reflection
  // (WGSL: the library checker and a lint in the build, Tint in `toonc wgsl-check`).
  std::string checked_by;
  bool cost_measured = false;        // BuildOptions::measure_cost
  ShaderCost cost;                   // after spirv-opt -O
};

struct EmittedFile {
  std::string path;                  // relative to the preset folder, e.g. "glsl/toon.frag"
  Target language = Target::Glsl;
  PassKind pass = PassKind::Toon;    // meaningless for kind "material"
  // "shader" (a pass's), "material" (Godot .tres), "scene" (.tscn), "uid" (a .gdshader.uid
  // sidecar) or "resolve" (Godot's edges_resolve.gdshader: no pass plan's uniforms)
  std::string kind = "shader";
  std::string text;
  std::vector<StageResult> stages;   // GLSL: one; HLSL: vertex + pixel; Godot: none
  std::string godot_shader_type;     // "spatial" for the passes' Godot shaders, "canvas_item" for the resolve
  bool valid = true;                 // every stage (or the Godot lint) passed

  // A Godot .gdshader, what the real engine compiles.
  bool is_godot_shader() const { return language == Target::Godot && (kind == "shader" || kind == "resolve"); }
};

struct BinaryFile {
  std::string path;                  // e.g. "textures/band_curve.png"
  std::vector<uint8_t> bytes;
  bool deferred = false;             // not made (BuildOptions::textures off): `bytes` is empty
};

}  // namespace toonc
