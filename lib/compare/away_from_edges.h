// The strict criterion away from band edges (docs/rendering.md, "Tolerances"): two GPUs that
// agree on the shading but break a tie at a band edge or a silhouette the other way differ only
// next to an edge, by a whole band step. Defined in compare.cpp, with the edge map
// compare_images uses for the edge displacement.
#pragma once

#include "image/image.h"

namespace toonc::compare {

struct AwayFromEdges {
  int max_abs = 0;                // 8-bit levels: the worst pixel with no edge pixel within one pixel
  double near_edge_fraction = 0;  // the pixels left out, as a fraction of the image
};

// An edge pixel (of either image) is one whose right or lower neighbour differs by more than
// `edge_threshold` levels (CompareOptions::edge_threshold).
AwayFromEdges compare_away_from_edges(const ImageRGBA8& a, const ImageRGBA8& b, int edge_threshold = 24);

}  // namespace toonc::compare
