// The plan: from a style model, decide which passes, features, uniforms and textures the
// emitted shaders need. Emitters only print what the plan says; they never decide semantics.
// A disabled feature, or one whose parameters make it a no-op (feather 0 px), has no entry here,
// so it leaves no code, no uniform and no texture in any target.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "plan/features.h"
#include "plan/resources.h"
#include "scene/scene_model.h"
#include "style/style_model.h"

namespace toonc {

// Every target has a backend in lib/emit/<target>/, registered in pipeline/targets.cpp.
enum class Target { Godot, Glsl, Hlsl, Wgsl };
inline constexpr Target kAllTargets[] = {Target::Godot, Target::Glsl, Target::Hlsl, Target::Wgsl};
// Toon and Outline draw the geometry; Hatch draws it again over the toon pass (issue: hatched
// shadows); Edges is a screen pass over the rendered frame (issue: screen-space edge lines).
enum class PassKind { Toon, Outline, Hatch, Edges };
enum class UniformType { Float, Color };

const char* target_name(Target t);   // "godot", "glsl", "hlsl", "wgsl"
const char* pass_name(PassKind p);   // "toon", "outline", "hatch", "edges"

struct UniformSpec {
  std::string name;            // the same identifier in every target
  UniformType type = UniformType::Float;
  std::vector<double> value;   // float: 1 value; color: 3 sRGB-encoded channels, as in the preset
  double min = 0, max = 1;     // hint_range for floats
  bool whole = false;          // takes whole numbers only (an integer field): the inspector steps by 1
  std::string comment;         // one line for artists, printed above the uniform
  std::string feature;         // the feature that owns it
  std::string preset_field;    // where it comes from, as a JSON pointer

  // The value the shader sees: colors linearized, floats as is.
  std::vector<double> shader_value() const;
};

struct PassPlan {
  PassKind kind = PassKind::Toon;
  std::string material_block;            // "ToonMaterial" / "OutlineMaterial"
  std::vector<UniformSpec> uniforms;     // in block order (see docs/shader-interface.md)
  // What the pass binds, bindings allocated (plan/resources.h): the Frame block, its material
  // block (absent when baked), then its textures.
  std::vector<ResourceSpec> resources;

  const ResourceSpec* resource(ResourceId id) const;
  bool uses(ResourceId id) const { return resource(id) != nullptr; }
};

struct Plan {
  std::string preset_name;
  FeatureSet features;                // plan/features.h; only the plan sets them
  std::vector<PassPlan> passes;       // toon first, then outline when enabled
  std::vector<std::string> notes;     // what was adapted per target, for the manifest
  std::vector<float> band_lut;        // curve mode: the baked LUT, lut_size texels
  bool baked = false;                 // uniforms folded into constants (--bake)
  SceneModel scene;                   // the scene it was specialized for
  MapsStyle maps;                     // the style's maps as specialized (control sources, for the emitters)

  bool has(Feature feature) const { return features.has(feature); }
  bool has(std::string_view feature) const { return features.has(feature); }  // a row's name
  const PassPlan* pass(PassKind kind) const;
};

struct PlanOptions {
  SceneModel scene = default_scene();
  bool bake = false;  // fold every uniform into a constant: no material block, same image
};

// Specializes the style for the scene (docs/scene.md): features the scene cannot run, or whose
// parameters make them a no-op, are switched off, each with a note saying why.
Plan make_plan(const StyleModel& style, const PlanOptions& options = {});

// The style as the plan sees it: `style` with the scene's and the no-op specializations applied.
StyleModel specialize(const StyleModel& style, const SceneModel& scene, std::vector<std::string>& notes);

// Bakes a piecewise-linear curve to `size` texels; texel i holds curve(i / (size - 1)).
std::vector<float> bake_band_curve(const std::vector<CurvePoint>& points, int size);

// Orders uniforms so that std140 and HLSL cbuffer packing give the same offsets: each vec3
// color is followed by a float while floats remain, then the remaining floats.
std::vector<UniformSpec> order_for_block(std::vector<UniformSpec> uniforms);

}  // namespace toonc
