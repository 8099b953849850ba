// Godot 4 (4.3+) writer: toon.gdshader (spatial, custom light()), outline.gdshader (next pass,
// cull_front) and toon_material.tres, a ShaderMaterial with the preset's values set, the outline
// as next_pass and the band curve as an editable CurveTexture.
#pragma once

#include <vector>

#include "emit/emitted_file.h"
#include "plan/plan.h"
#include "style/style_model.h"

namespace toonc {

std::vector<EmittedFile> write_godot(const StyleModel& style, const Plan& plan);

}  // namespace toonc
