#include "wgsl_render/webgpu_render.h"

#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/file_io.h"

namespace toonc::wgsl_render {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using render::RenderError;
using render::RenderErrorKind;

// The harness's output; empty when it wrote none.
std::string read_all(const std::string& path) {
  std::string text;
  return read_file_text(path, &text) ? text : std::string();
}

// `stem.<name>`: `count` values of T (the page's texels, little-endian as this host), or false.
template <typename T>
bool read_texels(const std::string& stem, const std::string& name, size_t count, std::vector<T>* out,
                 RenderError* error) {
  std::string bytes = read_all(stem + "." + name);
  if (bytes.size() != count * sizeof(T)) {
    *error = {RenderErrorKind::VulkanFailure, "the WebGPU render wrote " + std::to_string(bytes.size()) + " bytes of " +
                                                  name + ", not " + std::to_string(count * sizeof(T))};
    return false;
  }
  out->resize(count);
  std::memcpy(out->data(), bytes.data(), bytes.size());
  return true;
}

// The edge package's outputs as the Vulkan edge pass gives them (render/edges_pass.h): the
// normals as the 8-bit values the shaders read, the depth per pixel, the pictures encoded.
bool read_edge_outputs(const std::string& stem, WebGpuFrame* f, RenderError* error) {
  render::GBuffer& g = f->gbuffer;
  const int w = f->image.width, h = f->image.height;
  const size_t pixels = size_t(w) * h;
  std::vector<uint8_t> normal8;
  if (!read_texels(stem, "color.f32", pixels * 4, &g.color, error) ||
      !read_texels(stem, "normal.rgba", pixels * 4, &normal8, error) ||
      !read_texels(stem, "depth.f32", pixels, &g.depth, error) ||
      !read_texels(stem, "edges_first.f32", pixels * 4, &f->edges.first_pass, error) ||
      !read_texels(stem, "edges.f32", pixels * 4, &f->edges.final_rgba, error))
    return false;
  g.width = w;
  g.height = h;
  g.normal.resize(pixels * 4);
  for (size_t i = 0; i < normal8.size(); ++i) g.normal[i] = normal8[i] / 255.0f;
  f->has_edges = true;
  f->edges.image = render::opaque_srgb_image(w, h, f->edges.final_rgba);
  f->toon_image = render::opaque_srgb_image(w, h, g.color);
  f->image = f->edges.image;
  return true;
}

}  // namespace

bool render_frames(const godot_engine::EngineLocation& engine, const std::vector<FramePackage>& packages,
                   const std::string& work_dir, int timeout_s, WebGpuRun* out, RenderError* error) {
  *out = {};
  std::vector<std::string> args = {engine.harness_dir + "/wgsl-render", "--json"};
  std::vector<std::string> stems;
  for (size_t i = 0; i < packages.size(); ++i) {
    std::string stem = fs::absolute(fs::path(work_dir) / ("frame" + std::to_string(i))).string();
    const std::vector<uint8_t>& blob = packages[i].blob;
    if (!write_file_text(stem + ".json", packages[i].json) ||
        !write_file_text(stem + ".bin", std::string(blob.begin(), blob.end()))) {
      *error = {RenderErrorKind::EnvironmentMissing, "cannot write the frame package " + stem + ".json"};
      return false;
    }
    stems.push_back(stem);
    args.push_back(stem + ".json");
  }
  std::string out_path = work_dir + "/wgsl-render.out", err_path = work_dir + "/wgsl-render.err";
  godot_engine::HarnessProcess p = godot_engine::run_harness_process(engine, args, out_path, err_path, timeout_s);
  out->wall_ms = p.wall_ms;
  if (!p.spawn_error.empty()) {
    *error = {RenderErrorKind::EnvironmentMissing, p.spawn_error};
    return false;
  }
  if (p.timed_out) {
    *error = {RenderErrorKind::VulkanFailure, "the WebGPU render did not finish within " + std::to_string(timeout_s) + " s"};
    return false;
  }
  // A {"boot": ...} line, then one {"frame": <json path>, ...} line per package.
  std::istringstream lines(read_all(out_path));
  std::string line;
  bool booted = false;
  std::vector<json> records(packages.size());
  while (std::getline(lines, line)) {
    json r = json::parse(line, nullptr, false);
    if (r.is_discarded() || !r.is_object()) continue;
    if (r.contains("boot")) {
      booted = r["boot"].value("ok", false);
      out->adapter = r["boot"].value("adapter", std::string());
      out->boot_ms = r["boot"].value("ms", 0);
      if (!booted) {
        *error = {RenderErrorKind::EnvironmentMissing, r["boot"].value("error", std::string("WebGPU unavailable"))};
        return false;
      }
      continue;
    }
    std::string frame = r.value("frame", std::string());
    for (size_t i = 0; i < stems.size(); ++i)
      if (frame == stems[i] + ".json") records[i] = r;
  }
  if (!booted) {
    *error = {RenderErrorKind::EnvironmentMissing, "the WebGPU harness gave no WebGPU device (exit " +
                                                       std::to_string(p.exit_status) +
                                                       "): " + read_all(err_path).substr(0, 2000)};
    return false;
  }
  for (size_t i = 0; i < packages.size(); ++i) {
    const json& r = records[i];
    if (r.is_null()) {
      *error = {RenderErrorKind::VulkanFailure, "the WebGPU harness did not answer for frame " + std::to_string(i) +
                                                    ": " + read_all(err_path).substr(0, 2000)};
      return false;
    }
    if (!r.value("ok", false)) {
      *error = {RenderErrorKind::VulkanFailure, "WebGPU: " + r.value("error", std::string("the render failed"))};
      return false;
    }
    json package = json::parse(packages[i].json);
    WebGpuFrame f;
    f.image = ImageRGBA8(package.value("width", 0), package.value("height", 0));
    f.gpu_ms = r.value("ms", 0.0);
    if (package.contains("edges")) {
      if (!read_edge_outputs(stems[i], &f, error)) return false;
      out->frames.push_back(std::move(f));
      continue;
    }
    if (package.value("color_format", std::string()) == "rgba32float") {
      const int w = f.image.width, h = f.image.height;
      if (!read_texels(stems[i], "color.f32", size_t(w) * h * 4, &f.linear, error)) return false;
      f.image = render::opaque_srgb_image(w, h, f.linear);
      out->frames.push_back(std::move(f));
      continue;
    }
    std::string pixels = read_all(stems[i] + ".rgba");
    if (pixels.size() != f.image.pixels.size()) {
      *error = {RenderErrorKind::VulkanFailure, "the WebGPU render of frame " + std::to_string(i) + " returned " +
                                                    std::to_string(pixels.size()) + " bytes, not " +
                                                    std::to_string(f.image.pixels.size())};
      return false;
    }
    std::copy(pixels.begin(), pixels.end(), f.image.pixels.begin());
    out->frames.push_back(std::move(f));
  }
  return true;
}

int default_timeout_s(size_t frames) { return 60 + 30 * static_cast<int>(frames); }

bool render_preset(const godot_engine::EngineLocation& engine, const BuildResult& build, const render::Scene& scene,
                   const render::RenderOptions& options, const std::string& work_dir, WebGpuFrame* out,
                   std::string* adapter, RenderError* error) {
  FramePackage package;
  const bool edge_pass = build.plan.pass(PassKind::Edges) != nullptr;
  if (!make_preset_frame_package(build, scene, options, &package, error, edge_pass)) return false;
  WebGpuRun run;
  if (!render_frames(engine, {package}, work_dir, default_timeout_s(1), &run, error)) return false;
  *out = std::move(run.frames[0]);
  if (adapter) *adapter = run.adapter;
  return true;
}

}  // namespace toonc::wgsl_render
