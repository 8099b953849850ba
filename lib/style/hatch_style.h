// The hatching layer of a style (preset section `hatching`, docs/preset.md#hatching): stylized,
// patterned shadows drawn over the toon shading, as in the study's week 4.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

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
  HatchSourceKind kind = HatchSourceKind::ThresholdTexture;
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
  HatchPattern pattern = HatchPattern::Lines;  // procedural kind, and the generated textures' strokes
  int texture_size = 256;                       // generated textures: width = height, a power of two
};

struct HatchStyle {
  bool enabled = false;
  HatchPasses passes = HatchPasses::Layered;
  HatchSpace space = HatchSpace::Screen;
  double scale = 0.15;             // screen: one pattern tile as a fraction of the viewport height;
                                   // object: one tile in object units
  double rotation_degrees = 0.0;   // pattern rotation, counter-clockwise
  HatchSource source;
  HatchTone tone = HatchTone::Banded;
  double shadow_color[3] = {0.08, 0.07, 0.12};  // sRGB-encoded ink color
  double opacity = 1.0;            // ink alpha in the deepest shade
  double light_shade_opacity = 0.45;  // ink alpha in the lightest shade: less pronounced there
  double max_density = 0.6;        // ink coverage at depth 1 (the study capped it at 0.9)
  double tone_start = 0.6;         // continuous tone: N.L above which no ink is drawn
  double edge_softness = 0.04;     // width of a stroke's edge in pattern-value units (0 = hard)
};

}  // namespace toonc
