// `toonc validate FILE...`: one shader file on disk, perhaps edited by hand, through the same
// validators `toonc build` runs on what it emits (glslang, spirv-val and SPIRV-Cross reflection
// for GLSL and HLSL; toonc's Godot lint for .gdshader). The language comes from the extension;
// HLSL entry points are given or found in the file.
#pragma once

#include <string>
#include <vector>

#include "diag/diagnostics.h"
#include "validate/glslang_compiler.h"

namespace toonc {

enum class ShaderFileKind { Godot, GlslVertex, GlslFragment, Hlsl, Unknown };

// From the extension: .gdshader, .vert, .frag, .hlsl.
ShaderFileKind shader_file_kind(const std::string& path);

struct EntryPoint {
  std::string name;
  ShaderStage stage = ShaderStage::Vertex;
};

// HLSL functions whose names say their stage: `*_vs`, `vs_*`, `VSMain` (vertex) and `*_ps`,
// `ps_*`, `PSMain`, `*_fs` (pixel), as toonc names them (`toon_vs`, `toon_ps`) and as common
// hand-written HLSL does. In file order.
std::vector<EntryPoint> find_hlsl_entry_points(const std::string& text);

// "name:vertex" / "name:pixel" (also "fragment"; "vs"/"ps"); false when malformed.
bool parse_entry_point(const std::string& spec, EntryPoint* out);

// Validates `text` (read from `display_path`); appends diagnostics and returns the number of
// stages (GLSL, HLSL) or files (Godot) checked. `entries` only matters for HLSL; empty means
// find them.
int validate_shader_file(const std::string& text, const std::string& display_path, ShaderFileKind kind,
                         std::vector<EntryPoint> entries, Diagnostics* diags);

}  // namespace toonc
