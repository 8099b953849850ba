// Error against run time (`toonc bench`): renders one preset on the lone-sphere scene over a
// sweep of sphere tessellation, image size, band-LUT size and MSAA, times each configuration
// (median of several runs), measures its error against the CPU reference, and marks the Pareto
// front of (time, mean error). Each axis is swept on its own around a base configuration, so
// each row shows what that one knob buys.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "pipeline/pipeline.h"
#include "image/image.h"
#include "render/renderer.h"

namespace toonc::compare {

struct BenchConfig {
  std::string axis;  // "base", "tess", "size", "lut", "aa", "shader"
  std::string shader = "uniform";  // which build: "uniform" (the default), or a shader variant's name
  int tess = 128;
  int size = 128;
  int lut_size = 256;  // 0 when the preset has no curve
  int samples = 1;
};

struct BenchRow {
  BenchConfig config;
  double gpu_ms = 0;        // median over runs: submit to fence (lavapipe: CPU rasterization)
  double total_ms = 0;      // median: including pipeline creation (lavapipe JIT) and readback
  double reference_ms = 0;  // median: the CPU reference for the same image
  double ratio = 0;         // gpu_ms / reference_ms
  double mean_abs = 0, psnr = 0, fraction_over = 0, edge_mean_px = 0;
  int max_abs = 0;
  bool pass = false;        // the OR of tolerances and the probes, as the tests use them
  bool pareto = false;
};

struct BenchOptions {
  Target target = Target::Glsl;
  int runs = 5;
  std::vector<int> tess{8, 16, 32, 64, 128, 256};
  std::vector<int> sizes{64, 128, 256};
  std::vector<int> lut_sizes{8, 32, 256, 1024};
  std::vector<int> samples{1, 4};
  BenchConfig base;
  int reference_lut_size = 4096;  // the reference's curve, near the continuous one
  // Other builds of the same preset (e.g. "baked", "stripped" for the one-sun sphere scene),
  // each rendered at the base configuration as an axis "shader" row.
  std::vector<std::pair<std::string, const BuildResult*>> shader_variants;
};

// Runs the sweep; `progress` is called before each configuration with (index, count, text).
bool run_bench(render::Renderer& renderer, const BuildResult& build, const BenchOptions& options,
               const std::function<void(int, int, const std::string&)>& progress, std::vector<BenchRow>* rows,
               std::string* error);

void mark_pareto(std::vector<BenchRow>* rows);  // minimal time and mean error

std::string bench_table(const std::vector<BenchRow>& rows);  // aligned text
std::string bench_csv(const std::vector<BenchRow>& rows);
std::string bench_json(const std::vector<BenchRow>& rows, const std::string& preset, const std::string& device);
ImageRGBA8 bench_plot(const std::vector<BenchRow>& rows, int width, int height);  // error vs time, log-log

}  // namespace toonc::compare
