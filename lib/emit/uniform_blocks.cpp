#include "emit/uniform_blocks.h"

#include <algorithm>
#include <tuple>

#include "emit/shader_context.h"
#include "style/preset_fields.h"

namespace toonc {
namespace {

struct FrameField {
  const char* glsl_type;
  const char* hlsl_type;
  const char* name;
  int array_size;  // 0 = not an array
  const char* comment;
};

// The Frame block of docs/shader-interface.md, in order.
constexpr FrameField kFrameFields[] = {
    {"mat4", "float4x4", "model_view", 0, "object -> view space"},
    {"mat4", "float4x4", "projection", 0, "view -> clip space (Vulkan clip: y down, z in [0, 1])"},
    {"mat4", "float4x4", "normal_matrix", 0, "inverse-transpose of model_view (upper 3x3 used)"},
    {"vec4", "float4", "viewport", 0, "(width, height, 1 / width, 1 / height) in pixels"},
    {"vec4", "float4", "light_position", 4, "view space; w = 0: unit vector toward the light, w = 1: position"},
    {"vec4", "float4", "light_color", 4, "linear RGB radiance; w = point light range"},
    {"ivec4", "int4", "light_count", 0, "x = number of active lights, 0..4"},
};

std::string block_open(Target target, const std::string& name, int binding) {
  std::string b = std::to_string(binding);
  if (target == Target::Hlsl) return "[[vk::binding(" + b + ", 0)]] cbuffer " + name + " : register(b" + b + ") {\n";
  return "layout(std140, set = 0, binding = " + b + ") uniform " + name + " {\n";
}

std::string uniform_comment(const UniformSpec& u) {
  if (u.type == UniformType::Color) return u.comment + "; linear RGB";
  return "[" + format_float(u.min) + ", " + format_float(u.max) + "] " + u.comment;
}

}  // namespace

std::string frame_block(Target target) {
  std::string out = "// Per-draw camera, viewport and lights (docs/shader-interface.md).\n";
  out += block_open(target, "Frame", 0);
  for (const auto& f : kFrameFields) {
    std::string decl = std::string(target == Target::Hlsl ? f.hlsl_type : f.glsl_type) + " " + f.name;
    if (f.array_size) decl += "[" + std::to_string(f.array_size) + "]";
    out += "\t" + decl + ";  // " + f.comment + "\n";
  }
  out += "};";
  return out;
}

// `const vec3 name = vec3(...);  // comment` in the target's spelling, with the linear value.
std::string baked_constants(const PassPlan& pass, Target target) {
  std::string out = "// The look, baked from the preset (toonc build --bake): constants, not uniforms.\n";
  for (const auto& u : pass.uniforms) {
    std::vector<double> v = u.shader_value();
    std::string value = u.type == UniformType::Color ? format_vec3(v) : format_float(v[0]);
    std::string type = u.type == UniformType::Color ? "vec3" : "float";
    if (target == Target::Hlsl) {
      if (u.type == UniformType::Color) value = "float3" + value.substr(4);
      type = u.type == UniformType::Color ? "float3" : "float";
    }
    out += std::string(target == Target::Hlsl ? "static const " : "const ") + type + " " + u.name + " = " + value +
           ";  // " + uniform_comment(u) + "\n";
  }
  if (!out.empty()) out.pop_back();
  return out;
}

std::string material_block(const PassPlan& pass, Target target, bool baked) {
  if (baked) return baked_constants(pass, target);
  std::string out = "// The look: the preset's values, set by the host (defaults in manifest.json).\n";
  out += block_open(target, pass.material_block, 1);
  for (const auto& u : pass.uniforms) {
    const char* type = u.type == UniformType::Color ? (target == Target::Hlsl ? "float3" : "vec3") : "float";
    out += "\t" + std::string(type) + " " + u.name + ";  // " + uniform_comment(u) + "\n";
  }
  out += "};";
  return out;
}

namespace {

// Where a uniform sits in the preset: its field table row and, for band rows, the band. Godot's
// inspector lists the uniforms in this order (the GLSL/HLSL blocks keep their packing order).
struct PresetPlace {
  size_t row = 0, band = 0, band_row = 0;
  bool operator<(const PresetPlace& o) const {
    return std::tie(row, band, band_row) < std::tie(o.row, o.band, o.band_row);
  }
};

PresetPlace preset_place(const UniformSpec& u) {
  const FieldDef* f = find_preset_field(u.preset_field);
  if (!f) return {SIZE_MAX, 0, 0};
  size_t star = f->path.find('*');
  if (star == std::string_view::npos) return {field_order(*f), 0, 0};
  const FieldDef& array = preset_field(f->path.substr(0, star - 1));
  size_t band = std::stoul(u.preset_field.substr(star));
  return {field_order(array), band, field_order(*f)};
}

// The inspector group: the preset section the field lives in; the top-level colors are "surface".
std::string inspector_group(const UniformSpec& u) {
  std::string_view path = u.preset_field;
  size_t second = path.find('/', 1);
  return second == std::string_view::npos ? "surface" : std::string(path.substr(1, second - 1));
}

std::vector<const UniformSpec*> in_preset_order(const PassPlan& pass) {
  std::vector<const UniformSpec*> out;
  for (const auto& u : pass.uniforms) out.push_back(&u);
  std::stable_sort(out.begin(), out.end(),
                   [](const UniformSpec* a, const UniformSpec* b) { return preset_place(*a) < preset_place(*b); });
  return out;
}

std::string godot_uniform(const UniformSpec& u) {
  // `/** ... */` right above a uniform is its tooltip in Godot's inspector (Godot 4.4+).
  std::string out = "/** " + u.comment + " */\n";
  if (u.type == UniformType::Color)
    return out + "uniform vec3 " + u.name + " : source_color = " + format_vec3(u.value) + ";\n";
  double step = (u.max - u.min) > 10 ? 0.01 : 0.001;
  return out + "uniform float " + u.name + " : hint_range(" + format_float(u.min) + ", " + format_float(u.max) +
         ", " + format_float(step) + ") = " + format_float(u.value[0]) + ";\n";
}

}  // namespace

// In the preset's order, one `group_uniforms` heading per preset section, so the inspector reads
// like the preset (base colors, diffuse, specular, rim, ...).
std::string godot_uniforms(const PassPlan& pass, bool baked) {
  if (baked) return baked_constants(pass, Target::Godot);
  std::string out, group;
  for (const UniformSpec* u : in_preset_order(pass)) {
    std::string g = inspector_group(*u);
    if (g != group) out += (group.empty() ? "" : "\n") + std::string("group_uniforms ") + g + ";\n";
    group = g;
    out += godot_uniform(*u);
  }
  if (!group.empty()) out += "group_uniforms;";
  return out;
}

}  // namespace toonc
