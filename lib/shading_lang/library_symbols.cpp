#include "shading_lang/library_symbols.h"

#include <map>
#include <set>

namespace toonc::shading {
namespace {

using R = IntrinsicSpec::Result;

// The intrinsics of the subset: the ones the library uses, plus their close relatives.
const IntrinsicSpec kIntrinsics[] = {
    {"abs", 1, 1, R::Gen, true, "abs", "abs", false},
    {"sign", 1, 1, R::Gen, false, "sign", "sign", false},
    {"floor", 1, 1, R::Gen, false, "floor", "floor", false},
    {"ceil", 1, 1, R::Gen, false, "ceil", "ceil", false},
    {"fract", 1, 1, R::Gen, false, "frac", "fract", false},
    {"sqrt", 1, 1, R::Gen, false, "sqrt", "sqrt", false},
    {"inversesqrt", 1, 1, R::Gen, false, "rsqrt", "inverseSqrt", false},
    {"exp2", 1, 1, R::Gen, false, "exp2", "exp2", false},
    {"log2", 1, 1, R::Gen, false, "log2", "log2", false},
    {"sin", 1, 1, R::Gen, false, "sin", "sin", false},
    {"cos", 1, 1, R::Gen, false, "cos", "cos", false},
    {"radians", 1, 1, R::Gen, false, "radians", "radians", false},
    {"normalize", 1, 1, R::Gen, false, "normalize", "normalize", false},
    {"dFdx", 1, 1, R::Gen, false, "ddx", "dpdx", false},
    {"dFdy", 1, 1, R::Gen, false, "ddy", "dpdy", false},
    {"fwidth", 1, 1, R::Gen, false, "fwidth", "fwidth", false},
    {"min", 2, 2, R::Gen, true, "min", "min", true},
    {"max", 2, 2, R::Gen, true, "max", "max", true},
    {"pow", 2, 2, R::Gen, false, "pow", "pow", true},
    {"step", 2, 2, R::Gen, false, "step", "step", true},
    {"clamp", 3, 3, R::Gen, true, "clamp", "clamp", true},
    // mix(v, w, s) is an overload of WGSL's mix itself: only its first two arguments splat.
    {"mix", 3, 3, R::Gen, false, "lerp", "mix", true},
    {"smoothstep", 3, 3, R::Gen, false, "smoothstep", "smoothstep", true},
    {"length", 1, 1, R::Float, false, "length", "length", false},
    {"distance", 2, 2, R::Float, false, "distance", "distance", false},
    {"dot", 2, 2, R::Float, false, "dot", "dot", false},
    // Of two vec3 only (the parser checks): the normal map's bitangent.
    {"cross", 2, 2, R::Gen, false, "cross", "cross", false},
};

}  // namespace

const IntrinsicSpec* find_intrinsic(const std::string& name) {
  for (const auto& i : kIntrinsics)
    if (name == i.name) return &i;
  return nullptr;
}

const std::vector<HookSpec>& skeleton_hooks() {
  static const std::vector<HookSpec> hooks = {
      {"edge_fetch_color", "vec3", {"ivec2"}, "templates/<target>/edge_fetches"},
      {"edge_fetch_normal", "vec3", {"ivec2"}, "templates/<target>/edge_fetches"},
      {"edge_fetch_ndc_depth", "float", {"ivec2"}, "templates/<target>/edge_fetches"},
      {"edge_dilate_source", "float", {"ivec2", "ivec2", "vec2", "vec4"}, "templates/<target>/edge_fetches"},
      {"toon_sample_band_curve", "float", {"float"}, "templates/<target>/band_curve_sampler"},
      {"toon_received_shadow", "float", {"vec3", "vec3"}, "templates/<target>/received_shadow"},
      {"hatch_texel", "vec4", {"vec2", "float"}, "the hatch and toon skeletons (templates/<target>/hatch, toon)"},
      {"hatch_texture_size", "float", {}, "the hatch and toon skeletons (templates/<target>/hatch, toon)"},
      // One filtered read per texture map (lib/plan/plan_maps.cpp names them), at its coordinates.
      {"base_map_texel", "vec4", {"vec2"}, "templates/<target>/map_texel"},
      {"shade_map_texel", "vec4", {"vec2"}, "templates/<target>/map_texel"},
      {"normal_map_texel", "vec4", {"vec2"}, "templates/<target>/map_texel"},
      {"emission_map_texel", "vec4", {"vec2"}, "templates/<target>/map_texel"},
      {"control_map_texel", "vec4", {"vec2"}, "templates/<target>/map_texel"},
  };
  return hooks;
}

const HookSpec* find_hook(const std::string& name) {
  for (const auto& h : skeleton_hooks())
    if (name == h.name) return &h;
  return nullptr;
}

Type type_from_name(const std::string& name) {
  static const std::map<std::string, Type> kTypes = {
      {"void", {Scalar::Void, 1, 0}},  {"bool", {Scalar::Bool, 1, 0}},  {"int", {Scalar::Int, 1, 0}},
      {"uint", {Scalar::Uint, 1, 0}},  {"float", {Scalar::Float, 1, 0}}, {"vec2", {Scalar::Float, 2, 0}},
      {"vec3", {Scalar::Float, 3, 0}}, {"vec4", {Scalar::Float, 4, 0}},  {"ivec2", {Scalar::Int, 2, 0}},
      {"ivec3", {Scalar::Int, 3, 0}},  {"ivec4", {Scalar::Int, 4, 0}},   {"uvec2", {Scalar::Uint, 2, 0}},
      {"uvec3", {Scalar::Uint, 3, 0}}, {"uvec4", {Scalar::Uint, 4, 0}},  {"bvec2", {Scalar::Bool, 2, 0}},
      {"bvec3", {Scalar::Bool, 3, 0}}, {"bvec4", {Scalar::Bool, 4, 0}}};
  auto it = kTypes.find(name);
  return it == kTypes.end() ? Type{Scalar::Void, 0, 0} : it->second;
}

std::string glsl_type_name(const Type& t) {
  if (t.is_struct()) return t.struct_name;
  static const char* kScalar[] = {"void", "bool", "int", "uint", "float"};
  static const char* kPrefix[] = {"", "b", "i", "u", ""};
  int s = static_cast<int>(t.scalar);
  if (t.size == 1) return kScalar[s];
  return std::string(kPrefix[s]) + "vec" + std::to_string(t.size);
}

const char* refused_word(const std::string& word) {
  static const std::map<std::string, const char*> kRefused = {
      {"mat2", "matrix types are outside the subset (skeletons do the matrix math)"},
      {"mat3", "matrix types are outside the subset (skeletons do the matrix math)"},
      {"mat4", "matrix types are outside the subset (skeletons do the matrix math)"},
      {"sampler2D", "textures are read by skeleton hooks (lib/shading_lang/library_symbols.cpp), not the library"},
      {"texture2D", "textures are read by skeleton hooks (lib/shading_lang/library_symbols.cpp), not the library"},
      {"texture", "textures are read by skeleton hooks (lib/shading_lang/library_symbols.cpp), not the library"},
      {"textureLod", "textures are read by skeleton hooks (lib/shading_lang/library_symbols.cpp), not the library"},
      {"texelFetch", "textures are read by skeleton hooks (lib/shading_lang/library_symbols.cpp), not the library"},
      {"uniform", "uniforms are declared by the skeletons, from the plan"},
      {"layout", "declarations with layouts belong to the skeletons"},
      {"const", "constants are outside the subset: write the value or make it a uniform"},
      {"while", "only `for` loops are in the subset"},
      {"do", "only `for` loops are in the subset"},
      {"switch", "`switch` is outside the subset: use if / else"},
      {"discard", "`discard` belongs to the skeletons"},
      {"break", "`break` is outside the subset"},
      {"continue", "`continue` is outside the subset"},
      {"mod", "`mod` differs between GLSL, HLSL and WGSL for negative values: write x - y * floor(x / y)"},
      {"atan", "`atan` takes its arguments in a different order in HLSL (atan2): outside the subset"},
      {"lessThan", "vector comparisons are outside the subset"},
      {"greaterThan", "vector comparisons are outside the subset"},
      {"equal", "vector comparisons are outside the subset"},
      {"notEqual", "vector comparisons are outside the subset"},
      {"gl_FragCoord", "built-in inputs belong to the skeletons: pass the value as a parameter"},
      {"gl_Position", "built-in outputs belong to the skeletons"},
  };
  auto it = kRefused.find(word);
  return it == kRefused.end() ? nullptr : it->second;
}

bool reserved_in_a_target(const std::string& name) {
  // WGSL keywords and reserved words, and HLSL keywords, that read as ordinary names in GLSL.
  static const std::set<std::string> kReserved = {
      "var", "let", "fn", "loop", "override", "ptr", "array", "enable", "requires", "alias", "diagnostic",
      "target", "filter", "pass", "set", "type", "self", "module", "meta", "match", "shared", "static",
      "unorm", "snorm", "sample", "line", "point", "triangle", "vector", "matrix", "half", "double", "string",
      "packoffset", "register", "texture", "sampler", "cbuffer", "groupshared", "precise", "row_major",
      "column_major", "lerp", "frac", "rsqrt", "select", "bitcast", "f32", "i32", "u32", "vec2f", "vec3f",
      "vec4f", "vec2i", "float2", "float3", "float4", "int2", "int3", "int4"};
  return kReserved.count(name) != 0;
}

}  // namespace toonc::shading
