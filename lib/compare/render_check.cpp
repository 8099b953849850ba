#include "compare/render_check.h"

#include "render/preset_input.h"

namespace toonc::compare {

bool check_input_against_reference(render::Renderer& renderer, const render::RenderInput& input,
                                   const StyleModel& style, const render::Scene& scene,
                                   const render::RenderOptions& options, const CompareOptions& compare_options,
                                   double probe_tolerance, RenderCheck* out, render::RenderError* error) {
  if (!renderer.render(scene, input, options, &out->gpu, error)) return false;
  return check_output_against_reference(style, scene, options, compare_options, probe_tolerance, out, error);
}

bool check_output_against_reference(const StyleModel& style, const render::Scene& scene,
                                    const render::RenderOptions& options, const CompareOptions& compare_options,
                                    double probe_tolerance, RenderCheck* out, render::RenderError* error) {
  reference::ReferenceOptions ref_options;
  ref_options.samples = options.samples;
  std::string ref_error;
  if (!reference::render_reference(style, scene, ref_options, &out->reference, &ref_error)) {
    *error = {render::RenderErrorKind::Unsupported, ref_error};  // e.g. not a lone-sphere scene
    return false;
  }
  out->report = compare_images(out->gpu.image, out->reference.srgb, compare_options);
  out->probes = check_probes(out->gpu.image, find_probes(out->reference), probe_tolerance);
  out->probes_pass = true;
  for (auto& p : out->probes) out->probes_pass = out->probes_pass && p.pass;
  return true;
}

bool check_against_reference(render::Renderer& renderer, const BuildResult& build, Target target,
                             const render::Scene& scene, const render::RenderOptions& options,
                             const CompareOptions& compare_options, double probe_tolerance, RenderCheck* out,
                             render::RenderError* error) {
  render::RenderInput input;
  std::string why;
  if (!render::make_render_input(build, target, &input, &why)) {
    *error = {render::RenderErrorKind::BadInput, why};
    return false;
  }
  // The reference follows the plan: a scene description that receives no shadows has none.
  StyleModel style = build.style;
  if (!build.plan.scene.receives_shadows) style.shadows = ShadowMode::None;
  return check_input_against_reference(renderer, input, style, scene, options, compare_options, probe_tolerance,
                                       out, error);
}

}  // namespace toonc::compare
