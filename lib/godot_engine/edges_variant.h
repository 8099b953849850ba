// The Godot check runs Godot's web export, which has only the Compatibility renderer, and there
// `hint_normal_roughness_texture` does not compile ("only available when using the Forward+
// renderer"). So an edge shader that reads the normal buffer (normal source or grazing mask)
// cannot be checked as emitted. Rather than pass it or fail it falsely, the check compiles a
// variant built from the same preset with those two left out, and says so in a note: the rest of
// the shader (color and depth sources, kernels, dilation, the quad) is checked by Godot, the
// normal-buffer code is checked only by toonc's lint and glslang.
#pragma once

#include <string>

#include "godot_engine/godot_preset_check.h"

namespace toonc::godot_engine {

// Adds the variant's job (written to <work>/<preset>/godot/edges.compatibility.gdshader) and the
// note to `out`; `file` is the emitted edge shader. Returns an error message or "".
std::string plan_edges_variant(const BuildResult& result, const EmittedFile& file, const std::string& work,
                               PlannedCheck* out);

}  // namespace toonc::godot_engine
