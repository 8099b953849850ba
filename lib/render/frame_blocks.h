// The bytes the Vulkan renderer writes into each uniform block, filled by reflected member name
// (defined in renderer.cpp): exposed so that the WebGPU render of the WGSL (lib/wgsl_render)
// binds exactly what the Vulkan render binds, from one description of the frame.
#pragma once

#include <cstdint>

#include "plan/resources.h"
#include "render/renderer.h"
#include "render/scene.h"
#include "validate/reflection.h"

namespace toonc::render {

// The Frame block for one object (docs/shader-interface.md, binding 0). Every member the
// shader's block declares is filled by name; a member the renderer does not know is an error.
bool fill_frame(uint8_t* base, const ResourceBinding& block, const Scene& scene, const SceneObject& obj,
                RenderError* error);

// The pass's material block: every value by member name, and every member must get one.
bool fill_material(uint8_t* base, const ResourceBinding& block, const PassInput& pass, RenderError* error);

// The resource a reflected binding stands for: the pass plan's entry with that binding number
// (its name must match), or, for shaders that come without a plan, the table's by name.
bool bound_resource(const PassInput& in, const ResourceBinding& res, ResourceSpec* out, RenderError* error);

}  // namespace toonc::render
