#include "plan/resources.h"

#include <algorithm>

#include "plan/plan_hatch.h"

namespace toonc {
namespace {

enum class Layout { Every, Geometry, Screen };  // which passes' set 0 a resource belongs to

struct ResourceRow {
  ResourceId id;
  Layout layout;
  const char* name;
  const char* sampler;  // nullptr: read texel by texel
  const char* block;    // nullptr: no block of its own
  TextureFilter filter;
  TextureAddress address;
  ResourceSource source;
  const char* file;
  const char* comment;
  const char* godot_comment;
  bool srgb = false;
  const char* godot_hint = "";
};

// The one table of resources, in set-0 layout order (see ResourceId).
const ResourceRow kResources[] = {
    {ResourceId::Frame, Layout::Every, "Frame", nullptr, nullptr, TextureFilter::Linear, TextureAddress::ClampToEdge,
     ResourceSource::Host, "", "Per-draw camera, viewport and lights (docs/shader-interface.md).", ""},
    {ResourceId::Material, Layout::Every, "", nullptr, nullptr, TextureFilter::Linear, TextureAddress::ClampToEdge,
     ResourceSource::Host, "", "The look: the preset's values, set by the host (defaults in manifest.json).", ""},
    {ResourceId::BandCurve, Layout::Geometry, "band_curve", "band_curve_sampler", nullptr, TextureFilter::Linear,
     TextureAddress::ClampToEdge, ResourceSource::Generated, "textures/band_curve.png",
     "The band curve LUT: lut_size x 1, red channel.",
     "The band curve (a CurveTexture in the material), sampled at texel centres only."},
    {ResourceId::ShadowMap, Layout::Geometry, "shadow_map", "shadow_sampler", "Shadow", TextureFilter::Linear,
     TextureAddress::ClampToEdge, ResourceSource::Host, "",
     "Depth of the scene seen from light 0, and the matrix from view space to its clip space.", ""},
    {ResourceId::HatchPattern, Layout::Geometry, "hatch_pattern", "hatch_pattern_sampler", nullptr,
     TextureFilter::LinearMipmaps, TextureAddress::Repeat, ResourceSource::Generated, kHatchTexturePath,
     "The hatch pattern (textures/hatch_pattern.png), tiled: repeat addressing, trilinear mipmaps.",
     "The hatch pattern (textures/hatch_pattern.png): data, not color, tiled with mipmaps."},
    {ResourceId::BaseMap, Layout::Geometry, "base_map", "base_map_sampler", nullptr, TextureFilter::LinearMipmaps,
     TextureAddress::Repeat, ResourceSource::PresetFile, "textures/base_map.png",
     "maps.base: the albedo texture (sRGB), times base_color; alpha for maps.alpha.",
     "maps.base: the albedo texture, times base_color; alpha for maps.alpha.", true, "source_color, hint_default_white"},
    {ResourceId::ShadeMap, Layout::Geometry, "shade_map", "shade_map_sampler", nullptr, TextureFilter::LinearMipmaps,
     TextureAddress::Repeat, ResourceSource::PresetFile, "textures/shade_map.png",
     "maps.shade: the shade texture (sRGB), times shade_color and the band colors below the top band.",
     "maps.shade: the shade texture, times shade_color and the band colors below the top band.", true,
     "source_color, hint_default_white"},
    {ResourceId::NormalMap, Layout::Geometry, "normal_map", "normal_map_sampler", nullptr, TextureFilter::LinearMipmaps,
     TextureAddress::Repeat, ResourceSource::PresetFile, "textures/normal_map.png",
     "maps.normal: the tangent-space normal map (data; MikkTSpace, +Y = bitangent).",
     "maps.normal: the tangent-space normal map (MikkTSpace, +Y = bitangent), through NORMAL_MAP.", false,
     "hint_normal"},
    {ResourceId::ControlMap, Layout::Geometry, "control_map", "control_map_sampler", nullptr,
     TextureFilter::LinearMipmaps, TextureAddress::Repeat, ResourceSource::PresetFile, "textures/control_map.png",
     "maps.control: the control texture (data), one channel per control.",
     "maps.control: the control texture (data), one channel per control.", false, "hint_default_white"},
    {ResourceId::EmissionMap, Layout::Geometry, "emission_map", "emission_map_sampler", nullptr,
     TextureFilter::LinearMipmaps, TextureAddress::Repeat, ResourceSource::PresetFile, "textures/emission_map.png",
     "maps.emission: the emission texture (sRGB), added after lighting.",
     "maps.emission: the emission texture, added after lighting.", true, "source_color, hint_default_black"},
    {ResourceId::SceneColor, Layout::Screen, "scene_color", nullptr, nullptr, TextureFilter::Nearest,
     TextureAddress::ClampToEdge, ResourceSource::Host, "", "linear RGB, HDR allowed", ""},
    {ResourceId::SceneNormal, Layout::Screen, "scene_normal", nullptr, nullptr, TextureFilter::Nearest,
     TextureAddress::ClampToEdge, ResourceSource::Host, "", "view-space normal * 0.5 + 0.5", ""},
    {ResourceId::SceneDepth, Layout::Screen, "scene_depth", nullptr, nullptr, TextureFilter::Nearest,
     TextureAddress::ClampToEdge, ResourceSource::Host, "", "the depth buffer: NDC z, [0, 1]", ""},
    {ResourceId::EdgeMask, Layout::Screen, "edge_mask", nullptr, nullptr, TextureFilter::Nearest,
     TextureAddress::ClampToEdge, ResourceSource::Host, "", "edges_ps's output (alpha = mask)", ""},
};

const ResourceRow& row(ResourceId id) {
  for (const auto& r : kResources)
    if (r.id == id) return r;
  return kResources[0];  // unreachable: every ResourceId has a row
}

}  // namespace

ResourceSpec make_resource(ResourceId id) {
  const ResourceRow& r = row(id);
  ResourceSpec s;
  s.id = id;
  s.name = r.name;
  s.sampler = r.sampler ? r.sampler : "";
  s.block = r.block ? r.block : "";
  if (id == ResourceId::ShadowMap)
    s.block_members = {{"mat4", "view_to_shadow", "", 0},
                       {"vec4", "shadow_params", "x: depth bias (map depth units), y: PCF radius in texels (0 = one tap)", 0}};
  if (id == ResourceId::Frame)  // docs/shader-interface.md, in order
    s.block_members = {
        {"mat4", "model_view", "object -> view space", 0},
        {"mat4", "projection", "view -> clip space (Vulkan clip: y down, z in [0, 1])", 0},
        {"mat4", "normal_matrix", "inverse-transpose of model_view (upper 3x3 used)", 0},
        {"vec4", "viewport", "(width, height, 1 / width, 1 / height) in pixels", 0},
        {"vec4", "light_position", "view space; w = 0: unit vector toward the light, w = 1: position", 4},
        {"vec4", "light_color", "linear RGB radiance; w = point light range", 4},
        {"ivec4", "light_count", "x = number of active lights, 0..4", 0},
    };
  s.filter = r.filter;
  s.address = r.address;
  s.source = r.source;
  s.file = r.file;
  s.comment = r.comment;
  s.godot_comment = r.godot_comment;
  s.srgb = r.srgb;
  s.godot_hint = r.godot_hint;
  return s;
}

void allocate_bindings(std::vector<ResourceSpec>& resources) {
  std::stable_sort(resources.begin(), resources.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  bool screen = false;
  for (const auto& res : resources) screen = screen || row(res.id).layout == Layout::Screen;
  int next = 0;
  for (const auto& r : kResources) {
    if (r.layout != Layout::Every && (r.layout == Layout::Screen) != screen) continue;
    int binding = next++;  // the block itself for Frame and Material
    int sampler = r.sampler ? next++ : -1;
    int block = r.block ? next++ : -1;
    for (auto& res : resources)
      if (res.id == r.id) res.binding = binding, res.sampler_binding = sampler, res.block_binding = block;
  }
}

bool is_map(ResourceId id) {
  for (ResourceId m : kMapResources)
    if (m == id) return true;
  return false;
}

bool resource_for_name(const std::string& name, ResourceSpec* out) {
  for (const auto& r : kResources) {
    bool named = (r.name == name && r.id != ResourceId::Material) || (r.sampler && name == r.sampler) ||
                 (r.block && name == r.block);
    if (!named) continue;
    *out = make_resource(r.id);
    return true;
  }
  return false;
}

const char* filter_name(TextureFilter f) {
  switch (f) {
    case TextureFilter::Linear: return "linear";
    case TextureFilter::LinearMipmaps: return "linear, mipmaps linear";
    case TextureFilter::Nearest: return "nearest";
    case TextureFilter::NearestMipmaps: return "nearest, mipmaps linear";
  }
  return "?";
}

const char* address_name(TextureAddress a) {
  switch (a) {
    case TextureAddress::ClampToEdge: return "clamp_to_edge";
    case TextureAddress::Repeat: return "repeat";
  }
  return "?";
}

const char* source_name(ResourceSource s) {
  switch (s) {
    case ResourceSource::Generated: return "generated";
    case ResourceSource::PresetFile: return "preset file";
    case ResourceSource::Host: return "host";
  }
  return "?";
}

}  // namespace toonc
