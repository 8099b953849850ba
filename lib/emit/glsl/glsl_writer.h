// GLSL 450 (Vulkan) backend: vertex + fragment per pass (and the edge pass's dilation program),
// with the interface of docs/shader-interface.md, each stage validated through SPIR-V.
#pragma once

#include "emit/backend.h"

namespace toonc {

const Backend& glsl_backend();

}  // namespace toonc
