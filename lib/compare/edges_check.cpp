#include "compare/edges_check.h"

#include <algorithm>
#include <cmath>

#include "render/preset_input.h"
#include "render/renderer.h"
#include "render/supersample.h"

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

std::vector<double> EdgesCheck::reference_linear(const EdgeStyle& style,
                                                 const std::vector<double>& toon_reference) const {
  const size_t n = size_t(reference.width) * reference.height;
  const bool over_toon = toon_reference.size() == n * 3;
  Color line = to_linear(style.line_color);
  const double line_rgb[3] = {line.r, line.g, line.b};
  std::vector<double> rgb(n * 3);
  for (size_t i = 0; i < n; ++i) {
    double a = reference.dilated[i] * style.opacity;
    for (int c = 0; c < 3; ++c)
      rgb[i * 3 + c] = over_toon ? toon_reference[i * 3 + c] * (1 - a) + line_rgb[c] * a : reference.composite[i * 3 + c];
  }
  return rgb;
}

namespace {

ImageRGBA8 encode_linear_rgb(int width, int height, const std::vector<double>& rgb) {
  ImageRGBA8 img(width, height);
  for (size_t i = 0; i < size_t(width) * height; ++i) {
    for (int c = 0; c < 3; ++c) img.pixels[i * 4 + c] = render::linear_to_srgb8(float(rgb[i * 3 + c]));
    img.pixels[i * 4 + 3] = 255;
  }
  return img;
}

CoverageAgreement compare_coverage(const std::vector<double>& gpu, const std::vector<double>& reference,
                                   const std::vector<double>& ambiguous_share) {
  CoverageAgreement a;
  a.pixels = int(reference.size());
  for (size_t i = 0; i < reference.size(); ++i) {
    if (reference[i] > 0) ++a.covered;
    if (reference[i] > 0 && reference[i] < 1) ++a.partial;
    double error = std::abs(gpu[i] - reference[i]);
    a.max_error = std::max(a.max_error, error);
    if (error > 1e-4 + ambiguous_share[i]) ++a.unexplained;
  }
  return a;
}

}  // namespace

ImageRGBA8 EdgesCheck::reference_image(const EdgeStyle& style, const std::vector<double>& toon_reference) const {
  return encode_linear_rgb(reference.width, reference.height, reference_linear(style, toon_reference));
}

ResolvedEdges resolve_supersampled(const EdgesCheck& c, const EdgeStyle& style,
                                   const std::vector<double>& toon_reference, int factor) {
  const int w = c.reference.width, h = c.reference.height;
  ResolvedEdges r;
  r.factor = factor;
  r.image = render::resolved_srgb_image(c.gpu.final_rgba, w, h, factor);
  std::vector<double> gpu_mask(size_t(w) * h);
  for (size_t i = 0; i < gpu_mask.size(); ++i) gpu_mask[i] = c.gpu.final_rgba[i * 4 + 3];
  r.reference = encode_linear_rgb(w / factor, h / factor,
                                  render::box_resolve(c.reference_linear(style, toon_reference), w, h, 3, factor));
  std::vector<double> ambiguous(c.reference.ambiguous_dilated.begin(), c.reference.ambiguous_dilated.end());
  r.coverage = compare_coverage(render::box_resolve(gpu_mask, w, h, 1, factor),
                                render::box_resolve(c.reference.dilated, w, h, 1, factor),
                                render::box_resolve(ambiguous, w, h, 1, factor));
  return r;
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
