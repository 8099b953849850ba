// `toonc bench PRESET`: error against run time over tessellation, image size, LUT size and AA
// (lib/compare/bench.h), printed as a table with the Pareto front marked; --csv, --json and
// --plot write it out. Progress goes to stderr.
#include <fstream>
#include <iostream>

#include "command_registry.h"
#include "io/file_io.h"
#include "scene/scene_model.h"
#include "compare/bench.h"
#include "exit_codes.h"
#include "image/image.h"
#include "render_setup.h"

namespace toonc::cli {
namespace {

struct BenchArgs {
  std::string preset;
  std::string target = "glsl";
  std::string device;
  int runs = 5;
  std::string csv, json, plot;
  bool quick = false;
};

bool write_text(const std::string& path, const std::string& text) {
  if (write_file_text(path, text)) return true;
  std::cerr << "toonc: error: cannot write " << path << "\n";
  return false;
}

int run_bench_command(const BenchArgs& a, const GlobalOptions& global) {
  int code = kOk;
  BuildResult build;
  // Cost counts beside the times (`toonc cost`'s arithmetic and texture samples).
  if (!compile_for_render(a.preset, &build, &code, {}, true)) return code;
  auto renderer = open_renderer(a.device, &code);
  if (!renderer) return code;
  // The bench's sphere scene has one directional light: the shader stripped for that scene and the
  // baked one must match the uniform one's error at less cost (docs/scene.md).
  SceneModel one_sun = default_scene();
  one_sun.directional_lights = 1;
  one_sun.point_lights = 0;
  BuildResult baked, stripped;
  if (!compile_for_render(a.preset, &baked, &code, PlanOptions{default_scene(), true}, true) ||
      !compile_for_render(a.preset, &stripped, &code, PlanOptions{one_sun, false}, true))
    return code;
  compare::BenchOptions options;
  options.shader_variants = {{"baked", &baked}, {"stripped", &stripped}};
  options.target = parse_render_target(a.target);
  options.runs = a.runs;
  if (a.quick) {  // a smoke-sized sweep for tests and CI
    options.tess = {16, 64, 128};  // 128 passes at 64 px: the front has a row to pick
    options.sizes = {64};
    options.lut_sizes = {16};
    options.segments_per_radius = {1};
    options.base.size = 64;
    options.base.tess = 64;
  }
  std::vector<compare::BenchRow> rows;
  std::string error;
  bool ok = compare::run_bench(
      *renderer, build, options,
      [](int i, int n, const std::string& what) { std::cerr << "bench [" << i << "/" << n << "] " << what << "\n"; },
      &rows, &error);
  if (!ok) {
    std::cerr << "toonc: error: " << error << "\n";
    return kInternalError;
  }
  std::string json = compare::bench_json(rows, a.preset, renderer->device_name());
  if (global.json) {
    std::cout << json << "\n";
  } else {
    std::cout << "bench " << a.preset << " (" << a.target << ", " << renderer->device_name() << ", median of "
              << a.runs << " runs (min / median / max); * = Pareto front of time and mean error per image size, over "
                 "passing rows; seg/r = segments per on-screen radius pixel; alu/tex = toon fragment `toonc cost`)\n"
              << compare::bench_table(rows);
  }
  if (!a.csv.empty() && !write_text(a.csv, compare::bench_csv(rows))) return kInternalError;
  if (!a.json.empty() && !write_text(a.json, json)) return kInternalError;
  if (!a.plot.empty() && !write_png(a.plot, compare::bench_plot(rows, 720, 440, a.target + " toon (uniform, baked, stripped)"), &error)) {
    std::cerr << "toonc: error: " << error << "\n";
    return kInternalError;
  }
  return kOk;
}

CommandRegistrar bench_command(50, [](CLI::App& app, const GlobalOptions& global) -> CommandRun {
  auto a = std::make_shared<BenchArgs>();
  auto* cmd = app.add_subcommand("bench", "Error vs render time over tessellation, image size, LUT size and AA");
  cmd->add_option("preset", a->preset, "Preset file (JSON)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--target", a->target, "Shader language")->check(CLI::IsMember({"glsl", "hlsl"}))->capture_default_str();
  cmd->add_option("--device", a->device, "Use the Vulkan device whose name contains this text");
  cmd->add_option("--runs", a->runs, "Timed runs per configuration (the median is reported)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_option("--csv", a->csv, "Write the table as CSV");
  cmd->add_option("--json-out", a->json, "Write the table as JSON");
  cmd->add_option("--plot", a->plot, "Write an error-vs-time plot (PNG)");
  cmd->add_flag("--quick", a->quick, "A small sweep (for smoke tests)");
  return [a, &global] { return run_bench_command(*a, global); };
});

}  // namespace
}  // namespace toonc::cli
