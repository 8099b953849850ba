// A style prepared for a supersampled frame: drawn `factor` times wider and taller and
// box-filtered back to the picture's pixels (docs/rendering.md, "Anti-aliased edge lines").
#pragma once

#include "style/style_model.h"

namespace toonc {

// Multiplies every length the style gives in screen pixels by `factor` (the band, highlight and
// rim feathers, a `pixels` outline's width) and tells the edge pass its frame has `factor`
// samples per pixel along each axis (EdgeStyle::supersampling: its taps and line width scale in
// the shader), so the resolved picture shows the same look at the same size, anti-aliased.
// Lengths in scene or object units and fractions of the viewport (a `model` outline, the screen
// hatch's scale) do not depend on the pixel size and stay.
void scale_for_supersampling(StyleModel* style, int factor);

}  // namespace toonc
