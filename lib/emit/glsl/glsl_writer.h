// GLSL 450 (Vulkan) writer: vertex + fragment for the toon and outline passes, with the
// interface of docs/shader-interface.md.
#pragma once

#include <vector>

#include "emit/emitted_file.h"
#include "plan/plan.h"

namespace toonc {

std::vector<EmittedFile> write_glsl(const Plan& plan);

}  // namespace toonc
