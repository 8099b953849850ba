// The hatching layer of a style (preset section `hatching`, docs/preset.md#hatching): stylized,
// patterned shadows drawn over the toon shading, as in the study's week 4.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "style/field_defaults.h"

namespace toonc {

// How the layer is drawn: "layered" is a second draw blended over the toon pass (Godot: the
// toon material's next_pass with an alpha mask, as in the study); "folded" mixes the ink into the
// toon pass itself: one draw, no hatch pass (docs/hatching.md#one-pass-folded).
enum class HatchPasses { Layered, Folded };
// Where the pattern lives: on the screen (from the fragment position, aspect-stable) or on the
// object (triplanar projection of object-space position).
enum class HatchSpace { Screen, Object };
// What the pattern is made of: a texture whose R, G, B hold three patterns for light, mid and
// deep shade; a threshold (gradient) texture whose texels draw once the shadow is deeper than
// their value (the study's final approach); or a pattern computed in the shader.
enum class HatchSourceKind { RgbTexture, ThresholdTexture, Procedural };
enum class HatchPattern { Lines, CrossHatch, Dots };
// How deep the shade is: from the banded diffuse (steps, as in the study) or from the smooth
// N.L, so the density follows the shading continuously (tonal art maps, Praun et al. 2001).
enum class HatchTone { Banded, Continuous };

struct HatchSource {
  HatchSourceKind kind = static_cast<HatchSourceKind>(field_default_choice("/hatching/source/kind"));
  // Texture kinds: "generated" (toonc draws it, lib/texture/) or the user's PNG. `texture_path`
  // is the path as written in the preset; `resolved_path` the checked file it names (relative
  // to the working directory, resolved against the preset's folder).
  // `png` holds the file's bytes exactly as the reader checked them (read once, through one
  // descriptor: lib/io/file_io.h); the build ships and the renderer decodes these, never the
  // path again.
  bool generated = true;
  std::string texture_path;
  std::string resolved_path;
  std::vector<uint8_t> png;
  HatchPattern pattern = static_cast<HatchPattern>(field_default_choice("/hatching/source/pattern"));  // procedural kind,
                                                  // and the generated textures' strokes
  int texture_size = static_cast<int>(field_default("/hatching/source/texture_size"));  // generated: width = height,
                                                                                       // a power of two
};

struct HatchStyle {
  bool enabled = false;
  HatchPasses passes = static_cast<HatchPasses>(field_default_choice("/hatching/passes"));
  HatchSpace space = static_cast<HatchSpace>(field_default_choice("/hatching/space"));
  double scale = field_default("/hatching/scale");             // screen: one pattern tile as a fraction of the viewport height;
                                   // object: one tile in object units
  double rotation_degrees = field_default("/hatching/rotation_degrees");  // pattern rotation, counter-clockwise
  HatchSource source;
  HatchTone tone = static_cast<HatchTone>(field_default_choice("/hatching/tone"));
  std::array<double, 3> shadow_color = field_default_color("/hatching/shadow_color");  // sRGB-encoded ink color
  double opacity = field_default("/hatching/opacity");  // ink alpha in the deepest shade
  double light_shade_opacity = field_default("/hatching/light_shade_opacity");  // ink alpha in the lightest shade
  double max_density = field_default("/hatching/max_density");  // ink coverage at depth 1
  double tone_start = field_default("/hatching/tone_start");  // continuous tone: N.L above which no ink is drawn
  double edge_softness = field_default("/hatching/edge_softness");  // a stroke's edge in pattern-value units
};

}  // namespace toonc
