#include "compare/edges_check.h"

#include <cmath>

#include "render/preset_input.h"
#include "render/renderer.h"

namespace toonc::compare {

MaskAgreement compare_mask(const std::vector<float>& rgba, const std::vector<double>& mask,
                           const std::vector<uint8_t>& ambiguous) {
  MaskAgreement a;
  a.pixels = int(mask.size());
  for (size_t i = 0; i < mask.size(); ++i) {
    if (mask[i] > 0) ++a.line_pixels;
    if (std::abs(double(rgba[i * 4 + 3]) - mask[i]) <= 1e-4) continue;
    (ambiguous[i] ? a.near_threshold : a.unexplained)++;
  }
  return a;
}

ImageRGBA8 EdgesCheck::reference_image(const EdgeStyle& style, const std::vector<double>& toon_reference) const {
  const int w = reference.width, h = reference.height;
  const size_t n = size_t(w) * h;
  const bool over_toon = toon_reference.size() == n * 3;
  Color line = to_linear(style.line_color);
  const double line_rgb[3] = {line.r, line.g, line.b};
  ImageRGBA8 img(w, h);
  for (size_t i = 0; i < n; ++i) {
    double a = reference.dilated[i] * style.opacity;
    for (int c = 0; c < 3; ++c) {
      double v = over_toon ? toon_reference[i * 3 + c] * (1 - a) + line_rgb[c] * a : reference.composite[i * 3 + c];
      img.pixels[i * 4 + c] = render::linear_to_srgb8(float(v));
    }
    img.pixels[i * 4 + 3] = 255;
  }
  return img;
}

bool check_edges_on(render::Renderer& renderer, const BuildResult& build, Target target, const render::Scene& scene,
                    EdgesCheck* c, render::RenderError* error) {
  render::EdgesPassInput input;
  std::string message;
  if (!render::make_edges_input(build, target, &input, &message)) {
    *error = {render::RenderErrorKind::BadInput, message};
    return false;
  }
  if (!render::render_edges(renderer, scene, c->gbuffer, input, &c->gpu, error)) return false;
  compare_with_edge_reference(build.style.edges, scene, c);
  return true;
}

void compare_with_edge_reference(const EdgeStyle& style, const render::Scene& scene, EdgesCheck* c) {
  c->reference = reference_edges(style, c->gbuffer, scene.projection());
  c->detection = compare_mask(c->gpu.first_pass, c->reference.mask, c->reference.ambiguous);
  c->final = compare_mask(c->gpu.final_rgba, c->reference.dilated, c->reference.ambiguous_dilated);
}

bool check_edges(render::Renderer& renderer, const BuildResult& build, Target target, const render::Scene& scene,
                 EdgesCheck* c, render::RenderError* error) {
  render::RenderInput passes;
  std::string message;
  if (!render::make_render_input(build, target, &passes, &message)) {
    *error = {render::RenderErrorKind::BadInput, message};
    return false;
  }
  if (!render::render_gbuffer(renderer, scene, passes, &c->gbuffer, error)) return false;
  return check_edges_on(renderer, build, target, scene, c, error);
}

}  // namespace toonc::compare
