// The plan of the screen-space edge pass (PassKind::Edges, docs/preset.md "edges"): its
// features, its EdgesMaterial block and which screen textures it reads.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "plan/plan.h"

namespace toonc {

// Adds the edge pass to `plan` when the style enables it.
void plan_edges(const StyleModel& style, Plan& plan);

// Which screen textures the pass reads: color always (the lines are composited over it), the
// normal buffer for the normal source or the grazing mask, depth for the depth source.
bool edges_reads_normal(const Plan& plan);
bool edges_reads_depth(const Plan& plan);

// Why the edge pass cannot run in `scene`, one sentence each (empty: it can). What a target
// cannot do is that target's refusal (emit/backend.h).
std::vector<std::string> edges_scene_problems(const EdgeStyle& edges, const SceneModel& scene);

// The dilation footprint of a line `thickness` pixels wide: integer offsets (i, j) with
// (i - c)^2 + (j - c)^2 <= (thickness / 2)^2, c = 0 for odd and 0.5 for even widths, so a
// one-pixel line becomes exactly `thickness` pixels wide. The shaders test the same inequality.
std::vector<std::pair<int, int>> edge_dilation_offsets(int thickness);

}  // namespace toonc
