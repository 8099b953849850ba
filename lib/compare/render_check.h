// One render of a compiled preset checked against the CPU reference: what `toonc render
// --compare`, the tests and `toonc bench` all do. Renders the sphere scene on the GPU, renders
// the reference for the same scene and sample count, compares, and checks the probes.
#pragma once

#include <string>
#include <vector>

#include "pipeline/pipeline.h"
#include "compare/compare.h"
#include "compare/probes.h"
#include "reference/reference.h"
#include "render/renderer.h"

namespace toonc::compare {

// Default probe tolerance (8-bit levels on a 3x3 box mean): see docs/rendering.md.
constexpr double kProbeTolerance = 4.0;

struct RenderCheck {
  render::RenderOutput gpu;
  reference::ReferenceImage reference;
  CompareReport report;
  std::vector<ProbeResult> probes;
  bool probes_pass = true;
  bool pass() const { return report.pass && probes_pass; }
};

// False with *error set when the render or the reference could not be made (not when they
// differ: that is RenderCheck::pass()).
bool check_against_reference(render::Renderer& renderer, const BuildResult& build, Target target,
                             const render::Scene& scene, const render::RenderOptions& options,
                             const CompareOptions& compare_options, double probe_tolerance, RenderCheck* out,
                             render::RenderError* error);

// The same for an already prepared RenderInput (tests mutate uniforms through this).
bool check_input_against_reference(render::Renderer& renderer, const render::RenderInput& input,
                                   const StyleModel& style, const render::Scene& scene,
                                   const render::RenderOptions& options, const CompareOptions& compare_options,
                                   double probe_tolerance, RenderCheck* out, render::RenderError* error);

// The last step of both: `out->gpu` already holds a render of `scene` made elsewhere (the
// WebGPU render of the WGSL, lib/wgsl_render); renders the reference, compares, checks probes.
bool check_output_against_reference(const StyleModel& style, const render::Scene& scene,
                                    const render::RenderOptions& options, const CompareOptions& compare_options,
                                    double probe_tolerance, RenderCheck* out, render::RenderError* error);

}  // namespace toonc::compare
