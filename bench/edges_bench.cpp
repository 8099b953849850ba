// The edge pass's cost (docs/benchmarks.md, "Edge pass"): the GPU screen passes on lavapipe per
// line thickness (1 px: one pass; more: the detection pass plus the dilation pass) and the CPU
// reference, on the edges scene. The G-buffer is rendered once per benchmark, outside the timing.
// Run by hand: `build/bench/toonc_edges_bench`.
#include <benchmark/benchmark.h>

#include <stdexcept>
#include <string>

#include "compare/edges_check.h"
#include "render/scene.h"

namespace {

using namespace toonc;

std::string preset(int thickness) {
  return R"({"name": "bench_edges", "edges": {"combine": "sum", "grazing_mask": true,
    "sources": {"color": {"weight": 0.5}, "normal": {}, "depth": {}}, "line": {"thickness_px": )" +
         std::to_string(thickness) + "}}}";
}

render::Renderer& renderer() {
  static std::unique_ptr<render::Renderer> r = [] {
    render::RenderError e;
    auto made = render::Renderer::create("", &e);
    if (!made) throw std::runtime_error(e.message);
    return made;
  }();
  return *r;
}

struct Setup {
  BuildResult build;
  render::Scene scene;
  compare::EdgesCheck check;
};

Setup prepare(int thickness, int size) {
  Setup s;
  BuildOptions options;
  options.targets = {Target::Glsl};
  s.build = compile_preset_text(preset(thickness), "bench.json", options);
  s.scene = render::make_edges_scene(size);
  render::RenderError e;
  if (!s.build.shaders_ok || !compare::check_edges(renderer(), s.build, Target::Glsl, s.scene, &s.check, &e))
    throw std::runtime_error("edge bench setup failed: " + e.message);
  return s;
}

// Both screen passes; counter `gpu_ms` = queue submit to fence, summed over the passes.
void BM_EdgePasses(benchmark::State& state) {
  Setup s = prepare(int(state.range(0)), int(state.range(1)));
  render::EdgesPassInput input;
  std::string error;
  render::make_edges_input(s.build, Target::Glsl, &input, &error);
  double gpu = 0;
  for (auto _ : state) {
    render::EdgesOutput out;
    render::RenderError e;
    if (!render::render_edges(renderer(), s.scene, s.check.gbuffer, input, &out, &e)) state.SkipWithError(e.message.c_str());
    gpu += out.gpu_ms;
  }
  state.counters["gpu_ms"] = gpu / double(state.iterations());
  state.counters["line_px"] = s.check.final.line_pixels;
}
BENCHMARK(BM_EdgePasses)->ArgsProduct({{1, 2, 3, 8}, {256, 512}})->ArgNames({"thickness", "size"})->Unit(benchmark::kMillisecond);

void BM_EdgeReference(benchmark::State& state) {
  Setup s = prepare(int(state.range(0)), int(state.range(1)));
  for (auto _ : state)
    benchmark::DoNotOptimize(reference_edges(s.build.style.edges, s.check.gbuffer, s.scene.projection()));
}
BENCHMARK(BM_EdgeReference)->ArgsProduct({{1, 3}, {256}})->ArgNames({"thickness", "size"})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
