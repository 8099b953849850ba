// Prints a checked shading-library tree (library_tree.h) in one target language, keeping the
// library's names, comments, blank lines and line breaks:
// - GLSL (and Godot's shading language, which shares the subset): the library as written;
// - HLSL: types and intrinsics renamed (vec3 -> float3, mix -> lerp), one-argument vector
//   constructors as casts ((float3)(x));
// - WGSL: `fn name(p: f32) -> vec3f`, `let` for locals never written again and `var` for the
//   others, out / inout parameters as `ptr<function, T>` (callers pass `&local`), the ternary as
//   select(), scalars splatted where WGSL has no scalar-with-vector overload, and uniforms read
//   through their block (`material.band_threshold`, `frame.light_count`).
#pragma once

#include <string>

#include "shading_lang/library_tree.h"

namespace toonc::shading {

enum class Language { Glsl, Hlsl, Wgsl };

struct WriterOptions {
  Language language = Language::Glsl;
  // WGSL: how a uniform the library reads by name is spelled (e.g. "material.band_threshold");
  // null: the name itself.
  std::string (*global_spelling)(const std::string& name, const void* user) = nullptr;
  const void* user = nullptr;
};

// The piece without a trailing newline.
std::string write_library(const Library& library, const WriterOptions& options);

// A type in the target's spelling: "vec3" / "float3" / "vec3f".
std::string type_name(const Type& type, Language language);

}  // namespace toonc::shading
