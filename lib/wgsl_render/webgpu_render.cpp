#include "wgsl_render/webgpu_render.h"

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
    std::string pixels = read_all(stems[i] + ".rgba");
    if (pixels.size() != f.image.pixels.size()) {
      *error = {RenderErrorKind::VulkanFailure, "the WebGPU render of frame " + std::to_string(i) + " returned " +
                                                    std::to_string(pixels.size()) + " bytes, not " +
                                                    std::to_string(f.image.pixels.size())};
      return false;
    }
    std::copy(pixels.begin(), pixels.end(), f.image.pixels.begin());
    f.gpu_ms = r.value("ms", 0.0);
    out->frames.push_back(std::move(f));
  }
  return true;
}

int default_timeout_s(size_t frames) { return 60 + 30 * static_cast<int>(frames); }

bool render_preset(const godot_engine::EngineLocation& engine, const BuildResult& build, const render::Scene& scene,
                   const render::RenderOptions& options, const std::string& work_dir, WebGpuFrame* out,
                   std::string* adapter, RenderError* error) {
  FramePackage package;
  if (!make_preset_frame_package(build, scene, options, &package, error)) return false;
  WebGpuRun run;
  if (!render_frames(engine, {package}, work_dir, default_timeout_s(1), &run, error)) return false;
  *out = std::move(run.frames[0]);
  if (adapter) *adapter = run.adapter;
  return true;
}

}  // namespace toonc::wgsl_render
