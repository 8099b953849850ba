// HLSL (Shader Model 5.0+) writer: one file per pass with a vertex and a pixel entry point,
// declaring the same resources as the GLSL version. The shading library reaches it through
// subset_to_hlsl, so the math is never written twice.
#pragma once

#include <vector>

#include "emit/emitted_file.h"
#include "plan/plan.h"

namespace toonc {

std::vector<EmittedFile> write_hlsl(const Plan& plan);

}  // namespace toonc
