// What the three writers add for the edge pass (PassKind::Edges): its template flags and values,
// the screen textures and their fetches per target, the GLSL second pass and Godot's material and
// quad scene. The edge math itself is templates/common/edge_math.glsl, shared by all targets.
#pragma once

#include <vector>

#include "emit/emitted_file.h"
#include "emit/template.h"
#include "plan/plan.h"

namespace toonc {

// Flags for every edges.* feature ('.' -> '_'), `edges_detector`, `edges_one_pass_dilate`
// (Godot widens lines in one pass) and `edges_normal_buffer`. Called by make_shader_context.
void add_edges_flags(TemplateContext& ctx, const Plan& plan, Target target);

// Sets `edge_sources`, `edge_thickness`, `edge_textures`, `edge_fetches` and `edge_math` for one
// edge shader; `dilate_pass` selects GLSL's second pass (edges_dilate.frag).
void set_edges_values(TemplateContext& ctx, const Plan& plan, Target target, bool dilate_pass);

// glsl/edges_dilate.frag, when the plan has edges.dilate (empty vector otherwise).
std::vector<EmittedFile> glsl_edges_extra_files(TemplateContext ctx, const Plan& plan);

// godot/edges_material.tres and godot/edges_quad.tscn, when the plan has an edge pass.
std::vector<EmittedFile> godot_edges_resources(const Plan& plan);

}  // namespace toonc
