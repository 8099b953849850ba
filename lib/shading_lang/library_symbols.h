// What the shading library may call and read besides its own functions, declared once:
// - the intrinsics of the subset, with their spelling in each target language;
// - the hooks: functions the library calls that each target's skeleton defines (texture reads,
//   which no two languages spell alike);
// - the globals: the uniforms of the plan (given by the emitter, lib/emit/shader_context.cpp).
// A call or a name outside these tables is a positioned error in the library.
#pragma once

#include <string>
#include <vector>

#include "shading_lang/library_tree.h"

namespace toonc::shading {

struct IntrinsicSpec {
  const char* name;  // GLSL spelling, the library's
  int min_args, max_args;
  // Gen: the result has the type of the widest argument (scalars go with vectors: clamp(v, 0.0, 1.0));
  // Float: a float whatever the arguments (length, dot, distance).
  enum class Result { Gen, Float } result;
  bool ints;         // also takes int / ivec arguments (min, max, clamp, abs)
  const char* hlsl;  // the HLSL spelling
  const char* wgsl;  // the WGSL spelling
  // WGSL has no scalar-with-vector overloads (clamp(vec3f, 0.0, 1.0) is an error there): the
  // writer splats a scalar argument to the result's vector type.
  bool splat_scalars;
};

// Null when `name` is not an intrinsic of the subset.
const IntrinsicSpec* find_intrinsic(const std::string& name);

struct HookSpec {
  const char* name;
  const char* return_type;          // GLSL spelling
  std::vector<const char*> params;  // GLSL spellings
  const char* supplied_by;          // which skeleton piece defines it, for the error message
};

// Every hook a skeleton supplies, in one table (lib/shading_lang/library_symbols.cpp).
const std::vector<HookSpec>& skeleton_hooks();
const HookSpec* find_hook(const std::string& name);

// A uniform or Frame block member the library reads by name.
struct Global {
  std::string name;
  Type type;
};

// "float", "vec3", "ivec4", ... -> the type; Scalar::Void with size 0 when `name` is no type of
// the subset.
Type type_from_name(const std::string& name);

// GLSL words that name types or features outside the subset, each with why (matrix types,
// textures, preprocessor...), for a clearer error than "unknown name". Null when not refused.
const char* refused_word(const std::string& word);

// Whether `name` is reserved or a keyword in a target language (WGSL, HLSL), so the library
// cannot use it as a name.
bool reserved_in_a_target(const std::string& name);

}  // namespace toonc::shading
