// Image comparison for toon renders (docs/rendering.md, "Tolerances"). Toon edges are hard
// steps, so a sub-pixel difference in geometry moves a whole band edge by one pixel and gives
// a large per-pixel error there while the picture is right. A comparison therefore passes when
// ANY of three criteria holds (an OR, as in Filament's renderdiff and Amber):
//   strict:   max abs channel error <= strict_tolerance everywhere;
//   shifted:  every pixel lies within shift_tolerance of the per-channel [min, max] range of
//             the other image's pixels within `shift_radius` (both directions): an edge that
//             moved by up to a pixel, or a feathered ramp sampled at other sub-pixel positions;
//   fraction: at most max_fraction of pixels differ by more than fraction_tolerance.
// Probes (probes.h) complement this: they catch a wrong band value even when edges move.
#pragma once

#include <string>

#include "image/image.h"

namespace toonc::compare {

struct CompareOptions {
  int strict_tolerance = 1;      // 8-bit levels
  int shift_tolerance = 2;
  int shift_radius = 1;          // pixels
  int fraction_tolerance = 2;
  double max_fraction = 0.005;   // 0.5% of the pixels
  int edge_threshold = 24;       // a neighbour step above this (levels) is a band edge
  int edge_search_radius = 8;    // displacement is capped here
};

struct CompareReport {
  bool size_match = true;
  int max_abs = 0;               // 8-bit levels, max over pixels and RGB channels
  double mean_abs = 0;           // mean over pixels and RGB channels
  double psnr = 0;               // dB over RGB; infinity when identical
  double fraction_over = 0;      // pixels with error > fraction_tolerance, as a fraction
  int max_abs_shifted = 0;       // the shifted criterion's worst pixel
  bool strict_pass = false, shift_pass = false, fraction_pass = false;
  bool pass = false;             // strict || shifted || fraction
  double edge_mean_px = 0;       // band-edge displacement: mean and max distance from an edge
  double edge_max_px = 0;        //   pixel in one image to the nearest edge pixel in the other
  int edge_pixels = 0;           // edge pixels considered (both images)

  std::string summary() const;   // one line: "max 3, mean 0.12, PSNR 48.1 dB, ..."
  std::string passed_by() const; // "strict", "shifted", "fraction" or "none"
};

CompareReport compare_images(const ImageRGBA8& actual, const ImageRGBA8& expected, const CompareOptions& options);

// A diff picture: the expected image dimmed to gray; pixels over fraction_tolerance in red
// (bright by error), those that the 1-pixel shift explains in yellow.
ImageRGBA8 diff_image(const ImageRGBA8& actual, const ImageRGBA8& expected, const CompareOptions& options);

// Per-pixel max channel error (RGB) between two images of equal size.
int pixel_error(const ImageRGBA8& a, int ax, int ay, const ImageRGBA8& b, int bx, int by);

}  // namespace toonc::compare
