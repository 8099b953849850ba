// Probes: small boxes at known regions of the sphere (lit band, shade band, both sides of the
// terminator, rim, specular, outline, background) where the reference says what the color must
// be. Each box lies at least two pixels inside its region in the reference, so a band edge that
// moves by a pixel does not touch it, while a wrong band color or a wrong threshold that moves
// the edge by more does. This is what catches a wrong band value that the OR of tolerances in
// compare.h (with its fraction criterion) can let through.
#pragma once

#include <string>
#include <vector>

#include "image/image.h"
#include "reference/reference.h"

namespace toonc::compare {

struct Probe {
  std::string name;   // "lit", "shade", "terminator_lit", "terminator_shade", "rim", "specular", "outline", "background"
  int x = 0, y = 0;   // box center
  int radius = 1;     // box is (2r+1)^2 pixels
  double expected[3] = {0, 0, 0};  // mean sRGB level of the box in the reference
};

struct ProbeResult {
  Probe probe;
  double actual[3] = {0, 0, 0};
  double error = 0;   // max channel difference of the box means, in 8-bit levels
  bool pass = false;
};

// Probes for the regions present in this reference image (a preset without rim has no "rim").
std::vector<Probe> find_probes(const reference::ReferenceImage& ref);

std::vector<ProbeResult> check_probes(const ImageRGBA8& actual, const std::vector<Probe>& probes, double tolerance);

}  // namespace toonc::compare
