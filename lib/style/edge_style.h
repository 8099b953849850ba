// Screen-space edge lines (preset section `edges`, docs/preset.md): a post pass over the
// rendered frame that finds edges in the scene color, the view-space normal buffer and the
// linear depth, and draws lines over them. Plain values with every default filled in.
#pragma once

// Included by style/style_model.h after `Color`, which it uses.
namespace toonc {

enum class EdgeKernel { Sobel, Roberts };                   // 3x3 Sobel, or the 2x2 Roberts cross (cheaper)
enum class EdgeGray { Lightness, Average, Bt601, Bt709 };   // how scene color becomes one gray value
enum class EdgeNormalMode { Gray, PerChannel };             // squash the normal to gray, or convolve x, y, z
enum class EdgeCombine { Max, Sum };                        // several sources: strongest line, or weighted sum

// What every source shares. A source draws a line where the magnitude of its kernel response
// (each axis first dropped below `tolerance`) reaches `min_magnitude`; the line's strength is
// `weight`.
struct EdgeSource {
  bool enabled = false;
  double weight = 0, tolerance = 0, min_magnitude = 0;  // set by each source from its table rows
};

// Each source's defaults come from its rows of the field table (style/preset_fields.h).
#define TOONC_EDGE_SOURCE_DEFAULTS(source)                                              \
  {                                                                                     \
    weight = field_default("/edges/sources/" source "/weight");                         \
    tolerance = field_default("/edges/sources/" source "/tolerance");                   \
    min_magnitude = field_default("/edges/sources/" source "/min_magnitude");           \
  }

struct EdgeColorSource : EdgeSource {
  EdgeColorSource() TOONC_EDGE_SOURCE_DEFAULTS("color")
  EdgeGray grayscale = static_cast<EdgeGray>(field_default_choice("/edges/sources/color/grayscale"));
};

struct EdgeNormalSource : EdgeSource {
  EdgeNormalSource() TOONC_EDGE_SOURCE_DEFAULTS("normal")
  EdgeNormalMode mode = static_cast<EdgeNormalMode>(field_default_choice("/edges/sources/normal/mode"));
};

struct EdgeDepthSource : EdgeSource {
  EdgeDepthSource() TOONC_EDGE_SOURCE_DEFAULTS("depth")
  // Divide the response by the centre's view distance: a relative threshold.
  bool scale_with_depth = field_default("/edges/sources/depth/scale_with_depth") != 0;
};

#undef TOONC_EDGE_SOURCE_DEFAULTS

struct EdgeStyle {
  bool enabled = false;
  EdgeKernel kernel = static_cast<EdgeKernel>(field_default_choice("/edges/kernel"));
  EdgeCombine combine = static_cast<EdgeCombine>(field_default_choice("/edges/combine"));
  EdgeColorSource color;
  EdgeNormalSource normal;
  EdgeDepthSource depth;
  Color line_color = default_color("/edges/line/color");
  double opacity = field_default("/edges/line/opacity");
  // 1..16; above 1 the line mask is dilated with a disc this wide.
  int thickness_px = static_cast<int>(field_default("/edges/line/thickness_px"));
  // Depth response times N.V: floors seen edge-on do not fill with lines.
  bool grazing_mask = field_default("/edges/grazing_mask") != 0;
  // Not a preset field: how many samples per picture pixel, along each axis, the frame the edge
  // pass reads has (1 = none; 2 for a frame drawn 2x2 larger and box-filtered down). The
  // detector's taps are this many samples apart and the dilation disc this many times wider, so
  // the lines are the same in the picture's pixels, only anti-aliased. Set by the host
  // (scale_for_supersampling, style/supersampling.h); the shaders take it as the uniform
  // `edge_supersampling`.
  int supersampling = 1;

  bool any_source() const { return color.enabled || normal.enabled || depth.enabled; }
  bool has_pass() const { return enabled && any_source(); }  // the plan gives it an edge pass
};

}  // namespace toonc
