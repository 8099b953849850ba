// The texture maps of a style (preset section `maps`, docs/preset.md#maps): the artist's
// textures that color and steer the toon model, as Godot's StandardMaterial3D, Unity Toon Shader
// 3, MToon and lilToon take them. Each map is optional; an absent one leaves no sampler, no
// uniform and no code (the plan has no feature for it).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "style/field_defaults.h"

namespace toonc {

enum class MapFilter { Linear, Nearest };
// How the base map's alpha cuts the surface: ignored, a hard cut at a threshold, or blended.
enum class AlphaMode { Opaque, Cutout };
// Where a control (shading shift, masks) reads its value: nowhere (the control is off), one
// channel of the control map, or one channel of the mesh's vertex colors. In the order of the
// field table's choices (/maps/control/shading_shift).
enum class ControlSource { None, MapR, MapG, MapB, MapA, VertexR, VertexG, VertexB, VertexA };

inline bool reads_map(ControlSource s) { return s >= ControlSource::MapR && s <= ControlSource::MapA; }
inline bool reads_vertex_color(ControlSource s) { return s >= ControlSource::VertexR; }
// 0..3 for r, g, b, a.
inline int control_channel(ControlSource s) {
  return reads_map(s) ? static_cast<int>(s) - 1 : reads_vertex_color(s) ? static_cast<int>(s) - 5 : -1;
}

// One texture map and how it is sampled. `png` holds the file's bytes exactly as the reader
// checked them (read once, lib/io/file_io.h); the build copies these to DIR/<name>/textures/ and
// the renderer and the reference decode them, never the path again.
struct TextureMap {
  bool present = false;
  std::string texture_path;   // as written in the preset (messages only)
  std::string resolved_path;  // the checked file
  std::vector<uint8_t> png;
  int width = 0, height = 0;
  double scale_u = 1, scale_v = 1, offset_u = 0, offset_v = 0;  // uv' = uv * scale + offset
  MapFilter filter = MapFilter::Linear;
  bool mipmaps = true;
  bool repeat = true;

  bool has_uv_transform() const { return scale_u != 1 || scale_v != 1 || offset_u != 0 || offset_v != 0; }
};

struct MapsStyle {
  TextureMap base;      // albedo, sRGB, times base_color; its alpha drives `alpha`
  TextureMap shade;     // sRGB, times shade_color and the band colors below the top band
  TextureMap normal;    // tangent space, MikkTSpace, OpenGL (+Y up) convention
  TextureMap control;   // data: one channel per control
  TextureMap emission;  // sRGB, added after lighting, never banded
  double normal_strength = field_default("/maps/normal/strength");
  double emission_strength = field_default("/maps/emission/strength");
  ControlSource shading_shift = static_cast<ControlSource>(field_default_choice("/maps/control/shading_shift"));
  ControlSource specular_mask = static_cast<ControlSource>(field_default_choice("/maps/control/specular_mask"));
  ControlSource rim_mask = static_cast<ControlSource>(field_default_choice("/maps/control/rim_mask"));
  double shading_shift_strength = field_default("/maps/control/shading_shift_strength");
  AlphaMode alpha = static_cast<AlphaMode>(field_default_choice("/maps/alpha/mode"));
  double alpha_threshold = field_default("/maps/alpha/threshold");
};

}  // namespace toonc
