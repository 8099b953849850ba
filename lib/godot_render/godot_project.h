// toonc's own Godot 4.6 project, as a resource pack (pck_writer.h): a project.godot for the
// Compatibility renderer, a main scene whose script (runner_script.cpp) renders a list of jobs,
// and, per job, the lavapipe scene (render::Scene) written as data: the same camera, directional
// lights, background and meshes (toonc's own vertices, as ArrayMeshes), with the preset's emitted
// Godot files at res://<preset>/godot/ loaded by Godot's ResourceLoader.
#pragma once

#include <string>
#include <vector>

#include "godot_render/pck_writer.h"
#include "pipeline/pipeline.h"
#include "render/scene.h"

namespace toonc::godot_render {

// One picture for Godot to draw.
struct GodotRenderJob {
  std::string id;                        // unique in the run: letters, digits, '_', '-', '.'
  const BuildResult* build = nullptr;    // the preset whose Godot files the pack holds
  render::Scene scene;
  int samples = 1;                       // MSAA: 1, 2, 4 or 8
  // Viewport.scaling_3d_scale under bilinear scaling: the 3D view drawn this many times wider
  // and taller, then filtered down to the viewport's size by Godot. 1: off; at most 2 (Godot's
  // limit for supersampling).
  double scaling_3d_scale = 1;
  // Shown through a canvas shader instead of read back as it is: the 3D view at the scene's
  // size in a SubViewport, on a TextureRect `resolve_factor` times smaller with `resolve_shader`
  // (relative to the preset folder, e.g. "godot/edges_resolve.gdshader"; its samples_per_side
  // set to the factor), and that smaller viewport read back. Empty: none.
  std::string resolve_shader;
  int resolve_factor = 1;
  std::string material = "godot/toon_material.tres";  // relative to the preset folder; empty: none
  std::string overlay;                   // a scene instanced under the camera, e.g. "godot/edges_quad.tscn"
                                         // (relative to the preset folder, or a res:// path as it is)
  // Instead of the mirrored scene: a project scene drawn as it is (res:// path, e.g. the example
  // project's "res://main.tscn"), with its files given by ProjectOptions::files. `build` and
  // `scene` are then unused but for the size.
  std::string instance;
};

// Frames Godot draws before the viewport is read: the first compiles the material's shaders,
// the next ones are steady (measured: frame 2 on equals frame 4).
inline constexpr int kFramesBeforeReadback = 4;

// The pack's files. The presets' Godot files go to res://<preset name>/<path> as emitted (the
// .tres resolves its ext_resources relative to itself), and `replacements` (path under
// res:// -> text) override single files (the Compatibility variant of an edge shader). Fails
// with *error on a scene Godot cannot mirror (point lights: Godot's omni falloff is not the
// host's, see docs/godot.md).
struct ProjectOptions {
  std::vector<std::pair<std::string, std::string>> replacements;  // also adds files (an example project's)
};
bool make_godot_project(const std::vector<GodotRenderJob>& jobs, const ProjectOptions& options,
                        std::vector<PackFile>* files, std::string* error);

// The path a preset's file gets in the pack (and Godot's messages name): "<preset>/<path>".
std::string pack_path(const BuildResult& build, const std::string& path);

extern const char* const kRunnerScript;

}  // namespace toonc::godot_render
