// In-process glslang: GLSL 450 or HLSL source to SPIR-V for Vulkan 1.1 (SPIR-V 1.3). Messages
// come back positioned at the emitted file's lines as `path:line:col: error: message`.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace toonc {

enum class SourceLanguage { Glsl, Hlsl };
enum class ShaderStage { Vertex, Fragment };

struct CompileOutput {
  bool ok = false;
  std::vector<uint32_t> spirv;
  std::vector<std::string> messages;  // positioned at `display_path`
};

// `display_path` is the file name used in messages; `entry` is the HLSL entry point ("main" for
// GLSL). Thread-compatible: glslang's process-wide state is set up once.
CompileOutput compile_to_spirv(const std::string& source, SourceLanguage language, ShaderStage stage,
                               const std::string& entry, const std::string& display_path);

ShaderStage stage_from_name(const std::string& stage);  // "vertex" / "fragment" / "pixel"

// Builds glslang's built-in symbol tables for `language` (about 100 ms for GLSL 450/Vulkan, 30 ms
// for HLSL, once per process) by compiling a trivial shader, so that a spare thread can pay that
// while the first preset is still being emitted. Later calls for the same language return at once.
void prepare_compiler(SourceLanguage language);

}  // namespace toonc
