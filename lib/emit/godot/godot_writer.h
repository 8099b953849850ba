// Godot 4 (4.3+) backend: toon.gdshader (spatial, custom light()), outline.gdshader and
// hatch.gdshader (next passes) and toon_material.tres, a ShaderMaterial with the preset's values
// set, the next passes chained and the band curve as an editable CurveTexture; the edge pass's
// edges.gdshader, edges_material.tres and edges_quad.tscn. Validated by the Godot lint and the
// text-resource checks (the real engine check is godot_engine/).
#pragma once

#include "emit/backend.h"

namespace toonc {

const Backend& godot_backend();

}  // namespace toonc
