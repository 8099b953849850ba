// The style model: a preset after reading and checking, in plain C++ values with every default
// filled in (the defaults come from the field table, style/preset_fields.h). Later stages
// (plan, emitters, renderer, reference) read only this, never JSON.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "diag/diagnostics.h"
#include "style/hatch_style.h"
#include "style/map_style.h"
#include "style/field_defaults.h"

namespace toonc {

// An sRGB-encoded color as written in the preset, each channel in [0, 1].
struct Color {
  double r = 0, g = 0, b = 0;
  bool operator==(const Color&) const = default;
};

// A color default of the field table (style/preset_fields.h).
inline Color default_color(std::string_view path) {
  std::array<double, 3> c = field_default_color(path);
  return {c[0], c[1], c[2]};
}

enum class BandMode { Step, Bands, Curve };
enum class BandShape { Flat, Graded };
enum class ShadowMode { None, Fold, After };
enum class MultiLightPolicy { PerLight, Accumulate };
enum class OutlineUnit { Model, Pixels };
enum class OutlineNormals { Mesh, Smoothed };  // field table order: mesh|smoothed

struct Band {
  double threshold = 0.5;
  Color color;
};

struct CurvePoint {
  double x = 0, y = 0;
};

struct DiffuseStyle {
  BandMode mode = static_cast<BandMode>(field_default_choice("/diffuse/mode"));
  BandShape shape = static_cast<BandShape>(field_default_choice("/diffuse/shape"));
  double threshold = field_default("/diffuse/threshold");  // step mode
  std::vector<Band> bands;           // bands mode, thresholds ascending
  std::vector<CurvePoint> curve;     // curve mode, x ascending, covering [0, 1]
  bool log2_remap = false;           // curve mode: the study's clamp(log2(1 + c), 0, 1)
  int lut_size = static_cast<int>(field_default("/diffuse/curve/lut_size"));  // curve mode: texels in the baked LUT
  double feather_px = field_default("/diffuse/feather_px");  // anti-aliasing width of band edges, in pixels
};

struct SpecularStyle {
  bool enabled = false;
  double gloss = field_default("/specular/gloss");          // exponent is gloss^2 (the study's pow(x, gloss * gloss))
  double threshold = field_default("/specular/threshold");  // toon step on the Blinn-Phong term
  double strength = field_default("/specular/strength");
  Color color = default_color("/specular/color");
  double feather_px = field_default("/specular/feather_px");
};

struct RimStyle {
  bool enabled = false;
  double threshold = field_default("/rim/threshold");  // larger: a wider rim
  double spread = field_default("/rim/spread");  // larger: the rim reaches further into the shade (pow(N.L, 1 - spread))
  double lift = field_default("/rim/lift");  // added to 1 - N.V: the rim reaches onto surfaces facing the camera
  double strength = field_default("/rim/strength");
  Color color = default_color("/rim/color");
  BandShape shape = static_cast<BandShape>(field_default_choice("/rim/shape"));
  double feather_px = field_default("/rim/feather_px");
};

struct OutlineStyle {
  bool enabled = false;
  OutlineUnit unit = static_cast<OutlineUnit>(field_default_choice("/outline/unit"));
  OutlineNormals normals = static_cast<OutlineNormals>(field_default_choice("/outline/normals"));
  double width = field_default("/outline/width");  // pixels or object units, by `unit`
  Color color = default_color("/outline/color");
  double fade_distance = field_default("/outline/fade_distance");  // pixels unit: beyond this view depth the width shrinks; 0 = never
};

}  // namespace toonc

#include "style/edge_style.h"  // uses Color, above

namespace toonc {

struct StyleModel {
  std::string name;         // identifier-safe, from the preset's `name`
  std::string source_file;  // the preset's path, for diagnostics
  std::string description;  // free text; never reaches shader code

  Color base_color = default_color("/base_color");
  Color shade_color = default_color("/shade_color");
  Color ambient_color = default_color("/ambient_color");
  DiffuseStyle diffuse;
  SpecularStyle specular;
  RimStyle rim;
  ShadowMode shadows = static_cast<ShadowMode>(field_default_choice("/shadows/received"));
  MultiLightPolicy multi_light = static_cast<MultiLightPolicy>(field_default_choice("/lights/policy"));
  bool clamp_light = field_default("/lights/clamp") != 0;  // clamp each light's contribution to [0, 1] (the study's "no emission")
  OutlineStyle outline;
  EdgeStyle edges;          // screen-space edge lines (style/edge_style.h)
  HatchStyle hatching;      // patterned shadows (lib/style/hatch_style.h)
  MapsStyle maps;           // texture maps and vertex-color controls (lib/style/map_style.h)
};

// sRGB transfer function, per channel.
double srgb_to_linear(double c);
Color to_linear(const Color& c);

}  // namespace toonc
