// Glue between a compiled preset (lib/pipeline) and the renderer: picks the toon and outline
// stages of one target out of a BuildResult and turns the plan's uniforms into block values.
#pragma once

#include <string>

#include "pipeline/pipeline.h"
#include "render/renderer.h"

namespace toonc::render {

// False with *error set when the target's shaders are missing or did not compile.
bool make_render_input(const BuildResult& build, Target target, RenderInput* input, std::string* error);

// The block values for one pass plan: floats as is, colors linear (UniformSpec::shader_value).
std::vector<BlockValue> material_values(const PassPlan& pass);

}  // namespace toonc::render
