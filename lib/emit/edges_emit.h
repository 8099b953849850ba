// What every target shares for the edge pass (PassKind::Edges): its template flags and values.
// The edge math itself is templates/common/edge_math.glsl; each backend adds its own screen
// texture declarations (from the pass's resources) and texel fetches (templates/<target>/
// edge_fetches.*), and GLSL its second program.
#pragma once

#include "emit/shader_context.h"
#include "emit/template.h"
#include "plan/plan.h"

namespace toonc {

// Flags for every edges.* feature ('.' -> '_'), `edges_detector` (on), `edges_one_pass_dilate`
// (off; Godot turns it on: it widens lines in one pass) and `edges_normal_buffer`. Called by
// make_shader_context.
void add_edges_flags(TemplateContext& ctx, const Plan& plan);

// Sets `edge_sources`, `edge_thickness` and `edge_math` (the library in the target's language,
// rendered with `library_flags`: a target that splits the pass in two programs renders each half)
// for one edge shader.
void set_edges_values(TemplateContext& ctx, const Plan& plan, const TargetTraits& target,
                      const TemplateContext& library_flags);

}  // namespace toonc
