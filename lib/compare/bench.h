// Error against run time (`toonc bench`): renders one preset on the lone-sphere scene over a
// sweep of sphere tessellation, image size, band-LUT size, MSAA and segments per on-screen
// radius, times each configuration (min / median / max of several runs), measures its error
// against the CPU reference (mean, p99, max; interior and silhouette pixels apart), and marks,
// per image size, the Pareto front of (time, mean error) over the rows that pass. Each axis is
// swept on its own around a base configuration, so each row shows what that one knob buys; the
// toon fragment stage's `toonc cost` counts sit beside the time.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "pipeline/pipeline.h"
#include "image/image.h"
#include "render/renderer.h"

namespace toonc::compare {

struct BenchConfig {
  std::string axis;  // "base", "tess", "size", "lut", "aa", "density", "shader"
  std::string shader = "uniform";  // which build: "uniform" (the default), or a shader variant's name
  int tess = 128;
  int size = 128;
  int lut_size = 256;  // 0 when the preset has no curve
  int samples = 1;
  double segments_per_radius_px = 0;  // tess around / the sphere's on-screen radius in pixels
};

struct BenchRow {
  BenchConfig config;
  double gpu_ms = 0;        // median over runs: submit to fence (lavapipe: CPU rasterization)
  double gpu_ms_min = 0, gpu_ms_max = 0;  // the spread of those runs
  double total_ms = 0;      // median: including pipeline creation (lavapipe JIT) and readback
  double reference_ms = 0;  // median: the CPU reference for the same image
  double ratio = 0;         // gpu_ms / reference_ms
  double mean_abs = 0, psnr = 0, fraction_over = 0, edge_mean_px = 0;
  int max_abs = 0;
  // Per-pixel error (max over RGB, 8-bit levels): percentiles, and the mean split between
  // silhouette pixels (a 3x3 neighbourhood that holds more than one reference region: sphere,
  // outline, background) and the interior (the rest of the sphere).
  double p99_abs = 0, p995_abs = 0;
  double mean_interior = 0, mean_silhouette = 0;
  int max_interior = 0;
  // `toonc cost` of the row's toon fragment stage (spirv-opt -O): arithmetic and texture samples.
  int alu = -1, tex = -1;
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
  // The axis that sets geometric error: tessellation per on-screen radius, at every image size.
  std::vector<double> segments_per_radius{0.5, 1, 2, 4};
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

// Per image size, over the rows that pass: minimal time and mean error.
void mark_pareto(std::vector<BenchRow>* rows);
// The sphere scene's on-screen radius in pixels at `size` (what segments_per_radius_px divides by).
double sphere_radius_px(int size);

std::string bench_table(const std::vector<BenchRow>& rows);  // aligned text
std::string bench_csv(const std::vector<BenchRow>& rows);
std::string bench_json(const std::vector<BenchRow>& rows, const std::string& preset, const std::string& device);
// p99.5 error against GPU time, log-log, with the fraction criterion's 2-level line (a point below
// it has at most 0.5% of its pixels over 2 levels), every point labelled (T8 = tess 8, S256 =
// size 256, L32 = lut 32, AA4, D2 = 2 segments per radius pixel, or the shader's name), hollow
// when the row fails, ringed when on its size's Pareto front.
ImageRGBA8 bench_plot(const std::vector<BenchRow>& rows, int width, int height, const std::string& shader);

}  // namespace toonc::compare
