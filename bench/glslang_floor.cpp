// The cold floor of any glslang-based tool, as a whole process: compiles one trivial GLSL 450
// fragment shader and one trivial HLSL pixel shader to SPIR-V (Vulkan) and exits. Almost all of
// its time is glslang building its built-in symbol tables, once per language per process.
// bench/whole_process_bench.py times it beside `toonc` (docs/benchmarks.md).
#include <cstdio>

#include "validate/glslang_compiler.h"

int main() {
  using namespace toonc;
  auto glsl = compile_to_spirv("#version 450\nlayout(location = 0) out vec4 c;\nvoid main() { c = vec4(1.0); }\n",
                               SourceLanguage::Glsl, ShaderStage::Fragment, "main", "floor.frag");
  auto hlsl = compile_to_spirv("float4 main() : SV_Target { return float4(1, 1, 1, 1); }\n", SourceLanguage::Hlsl,
                               ShaderStage::Fragment, "main", "floor.hlsl");
  if (!glsl.ok || !hlsl.ok) {
    std::fprintf(stderr, "glslang_floor: the trivial shaders did not compile\n");
    return 1;
  }
  return 0;
}
