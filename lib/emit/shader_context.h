// What every target's skeleton shares: the feature flags, the shading library rendered for this
// plan, the header line, number formatting. The per-target backends (lib/emit/<target>/) add
// only their own pieces (resource declarations, texture access) and never decide which
// features exist; what differs between targets here is read from their TargetTraits.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "emit/backend.h"

#include "emit/template.h"
#include "plan/plan.h"
#include "shading_lang/library_parser.h"
#include "shading_lang/library_writer.h"

namespace toonc {

// What shared emit code needs to know about a target, given by its backend.
struct TargetTraits {
  Target target = Target::Glsl;
  const char* extension = "";  // of its template pieces: templates/<target>/<piece>.<extension>
  // The language the shading library (templates/common) is printed in (lib/shading_lang).
  shading::Language library_language = shading::Language::Glsl;
  // The engine runs the light loop and applies received shadows (Godot's light() and
  // ATTENUATION): no Frame block, no host light loop, no shadow lookup of its own.
  bool engine_lights = false;
  // How the library's uniforms are spelled where they are not plain names (WGSL reads them
  // through their block: `material.band_threshold`); null: by name.
  std::string (*uniform_spelling)(const std::string& name, const Plan& plan) = nullptr;
  // How a fragment entry reads a varying: `input.uv` (HLSL), `in.uv` (WGSL), `uv` (GLSL, Godot).
  const char* varyings = "";
};

// Flags for templates: each plan feature with '.' turned to '_' (e.g. "diffuse_curve"), plus
// `shadow`, `any_feather`, `any_hard_step`, and one flag per target name (`godot`, `glsl`,
// `hlsl`), on for this one.
TemplateContext make_shader_context(const Plan& plan, const TargetTraits& target);

// One piece of the common library (templates/common/<file>), rendered for `ctx` and checked:
// a construct outside the subset, an unknown name or a type error throws a positioned
// shading::LibraryError at the template's own line. `earlier`: the pieces printed above it.
shading::Library parse_common(const std::string& file, const TemplateContext& ctx, const Plan& plan,
                              const std::vector<const shading::Library*>& earlier = {});
// A checked piece in the target's language.
std::string write_common(const TargetTraits& target, const Plan& plan, const shading::Library& piece);

// What the library may read by name: every uniform of the plan's passes and the members of the
// blocks they bind (Frame, Shadow).
std::vector<shading::Global> library_globals(const Plan& plan);

// templates/<target>/<name>.<extension>, rendered for `ctx`, without its trailing newlines.
std::string render_target_piece(const TargetTraits& target, const std::string& name, const TemplateContext& ctx);

// Sets ctx's `helpers`, `lighting`, `host`, `outline_math`, `hatch_math` (the shading library in
// the target's language), `band_curve_sampler` and `received_shadow`. Returns the checked
// helpers, which each pass's surface (set_pass_maps) is checked against.
shading::Library add_shading_library(TemplateContext& ctx, const TargetTraits& target, const Plan& plan);

// The maps' values for the whole plan: the control expressions and toon_surface's parameters.
void add_map_values(const Plan& plan, TemplateContext& ctx);

// The map flags narrowed to what `pass` binds (the outline binds the base map only, for an alpha
// cutout), and the pass's `surface` (templates/common/toon_surface.glsl in the target's
// language) and `map_texels` (templates/<target>/map_texels.<ext>) values; `pass_maps` is on when
// the pass reads any map or vertex-color control.
// `helpers`: add_shading_library's.
void set_pass_maps(TemplateContext& ctx, const Plan& plan, const PassPlan& pass, const TargetTraits& target,
                   const shading::Library& helpers);

// The per-pass loop of the targets that write one module per pass, its entries named by `entry`
// (HLSL, WGSL): for each pass `declare` sets the pass's own declarations (blocks, textures), then
// the maps' and edges' values follow, and templates/<target>/<pass>.<extension> is rendered with
// a vertex and a fragment entry (`fragment_stage`: "pixel" / "fragment"), and the edge pass's
// dilation program where lines are wider than a pixel.
std::vector<EmittedFile> emit_module_per_pass(const Plan& plan, const TargetTraits& target, TemplateContext& ctx,
                                              const shading::Library& helpers, const char* fragment_stage,
                                              std::string (*entry)(const std::string& program, const std::string& stage),
                                              const std::function<void(const PassPlan&)>& declare);

// A float as shader source: shortest round-trip, fixed notation, always with a '.'.
std::string format_float(double v);
// Three floats as "vec3(r, g, b)" (GLSL/Godot spelling).
std::string format_vec3(const std::vector<double>& v);

// The comment printed beside a uniform: its range (floats) or "linear RGB" (colors).
std::string uniform_comment(const UniformSpec& u);

// Drops the trailing newline a list of lines ends with (the template line supplies its own).
std::string without_last_newline(std::string text);

}  // namespace toonc
