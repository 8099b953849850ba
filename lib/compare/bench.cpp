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
  for (const auto& [name, variant] : o.shader_variants) {
    BenchConfig c = base;
    c.axis = "shader";
    c.shader = name;
    out.push_back(c);
  }
  return out;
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
    for (const auto& [name, variant] : o.shader_variants)
      if (name == c.shader && !render::make_render_input(*variant, o.target, &in, error)) return false;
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
    rows->push_back(row);
  }
  mark_pareto(rows);
  return true;
}

// Error is only comparable at the same image size (a mean over more pixels of the same
// picture), so the front is taken over all rows by (time, mean error) as the issue asks; the
// doc reads it per axis.
void mark_pareto(std::vector<BenchRow>* rows) {
  for (auto& a : *rows) {
    a.pareto = true;
    for (auto& b : *rows) {
      if (&a == &b) continue;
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
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-6s %-8s %5s %5s %5s %3s | %9s %9s %9s %7s | %8s %4s %7s %8s %6s | %-4s %s\n", "axis", "shader",
                "tess", "size", "lut", "aa", "gpu ms", "total ms", "ref ms", "gpu/ref", "mean err", "max", "PSNR",
                "over %", "edge", "ok", "pareto");
  s << buf;
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf,
                  "%-6s %-8s %5d %5d %5d %3d | %9.2f %9.2f %9.2f %7.2f | %8.3f %4d %7.1f %8.3f %6.2f | %-4s %s\n",
                  r.config.axis.c_str(), r.config.shader.c_str(), r.config.tess, r.config.size, r.config.lut_size, r.config.samples, r.gpu_ms,
                  r.total_ms, r.reference_ms, r.ratio, r.mean_abs, r.max_abs, std::isinf(r.psnr) ? 99.0 : r.psnr,
                  r.fraction_over * 100, r.edge_mean_px, r.pass ? "yes" : "NO", r.pareto ? "*" : "");
    s << buf;
  }
  return s.str();
}

std::string bench_csv(const std::vector<BenchRow>& rows) {
  std::ostringstream s;
  s << "axis,shader,tess,size,lut_size,samples,gpu_ms,total_ms,reference_ms,gpu_over_reference,mean_abs,max_abs,psnr_db,"
       "fraction_over,edge_mean_px,pass,pareto\n";
  for (const auto& r : rows)
    s << r.config.axis << "," << r.config.shader << "," << r.config.tess << "," << r.config.size << "," << r.config.lut_size << ","
      << r.config.samples << "," << r.gpu_ms << "," << r.total_ms << "," << r.reference_ms << "," << r.ratio << ","
      << r.mean_abs << "," << r.max_abs << "," << (std::isinf(r.psnr) ? std::string("inf") : std::to_string(r.psnr))
      << "," << r.fraction_over << "," << r.edge_mean_px << "," << (r.pass ? 1 : 0) << "," << (r.pareto ? 1 : 0)
      << "\n";
  return s.str();
}

std::string bench_json(const std::vector<BenchRow>& rows, const std::string& preset, const std::string& device) {
  nlohmann::json j = {{"preset", preset}, {"device", device}, {"rows", nlohmann::json::array()}};
  for (const auto& r : rows)
    j["rows"].push_back({{"axis", r.config.axis},
                         {"shader", r.config.shader},
                         {"tess", r.config.tess},
                         {"size", r.config.size},
                         {"lut_size", r.config.lut_size},
                         {"samples", r.config.samples},
                         {"gpu_ms", r.gpu_ms},
                         {"total_ms", r.total_ms},
                         {"reference_ms", r.reference_ms},
                         {"gpu_over_reference", r.ratio},
                         {"mean_abs", r.mean_abs},
                         {"max_abs", r.max_abs},
                         {"psnr_db", std::isinf(r.psnr) ? nlohmann::json("inf") : nlohmann::json(r.psnr)},
                         {"fraction_over", r.fraction_over},
                         {"edge_mean_px", r.edge_mean_px},
                         {"pass", r.pass},
                         {"pareto", r.pareto}});
  return j.dump(2);
}

ImageRGBA8 bench_plot(const std::vector<BenchRow>& rows, int W, int H) {
  ImageRGBA8 img(W, H);
  for (size_t i = 0; i < img.pixels.size(); i += 4) {
    img.pixels[i] = img.pixels[i + 1] = img.pixels[i + 2] = 250;
    img.pixels[i + 3] = 255;
  }
  if (rows.empty()) return img;
  const int left = 60, right = 20, top = 30, bottom = 40;
  auto lx = [](double ms) { return std::log10(std::max(ms, 1e-3)); };
  auto ly = [](double err) { return std::log10(std::max(err, 1e-3)); };
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (auto& r : rows) {
    x0 = std::min(x0, lx(r.gpu_ms)); x1 = std::max(x1, lx(r.gpu_ms));
    y0 = std::min(y0, ly(r.mean_abs)); y1 = std::max(y1, ly(r.mean_abs));
  }
  x0 = std::floor(x0); x1 = std::max(std::ceil(x1), x0 + 1);
  y0 = std::floor(y0); y1 = std::max(std::ceil(y1), y0 + 1);
  auto px = [&](double ms) { return left + int((lx(ms) - x0) / (x1 - x0) * (W - left - right)); };
  auto py = [&](double err) { return H - bottom - int((ly(err) - y0) / (y1 - y0) * (H - top - bottom)); };
  auto dot = [&](int cx, int cy, int r, const uint8_t c[4]) {
    for (int y = cy - r; y <= cy + r; ++y)
      for (int x = cx - r; x <= cx + r; ++x)
        if (x >= 0 && y >= 0 && x < W && y < H) std::copy(c, c + 4, img.at(x, y));
  };
  const uint8_t ink[4] = {40, 40, 40, 255}, grid[4] = {215, 215, 215, 255};
  for (double d = x0; d <= x1 + 1e-9; d += 1) {
    int x = left + int((d - x0) / (x1 - x0) * (W - left - right));
    for (int y = top; y <= H - bottom; ++y) std::copy(grid, grid + 4, img.at(x, y));
    char label[32];
    std::snprintf(label, sizeof label, "%g", std::pow(10.0, d));
    draw_text(&img, x - 6, H - bottom + 6, label, ink, 1);
  }
  for (double d = y0; d <= y1 + 1e-9; d += 1) {
    int y = H - bottom - int((d - y0) / (y1 - y0) * (H - top - bottom));
    for (int x = left; x <= W - right; ++x) std::copy(grid, grid + 4, img.at(x, y));
    char label[32];
    std::snprintf(label, sizeof label, "%g", std::pow(10.0, d));
    draw_text(&img, 4, y - 3, label, ink, 1);
  }
  draw_text(&img, left, H - 14, "GPU MS (LOG)", ink, 1);
  draw_text(&img, 4, 8, "MEAN ABS ERROR, 8-BIT LEVELS (LOG); DARK RING = PARETO FRONT", ink, 1);
  struct AxisColor { const char* axis; uint8_t c[4]; };
  const AxisColor colors[] = {{"base", {0, 0, 0, 255}},      {"tess", {200, 40, 40, 255}},
                              {"size", {40, 120, 200, 255}}, {"lut", {40, 160, 60, 255}},
                              {"aa", {180, 100, 0, 255}}};
  int legend_x = W - right - 200;
  for (size_t k = 0; k < 5; ++k) {
    dot(legend_x + int(k) * 40, top - 12, 2, colors[k].c);
    draw_text(&img, legend_x + int(k) * 40 + 5, top - 15, colors[k].axis, ink, 1);
  }
  for (auto& r : rows) {
    const uint8_t* c = colors[0].c;
    for (auto& ac : colors)
      if (r.config.axis == ac.axis) c = ac.c;
    int x = px(r.gpu_ms), y = py(r.mean_abs);
    if (r.pareto) dot(x, y, 5, ink);
    dot(x, y, 3, c);
  }
  return img;
}

}  // namespace toonc::compare
