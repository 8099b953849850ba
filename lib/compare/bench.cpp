#include "compare/bench.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "compare/render_check.h"
#include "image/compose.h"
#include "render/preset_input.h"

namespace toonc::compare {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

std::vector<BenchConfig> configurations(const BenchOptions& o, bool has_curve) {
  BenchConfig base = o.base;
  if (!has_curve) base.lut_size = 0;
  base.axis = "base";
  std::vector<BenchConfig> out{base};
  auto sweep = [&](const char* axis, const std::vector<int>& values, int BenchConfig::*field) {
    for (int v : values) {
      if (v == base.*field) continue;
      BenchConfig c = base;
      c.axis = axis;
      c.*field = v;
      out.push_back(c);
    }
  };
  sweep("tess", o.tess, &BenchConfig::tess);
  sweep("size", o.sizes, &BenchConfig::size);
  if (has_curve) sweep("lut", o.lut_sizes, &BenchConfig::lut_size);
  sweep("aa", o.samples, &BenchConfig::samples);
  // Segments per on-screen radius at every size: the same geometric error at each size.
  for (int size : o.sizes)
    for (double k : o.segments_per_radius) {
      BenchConfig c = base;
      c.axis = "density";
      c.size = size;
      c.tess = std::clamp(int(std::lround(k * sphere_radius_px(size))), 3, 4096);
      out.push_back(c);
    }
  for (const auto& [name, variant] : o.shader_variants) {
    BenchConfig c = base;
    c.axis = "shader";
    c.shader = name;
    out.push_back(c);
  }
  for (BenchConfig& c : out) c.segments_per_radius_px = c.tess / sphere_radius_px(c.size);
  return out;
}

// The error of one render, per pixel, split by where the pixel lies (BenchRow).
void measure_error(const ImageRGBA8& gpu, const reference::ReferenceImage& ref, BenchRow* row) {
  const int W = ref.width, H = ref.height;
  std::vector<int> all;
  all.reserve(size_t(W) * H);
  double interior_sum = 0, silhouette_sum = 0;
  int interior = 0, silhouette = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      int e = pixel_error(gpu, x, y, ref.srgb, x, y);
      all.push_back(e);
      reference::Region here = ref.info[size_t(y) * W + x].region;
      bool edge = false;
      for (int dy = -1; dy <= 1 && !edge; ++dy)
        for (int dx = -1; dx <= 1 && !edge; ++dx) {
          int nx = std::clamp(x + dx, 0, W - 1), ny = std::clamp(y + dy, 0, H - 1);
          edge = ref.info[size_t(ny) * W + nx].region != here;
        }
      if (edge) {
        silhouette_sum += e;
        ++silhouette;
      } else if (here == reference::Region::Surface) {
        interior_sum += e;
        ++interior;
        row->max_interior = std::max(row->max_interior, e);
      }
    }
  std::sort(all.begin(), all.end());
  auto percentile = [&](double q) { return all.empty() ? 0.0 : double(all[std::min(all.size() - 1, size_t(q * all.size()))]); };
  row->p99_abs = percentile(0.99);
  row->p995_abs = percentile(0.995);
  row->mean_interior = interior ? interior_sum / interior : 0;
  row->mean_silhouette = silhouette ? silhouette_sum / silhouette : 0;
}

// `toonc cost` of a build's toon fragment stage, when the build measured it.
void stage_cost(const BuildResult& build, Target target, BenchRow* row) {
  const StageResult* fs = build.find_stage(target, PassKind::Toon, target == Target::Hlsl ? "pixel" : "fragment");
  if (!fs || !fs->cost_measured) return;
  row->alu = int(fs->cost.arithmetic);
  row->tex = int(fs->cost.texture_samples);
}

std::string describe(const BenchConfig& c) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "tess=%d size=%d lut=%d aa=%d shader=%s", c.tess, c.size, c.lut_size, c.samples,
                c.shader.c_str());
  return buf;
}

}  // namespace

bool run_bench(render::Renderer& renderer, const BuildResult& build, const BenchOptions& o,
               const std::function<void(int, int, const std::string&)>& progress, std::vector<BenchRow>* rows,
               std::string* error) {
  render::RenderInput input;
  if (!render::make_render_input(build, o.target, &input, error)) return false;
  const bool has_curve = build.style.diffuse.mode == BandMode::Curve;
  StyleModel ref_style = build.style;
  ref_style.diffuse.lut_size = o.reference_lut_size;
  auto configs = configurations(o, has_curve);
  rows->clear();
  // Warm up both renderers on the base configuration so the first row is not charged for
  // one-time costs (lavapipe's JIT and allocator, the CPU caches of the reference).
  {
    render::Scene scene = render::make_sphere_scene(o.base.size);
    scene.objects[0].tess = o.base.tess;
    render::RenderOutput out;
    render::RenderError rerr;
    reference::ReferenceImage ref;
    for (int i = 0; i < 3; ++i) {
      if (!renderer.render(scene, input, {}, &out, &rerr)) {
        *error = rerr.message;
        return false;
      }
      if (!reference::render_reference(ref_style, scene, {}, &ref, error)) return false;
    }
  }
  for (size_t i = 0; i < configs.size(); ++i) {
    const BenchConfig& c = configs[i];
    if (progress) progress(int(i) + 1, int(configs.size()), describe(c));
    render::Scene scene = render::make_sphere_scene(c.size);
    scene.objects[0].tess = c.tess;
    render::RenderInput in = input;
    const BuildResult* row_build = &build;
    for (const auto& [name, variant] : o.shader_variants) {
      if (name != c.shader) continue;
      if (!render::make_render_input(*variant, o.target, &in, error)) return false;
      row_build = variant;
    }
    if (has_curve) in.band_lut = bake_band_curve(build.style.diffuse.curve, c.lut_size);
    render::RenderOptions ro;
    ro.samples = c.samples;
    std::vector<double> gpu, total, ref;
    RenderCheck check;
    render::RenderError rerr;
    // One untimed run first: it pays lavapipe's one-time costs (shader JIT caches, allocations).
    for (int run = 0; run <= std::max(o.runs, 1); ++run) {
      if (!renderer.render(scene, in, ro, &check.gpu, &rerr)) {
        *error = rerr.message;
        return false;
      }
      if (run > 0) {
        gpu.push_back(check.gpu.gpu_ms);
        total.push_back(check.gpu.total_ms);
      }
    }
    reference::ReferenceOptions refo;
    refo.samples = c.samples;
    for (int run = 0; run < std::max(o.runs, 1); ++run) {
      if (!reference::render_reference(ref_style, scene, refo, &check.reference, error)) return false;
      ref.push_back(check.reference.ms);
    }
    BenchRow row;
    row.config = c;
    row.gpu_ms = median(gpu);
    row.gpu_ms_min = *std::min_element(gpu.begin(), gpu.end());
    row.gpu_ms_max = *std::max_element(gpu.begin(), gpu.end());
    row.total_ms = median(total);
    row.reference_ms = median(ref);
    row.ratio = row.reference_ms > 0 ? row.gpu_ms / row.reference_ms : 0;
    CompareReport r = compare_images(check.gpu.image, check.reference.srgb, {});
    auto probes = check_probes(check.gpu.image, find_probes(check.reference), kProbeTolerance);
    bool probes_ok = std::all_of(probes.begin(), probes.end(), [](const ProbeResult& p) { return p.pass; });
    row.mean_abs = r.mean_abs;
    row.max_abs = r.max_abs;
    row.psnr = r.psnr;
    row.fraction_over = r.fraction_over;
    row.edge_mean_px = r.edge_mean_px;
    row.pass = r.pass && probes_ok;
    measure_error(check.gpu.image, check.reference, &row);
    stage_cost(*row_build, o.target, &row);
    rows->push_back(row);
  }
  mark_pareto(rows);
  return true;
}

double sphere_radius_px(int size) {
  render::Scene s = render::make_sphere_scene(size);
  double d = length(s.camera.eye - s.objects[0].translate), r = s.objects[0].scale;
  double half = std::asin(std::min(r / d, 1.0));
  return std::tan(half) / std::tan(s.camera.fov_y_degrees * 3.14159265358979323846 / 360) * size / 2;
}

// Error is only comparable at the same image size (a mean over more pixels of another
// picture), and a setting that fails picks nothing: the front is taken per size, over the rows
// that pass.
void mark_pareto(std::vector<BenchRow>* rows) {
  for (auto& a : *rows) {
    a.pareto = a.pass;
    if (!a.pass) continue;
    for (auto& b : *rows) {
      if (&a == &b || !b.pass || b.config.size != a.config.size) continue;
      bool no_worse = b.gpu_ms <= a.gpu_ms && b.mean_abs <= a.mean_abs;
      bool better = b.gpu_ms < a.gpu_ms || b.mean_abs < a.mean_abs;
      if (no_worse && better) {
        a.pareto = false;
        break;
      }
    }
  }
}

std::string bench_table(const std::vector<BenchRow>& rows) {
  std::ostringstream s;
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "%-7s %-8s %5s %6s %5s %5s %3s | %8s %8s %8s %9s %8s | %5s %4s | %8s %5s %4s %8s %8s %7s %6s | %-4s %s\n",
                "axis", "shader", "tess", "seg/r", "size", "lut", "aa", "gpu min", "gpu med", "gpu max", "total ms",
                "ref ms", "alu", "tex", "mean err", "p99", "max", "interior", "silh.", "PSNR", "edge", "ok", "pareto");
  s << buf;
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf,
                  "%-7s %-8s %5d %6.2f %5d %5d %3d | %8.2f %8.2f %8.2f %9.2f %8.2f | %5d %4d | %8.3f %5.0f %4d %8.3f %8.3f "
                  "%7.1f %6.2f | %-4s %s\n",
                  r.config.axis.c_str(), r.config.shader.c_str(), r.config.tess, r.config.segments_per_radius_px,
                  r.config.size, r.config.lut_size, r.config.samples, r.gpu_ms_min, r.gpu_ms, r.gpu_ms_max, r.total_ms,
                  r.reference_ms, r.alu, r.tex, r.mean_abs, r.p99_abs, r.max_abs, r.mean_interior, r.mean_silhouette,
                  std::isinf(r.psnr) ? 99.0 : r.psnr, r.edge_mean_px, r.pass ? "yes" : "NO", r.pareto ? "*" : "");
    s << buf;
  }
  return s.str();
}

std::string bench_csv(const std::vector<BenchRow>& rows) {
  std::ostringstream s;
  s << "axis,shader,tess,segments_per_radius_px,size,lut_size,samples,gpu_ms_min,gpu_ms,gpu_ms_max,total_ms,reference_ms,"
       "gpu_over_reference,alu,tex,mean_abs,p99_abs,p995_abs,max_abs,mean_interior,max_interior,mean_silhouette,psnr_db,"
       "fraction_over,edge_mean_px,pass,pareto\n";
  for (const auto& r : rows)
    s << r.config.axis << "," << r.config.shader << "," << r.config.tess << "," << r.config.segments_per_radius_px << ","
      << r.config.size << "," << r.config.lut_size << "," << r.config.samples << "," << r.gpu_ms_min << "," << r.gpu_ms
      << "," << r.gpu_ms_max << "," << r.total_ms << "," << r.reference_ms << "," << r.ratio << "," << r.alu << ","
      << r.tex << "," << r.mean_abs << "," << r.p99_abs << "," << r.p995_abs << "," << r.max_abs << ","
      << r.mean_interior << "," << r.max_interior << "," << r.mean_silhouette << ","
      << (std::isinf(r.psnr) ? std::string("inf") : std::to_string(r.psnr)) << "," << r.fraction_over << ","
      << r.edge_mean_px << "," << (r.pass ? 1 : 0) << "," << (r.pareto ? 1 : 0) << "\n";
  return s.str();
}

std::string bench_json(const std::vector<BenchRow>& rows, const std::string& preset, const std::string& device) {
  nlohmann::json j = {{"preset", preset}, {"device", device}, {"rows", nlohmann::json::array()}};
  for (const auto& r : rows)
    j["rows"].push_back({{"axis", r.config.axis},
                         {"shader", r.config.shader},
                         {"tess", r.config.tess},
                         {"segments_per_radius_px", r.config.segments_per_radius_px},
                         {"size", r.config.size},
                         {"lut_size", r.config.lut_size},
                         {"samples", r.config.samples},
                         {"gpu_ms", r.gpu_ms},
                         {"gpu_ms_min", r.gpu_ms_min},
                         {"gpu_ms_max", r.gpu_ms_max},
                         {"total_ms", r.total_ms},
                         {"reference_ms", r.reference_ms},
                         {"gpu_over_reference", r.ratio},
                         {"alu", r.alu},
                         {"tex", r.tex},
                         {"mean_abs", r.mean_abs},
                         {"p99_abs", r.p99_abs},
                         {"p995_abs", r.p995_abs},
                         {"max_abs", r.max_abs},
                         {"mean_interior", r.mean_interior},
                         {"max_interior", r.max_interior},
                         {"mean_silhouette", r.mean_silhouette},
                         {"psnr_db", std::isinf(r.psnr) ? nlohmann::json("inf") : nlohmann::json(r.psnr)},
                         {"fraction_over", r.fraction_over},
                         {"edge_mean_px", r.edge_mean_px},
                         {"pass", r.pass},
                         {"pareto", r.pareto}});
  return j.dump(2);
}

namespace {

// The label drawn beside a row's point: what its axis changed.
std::string point_label(const BenchRow& r) {
  const BenchConfig& c = r.config;
  char buf[48];
  if (c.axis == "tess") std::snprintf(buf, sizeof buf, "T%d", c.tess);
  else if (c.axis == "size") std::snprintf(buf, sizeof buf, "S%d", c.size);
  else if (c.axis == "lut") std::snprintf(buf, sizeof buf, "L%d", c.lut_size);
  else if (c.axis == "aa") std::snprintf(buf, sizeof buf, "AA%d", c.samples);
  else if (c.axis == "density") std::snprintf(buf, sizeof buf, "D%.2g S%d", c.segments_per_radius_px, c.size);
  else if (c.axis == "shader") std::snprintf(buf, sizeof buf, "%s", c.shader.c_str());
  else std::snprintf(buf, sizeof buf, "BASE");
  return buf;
}

}  // namespace

ImageRGBA8 bench_plot(const std::vector<BenchRow>& rows, int W, int H, const std::string& shader) {
  ImageRGBA8 img(W, H);
  for (size_t i = 0; i < img.pixels.size(); i += 4) {
    img.pixels[i] = img.pixels[i + 1] = img.pixels[i + 2] = 250;
    img.pixels[i + 3] = 255;
  }
  if (rows.empty()) return img;
  const double kTolerance = CompareOptions{}.fraction_tolerance;  // levels: the fraction criterion
  const int left = 60, right = 150, top = 34, bottom = 40;
  auto lx = [](double ms) { return std::log10(std::max(ms, 1e-3)); };
  auto ly = [](double err) { return std::log10(std::max(err, 0.1)); };
  double x0 = 1e9, x1 = -1e9, y0 = ly(kTolerance), y1 = ly(kTolerance);
  for (auto& r : rows) {
    x0 = std::min(x0, lx(r.gpu_ms)); x1 = std::max(x1, lx(r.gpu_ms));
    y0 = std::min(y0, ly(r.p995_abs)); y1 = std::max(y1, ly(r.p995_abs));
  }
  x0 = std::floor(x0); x1 = std::max(std::ceil(x1), x0 + 1);
  y0 = std::floor(y0); y1 = std::max(std::ceil(y1), y0 + 1);
  auto px = [&](double ms) { return left + int((lx(ms) - x0) / (x1 - x0) * (W - left - right)); };
  auto py = [&](double err) { return H - bottom - int((ly(err) - y0) / (y1 - y0) * (H - top - bottom)); };
  auto put = [&](int x, int y, const uint8_t c[4]) {
    if (x >= 0 && y >= 0 && x < W && y < H) std::copy(c, c + 4, img.at(x, y));
  };
  auto dot = [&](int cx, int cy, int r, const uint8_t c[4], bool filled) {
    for (int y = cy - r; y <= cy + r; ++y)
      for (int x = cx - r; x <= cx + r; ++x)
        if (filled || x == cx - r || x == cx + r || y == cy - r || y == cy + r) put(x, y, c);
  };
  const uint8_t ink[4] = {40, 40, 40, 255}, grid[4] = {215, 215, 215, 255}, tolerance[4] = {200, 0, 0, 255};
  for (double d = x0; d <= x1 + 1e-9; d += 1) {
    int x = left + int((d - x0) / (x1 - x0) * (W - left - right));
    for (int y = top; y <= H - bottom; ++y) put(x, y, grid);
    char label[32];
    std::snprintf(label, sizeof label, "%g", std::pow(10.0, d));
    draw_text(&img, x - 6, H - bottom + 6, label, ink, 1);
  }
  for (double d = y0; d <= y1 + 1e-9; d += 1) {
    int y = H - bottom - int((d - y0) / (y1 - y0) * (H - top - bottom));
    for (int x = left; x <= W - right; ++x) put(x, y, grid);
    char label[32];
    std::snprintf(label, sizeof label, "%g", std::pow(10.0, d));
    draw_text(&img, 4, y - 3, label, ink, 1);
  }
  // The tolerance line: below it at most 0.5% of the pixels are off by more than 2 levels.
  for (int x = left; x <= W - right; x += 2) put(x, py(kTolerance), tolerance);
  draw_text(&img, W - right - 120, py(kTolerance) - 10, "TOLERANCE 2 LEVELS", tolerance, 1);
  draw_text(&img, left, H - 14, "X: GPU MS, MEDIAN (LOG)", ink, 1);
  draw_text(&img, 4, 6, "Y: P99.5 PIXEL ERROR, 8-BIT LEVELS (LOG)", ink, 1);
  draw_text(&img, 4, 18, "SHADER: " + shader, ink, 1);
  struct AxisColor { const char* axis; uint8_t c[4]; };
  const AxisColor colors[] = {{"base", {0, 0, 0, 255}},       {"tess", {200, 40, 40, 255}},
                              {"size", {40, 120, 200, 255}},  {"lut", {40, 160, 60, 255}},
                              {"aa", {180, 100, 0, 255}},     {"density", {140, 60, 170, 255}},
                              {"shader", {90, 90, 90, 255}}};
  // Legend: one line per axis, then what the marks mean.
  int ly0 = top;
  const int legend_x = W - right + 10;
  for (const auto& ac : colors) {
    dot(legend_x + 3, ly0 + 3, 3, ac.c, true);
    draw_text(&img, legend_x + 10, ly0, ac.axis, ink, 1);
    ly0 += 12;
  }
  ly0 += 6;
  for (const char* line : {"FILLED: PASSES", "HOLLOW: FAILS", "RING: PARETO", "FRONT PER SIZE", "T TESS  S SIZE",
                           "L LUT  AA MSAA", "D SEG PER R PX"}) {
    draw_text(&img, legend_x, ly0, line, ink, 1);
    ly0 += 10;
  }
  for (auto& r : rows) {
    const uint8_t* c = colors[0].c;
    for (auto& ac : colors)
      if (r.config.axis == ac.axis) c = ac.c;
    int x = px(r.gpu_ms), y = py(r.p995_abs);
    if (r.pareto) dot(x, y, 6, ink, false);
    dot(x, y, 3, c, r.pass);
    draw_text(&img, x + 6, y - 3, point_label(r), c, 1);
  }
  return img;
}

}  // namespace toonc::compare
