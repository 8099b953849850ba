#include "compare/edges_check.h"

#include <cmath>

#include "render/preset_input.h"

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

bool check_edges_on(render::Renderer& renderer, const BuildResult& build, Target target, const render::Scene& scene,
                    EdgesCheck* c, render::RenderError* error) {
  render::EdgesPassInput input;
  std::string message;
  if (!render::make_edges_input(build, target, &input, &message)) {
    *error = {render::RenderErrorKind::BadInput, message};
    return false;
  }
  if (!render::render_edges(renderer, scene, c->gbuffer, input, &c->gpu, error)) return false;
  c->reference = reference_edges(build.style.edges, c->gbuffer, scene.projection());
  c->detection = compare_mask(c->gpu.first_pass, c->reference.mask, c->reference.ambiguous);
  c->final = compare_mask(c->gpu.final_rgba, c->reference.dilated, c->reference.ambiguous_dilated);
  return true;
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
