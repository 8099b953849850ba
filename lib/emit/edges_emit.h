// What every target shares for the edge pass (PassKind::Edges): its template flags and values.
// The edge math itself is templates/common/edge_math.glsl; each backend adds its own screen
// texture declarations (from the pass's resources) and texel fetches (templates/<target>/
// edge_fetches.*), and GLSL its second program.
#pragma once

#include "emit/shader_context.h"
#include "emit/template.h"
#include "plan/plan.h"

namespace toonc {

// Sets `edge_sources`, `edge_thickness` and `edge_math` (the library in the target's language,
// rendered with `library_flags`: a target that splits the pass in two programs renders each half)
// for one edge shader.
void set_edges_values(TemplateContext& ctx, const Plan& plan, const TargetTraits& target,
                      const TemplateContext& library_flags);

}  // namespace toonc
