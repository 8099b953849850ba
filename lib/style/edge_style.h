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
  double weight = 1.0;
  double tolerance = 0.0;
  double min_magnitude = 0.5;
};

struct EdgeColorSource : EdgeSource {
  EdgeGray grayscale = EdgeGray::Bt709;
};

struct EdgeNormalSource : EdgeSource {
  EdgeNormalMode mode = EdgeNormalMode::PerChannel;
};

struct EdgeDepthSource : EdgeSource {
  bool scale_with_depth = true;  // divide the response by the centre's view distance: a relative threshold
};

struct EdgeStyle {
  bool enabled = false;
  EdgeKernel kernel = EdgeKernel::Sobel;
  EdgeCombine combine = EdgeCombine::Max;
  EdgeColorSource color;
  EdgeNormalSource normal;
  EdgeDepthSource depth;
  Color line_color{0, 0, 0};
  double opacity = 1.0;
  int thickness_px = 1;          // 1..16; above 1 the line mask is dilated with a disc this wide
  bool grazing_mask = false;     // depth response times N.V: floors seen edge-on do not fill with lines

  bool any_source() const { return color.enabled || normal.enabled || depth.enabled; }
};

}  // namespace toonc
