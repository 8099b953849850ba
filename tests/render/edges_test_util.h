// Helpers for the edge pass tests: compile a preset with an `edges` section, render the G-buffer
// and the edge passes on lavapipe, run the CPU reference on the same read-back buffers, and
// count where the GPU and the reference disagree.
#pragma once

#include <stdexcept>
#include <string>

#include "compare/edges_check.h"
#include "pipeline/pipeline.h"
#include "reference/edge_reference.h"
#include "render/edges_pass.h"
#include "render/preset_input.h"
#include "render/scene.h"
#include "render_test_util.h"

namespace toonc::testing {

// A preset whose only interesting part is `edges` (given as the JSON object's text).
inline std::string edges_preset(const std::string& edges_json) {
  return R"({"name": "edges_test", "diffuse": {"mode": "step", "threshold": 0.4, "feather_px": 0},
             "shade_color": "#4a4a66", "base_color": "#d8c8b0", "edges": )" +
         edges_json + "}";
}

using EdgesRun = compare::EdgesCheck;

inline BuildResult compile_edges(const std::string& preset_json) {
  BuildOptions options;
  options.targets = {Target::Glsl, Target::Hlsl};
  BuildResult b = compile_preset_text(preset_json, "edges_test.json", options);
  if (!b.shaders_ok) {
    std::string all;
    for (const auto& d : b.diagnostics.all()) all += d.message + "\n";
    throw std::runtime_error("the edge preset did not build:\n" + all);
  }
  return b;
}

inline render::Renderer& edges_renderer() {
  std::string why;
  render::Renderer* r = shared_renderer(&why);
  if (!r) throw std::runtime_error(why);
  return *r;
}

inline EdgesRun run_edges(const std::string& preset_json, const render::Scene& scene, Target target = Target::Glsl) {
  EdgesRun run;
  render::RenderError error;
  if (!compare::check_edges(edges_renderer(), compile_edges(preset_json), target, scene, &run, &error))
    throw std::runtime_error(error.message);
  return run;
}

// The edge passes over a G-buffer made by the test (synthetic buffers).
inline EdgesRun run_edges_on(const std::string& preset_json, const render::GBuffer& g, const render::Scene& scene,
                             Target target = Target::Glsl) {
  EdgesRun run;
  run.gbuffer = g;
  render::RenderError error;
  if (!compare::check_edges_on(edges_renderer(), compile_edges(preset_json), target, scene, &run, &error))
    throw std::runtime_error(error.message);
  return run;
}

inline compare::MaskAgreement first_pass_agreement(const EdgesRun& r) { return r.detection; }
inline compare::MaskAgreement final_agreement(const EdgesRun& r) { return r.final; }

// The stated tolerance (compare::MaskAgreement::pass), with the counts in the message.
#define EXPECT_EDGES_AGREE(agreement)                                                                   \
  do {                                                                                                  \
    auto _a = (agreement);                                                                              \
    EXPECT_EQ(_a.unexplained, 0) << "GPU and reference masks differ away from any threshold";           \
    EXPECT_TRUE(_a.pass()) << _a.near_threshold << " near-threshold flips in " << _a.pixels << " pixels"; \
  } while (0)

}  // namespace toonc::testing
