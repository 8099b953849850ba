// The style model: a preset after reading and checking, in plain C++ values with every default
// filled in. Later stages (plan, emitters, renderer, reference) read only this, never JSON.
#pragma once

#include <string>
#include <vector>

#include "diag/diagnostics.h"
#include "style/hatch_style.h"

namespace toonc {

// An sRGB-encoded color as written in the preset, each channel in [0, 1].
struct Color {
  double r = 0, g = 0, b = 0;
  bool operator==(const Color&) const = default;
};

enum class BandMode { Step, Bands, Curve };
enum class BandShape { Flat, Graded };
enum class ShadowMode { None, Fold, After };
enum class MultiLightPolicy { PerLight, Accumulate };
enum class OutlineUnit { Model, Pixels };

struct Band {
  double threshold = 0.5;
  Color color;
};

struct CurvePoint {
  double x = 0, y = 0;
};

struct DiffuseStyle {
  BandMode mode = BandMode::Step;
  BandShape shape = BandShape::Flat;
  double threshold = 0.5;            // step mode
  std::vector<Band> bands;           // bands mode, thresholds ascending
  std::vector<CurvePoint> curve;     // curve mode, x ascending, covering [0, 1]
  bool log2_remap = false;           // curve mode: the study's clamp(log2(1 + c), 0, 1)
  int lut_size = 256;                // curve mode: texels in the baked LUT
  double feather_px = 1.0;           // anti-aliasing width of band edges, in pixels
};

struct SpecularStyle {
  bool enabled = false;
  double gloss = 8.0;       // exponent is gloss^2 (the study's pow(x, gloss * gloss))
  double threshold = 0.5;   // toon step on the Blinn-Phong term
  double strength = 1.0;
  Color color{1, 1, 1};
  double feather_px = 1.0;
};

struct RimStyle {
  bool enabled = false;
  double threshold = 0.3;   // larger: a wider rim
  double spread = 0.5;      // larger: the rim reaches further into the shade (pow(N.L, 1 - spread))
  double strength = 1.0;
  Color color{1, 1, 1};
  BandShape shape = BandShape::Graded;
  double feather_px = 1.0;
};

struct OutlineStyle {
  bool enabled = false;
  OutlineUnit unit = OutlineUnit::Pixels;
  double width = 2.0;           // pixels or object units, by `unit`
  Color color{0, 0, 0};
  double fade_distance = 0.0;   // pixels unit: beyond this view depth the width shrinks; 0 = never
};

}  // namespace toonc

#include "style/edge_style.h"  // uses Color, above

namespace toonc {

struct StyleModel {
  std::string name;         // identifier-safe, from the preset's `name`
  std::string source_file;  // the preset's path, for diagnostics
  std::string description;  // free text; never reaches shader code

  Color base_color{0.8, 0.8, 0.8};
  Color shade_color{0.35, 0.35, 0.45};
  Color ambient_color{0.05, 0.05, 0.07};
  DiffuseStyle diffuse;
  SpecularStyle specular;
  RimStyle rim;
  ShadowMode shadows = ShadowMode::After;
  MultiLightPolicy multi_light = MultiLightPolicy::PerLight;
  bool clamp_light = true;  // clamp each light's contribution to [0, 1] (the study's "no emission")
  OutlineStyle outline;
  EdgeStyle edges;          // screen-space edge lines (style/edge_style.h)
  HatchStyle hatching;      // patterned shadows (lib/style/hatch_style.h)
};

// sRGB transfer function, per channel.
double srgb_to_linear(double c);
Color to_linear(const Color& c);

}  // namespace toonc
