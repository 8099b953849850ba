// WGSL backend (WebGPU: Bevy, three.js's WebGPU renderer, Babylon.js): one module per pass with
// a vertex and a fragment entry point (wgsl_entry), the same bindings as the Vulkan GLSL version
// (@group(0), the plan's binding numbers) and one uniform struct per block of the plan's
// resources. The shading library reaches it through lib/shading_lang's WGSL writer, so the math
// is never written twice. Interface: docs/shader-interface.md, "WGSL".
//
// Its in-process check is the shading library's checker plus a structural lint; the real
// compiler is Tint, in Chromium's WebGPU: `toonc wgsl-check` (lib/wgsl_check).
#pragma once

#include <string>

#include "emit/backend.h"

namespace toonc {

const Backend& wgsl_backend();

// The entry point of one program's stage: "<program>_vs" / "<program>_fs" (toon_vs, edges_dilate_fs).
std::string wgsl_entry(const std::string& program, const std::string& stage);

}  // namespace toonc
