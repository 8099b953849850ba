#include "style/supersampling.h"

namespace toonc {

void scale_for_supersampling(StyleModel* style, int factor) {
  style->diffuse.feather_px *= factor;
  style->specular.feather_px *= factor;
  style->rim.feather_px *= factor;
  if (style->outline.unit == OutlineUnit::Pixels) style->outline.width *= factor;
  style->edges.supersampling *= factor;
}

}  // namespace toonc
