// What `render`, `bench` and `sheet` share: building a Scene from flags, opening the renderer
// with the documented "environment missing" exit, and compiling one preset for rendering.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "pipeline/pipeline.h"
#include "render/renderer.h"
#include "render/scene.h"

namespace toonc::cli {

struct SceneArgs {
  std::string scene = "sphere";     // "sphere", "objects" or a scene JSON file
  std::string mesh = "uvsphere";
  int tess = 128;
  bool mesh_or_tess_given = false;  // --mesh/--tess shape the built-in sphere scene only
  bool tess_given = false;          // without it an icosphere gets level 5 (128 is a uvsphere's)
  int size = 128;
  std::vector<double> eye;          // x y z
  double fov = 0;                   // 0: the scene's
  std::vector<double> light_dir;    // x y z, toward the light
  std::vector<double> light_color;  // r g b (linear, may exceed 1)
  std::vector<std::string> point_lights;  // "x,y,z,r,g,b,range"
  std::vector<std::string> spot_lights;   // "x,y,z,dx,dy,dz,r,g,b,range,angle[,angle_attenuation]"
  std::string model;                // --model FILE: the sphere scene's object becomes this model
  bool preset_base_map = false;     // --preset-base-map: keep the preset's base map, not the model's texture
};

void add_scene_options(CLI::App* cmd, SceneArgs& args);

// Builds the scene and checks its values (render::validate_scene). False with *error set: a
// bad scene file (*bad_file; *error holds its positioned diagnostics) or a bad flag (*error names
// the flag: a usage error).
bool make_scene(const SceneArgs& args, render::Scene* scene, std::string* error, bool* bad_file);

// The scene description to plan shaders for a render scene: the default scene (docs/scene.md)
// with as many spot lights as `scene` has, so their cones are emitted.
PlanOptions plan_for_render_scene(const render::Scene& scene);

// Loads a model file (lib/model) as the object of `scene`'s first object, fitted into the unit
// sphere. On failure prints `toonc: error: FILE: cannot load model: ...` and sets *exit_code
// (kBadPreset: an input file that does not read). Prints what was loaded on stderr unless quiet.
bool use_model(const std::string& path, render::SceneObject* object, int* exit_code, bool quiet = false);

// Opens the Vulkan device. On failure prints `toonc: error: ...` and sets *exit_code
// (kEnvironmentMissing when there is no device).
std::unique_ptr<render::Renderer> open_renderer(const std::string& device, int* exit_code);

// Compiles a preset with `options`. Prints diagnostics; false with *exit_code set (kBadPreset,
// kValidationFailed) unless it read and validated cleanly.
bool compile_validated(const std::string& preset, const BuildOptions& options, BuildResult* result, int* exit_code);

// Compiles a preset for GLSL, HLSL and WGSL. Prints diagnostics; false with *exit_code set on failure.
// With `measure_cost`, each stage also gets its `toonc cost` counts (StageResult::cost). With a
// `model_object` whose model has a base texture, that texture is the preset's base map (in place
// of its own, with the default sampler state): a model is drawn in its own colors, as an engine
// puts a model's texture in the material's base slot (docs/models.md). A preset with edge lines
// is prepared for a frame supersampled `edge_supersampling` times (style/supersampling.h); any
// other preset is compiled as it is (its --aa is MSAA).
bool compile_for_render(const std::string& preset, BuildResult* result, int* exit_code,
                        const PlanOptions& plan = {}, bool measure_cost = false,
                        const render::SceneObject* model_object = nullptr, int edge_supersampling = 1);

// kEnvironmentMissing (no device), kUsageError (the device cannot do what was asked),
// kValidationFailed (shaders do not match the interface), kInternalError (Vulkan failed).
int render_error_exit_code(const render::RenderError& error);

Target parse_render_target(const std::string& name);  // "glsl" / "hlsl"

}  // namespace toonc::cli
