// Hatch pattern textures drawn by toonc (docs/preset.md#hatching, `toonc textures`), so a user
// needs no painting program. Every texture is square, a power of two, tileable (strokes wrap
// across the edges) and deterministic (the same bytes for the same request).
//
// The threshold texture holds nested stroke sets, the tonal-art-map idea of Praun et al. 2001:
// a texel's value is the density at which ink first reaches it. The lightest tone draws a few
// wide-spaced strokes; each deeper tone keeps those and adds more, so strokes never jump between
// tones. No stroke set is finer than 1/16 of the tile, so the pattern survives a few mip levels.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "image/image.h"
#include "style/hatch_style.h"

namespace toonc {

// Gray (R = G = B = value, A = 255): 0 where the first, lightest strokes run, 1 where no stroke
// ever draws. Ink at density t covers the texels whose value is below t.
ImageRGBA8 generate_threshold_texture(HatchPattern pattern, int size);
// R, G, B: the light, middle and deep shade patterns (dark = stroke), cut from the same nested
// stroke sets at three densities, so each channel's strokes hold the lighter channel's.
ImageRGBA8 generate_rgb_texture(HatchPattern pattern, int size);
// The densities at which the RGB texture's channels are cut.
constexpr double kRgbChannelDensity[3] = {0.2, 0.4, 0.6};

// The mip chain of `image`, level 0 first, each level a 2x2 box filter of the one above, down
// to 1x1 (or until a side is odd). Used by the renderer's upload and by the CPU reference.
std::vector<ImageRGBA8> box_mip_chain(const ImageRGBA8& image);

// The PNG the build writes for the style's hatch texture: generated, or the preset's own file's
// bytes. False with *error when the preset's file cannot be read back.
bool hatch_texture_png(const HatchStyle& hatching, std::vector<uint8_t>* png, std::string* error);
// The image behind that PNG (decoded), for the renderer and the reference.
bool hatch_texture_image(const HatchStyle& hatching, ImageRGBA8* image, std::string* error);

}  // namespace toonc
