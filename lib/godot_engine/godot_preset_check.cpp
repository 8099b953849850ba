#include "godot_engine/godot_preset_check.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "emit/shader_context.h"
#include "godot_engine/edges_variant.h"
#include "plan/plan_edges.h"
#include "plan/plan_hatch.h"
#include "image/image.h"
#include "io/file_io.h"

namespace toonc::godot_engine {
namespace fs = std::filesystem;

namespace {

std::string absolute(const std::string& p) {
  std::error_code ec;
  return fs::absolute(p, ec).lexically_normal().string();
}

bool write_text(const fs::path& path, const std::string& text) { return write_file_text(path.string(), text); }

// The band curve as Godot's CurveTexture holds it: texel i = curve(i / width) (not
// i / (width - 1), which is plan.band_lut's layout), gray in RGBA8.
ImageRGBA8 curve_texture_image(const StyleModel& style) {
  const int width = std::max(style.diffuse.lut_size, 2);
  std::vector<float> samples = bake_band_curve(style.diffuse.curve, width + 1);  // x = i / width
  ImageRGBA8 img(width, 1);
  for (int i = 0; i < width; ++i) {
    double v = std::clamp(static_cast<double>(samples[static_cast<size_t>(i)]), 0.0, 1.0);
    auto g = static_cast<uint8_t>(v * 255.0 + 0.5);
    uint8_t* p = img.at(i, 0);
    p[0] = p[1] = p[2] = g;
    p[3] = 255;
  }
  return img;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> uniform_params(const PassPlan& pass) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& u : pass.uniforms) {
    if (u.value.empty()) continue;
    if (u.value.size() == 1) {
      out.emplace_back(u.name, format_float(u.value[0]));
    } else {
      // A JSON array: the viewer makes 3 numbers a Vector3 (a vec3 uniform with source_color takes
      // the sRGB-encoded value as written in the .tres), 4 a Color.
      std::string s = "[";
      for (size_t i = 0; i < u.value.size(); ++i) s += (i ? "," : "") + format_float(u.value[i]);
      out.emplace_back(u.name, s + "]");
    }
  }
  return out;
}

std::string plan_godot_check(const std::vector<const BuildResult*>& results, const PresetCheckOptions& options,
                             PlannedCheck* out) {
  const std::string work = absolute(options.work_dir);
  const std::string shots = options.screenshot_dir.empty() ? std::string() : absolute(options.screenshot_dir);
  for (const BuildResult* r : results) {
    const std::string& name = r->style.name;
    for (const auto& f : r->files) {
      if (!f.is_godot_shader()) continue;  // the passes' shaders and the resolve
      if (f.kind == "shader" && f.pass == PassKind::Edges && edges_reads_normal(r->plan)) {  // Forward+ only: check a variant
        std::string error = plan_edges_variant(*r, f, work, out);
        if (!error.empty()) return error;
        continue;
      }
      fs::path disk = fs::path(work) / name / f.path;
      if (!write_text(disk, f.text)) return "cannot write " + disk.string();
      CheckJob job;
      job.disk_path = disk.string();
      job.display_path = name + "/" + f.path;
      if (!shots.empty() && f.pass == PassKind::Toon) {
        job.screenshot = (fs::path(shots) / (name + ".png")).string();
        if (const PassPlan* pass = r->plan.pass(PassKind::Toon)) {
          job.params = uniform_params(*pass);
          if (pass->uses(ResourceId::BandCurve)) {
            fs::path png = fs::path(work) / name / "band_curve_godot.png";
            std::string error;
            if (!write_png(png.string(), curve_texture_image(r->style), &error)) return png.string() + ": " + error;
            job.params.emplace_back("band_curve", "@" + png.string());
          }
          // The toon pass's texture files (the folded hatch pattern, the preset's maps), bound by
          // the names the plan gives them, so the screenshot shows the ink and the maps.
          for (const ResourceSpec& res : pass->resources)
            for (const auto& b : r->binaries)
              if ((res.id == ResourceId::HatchPattern || is_map(res.id)) && b.path == res.file) {
                fs::path png = fs::path(work) / name / (res.name + "_godot.png");
                if (!write_text(png, std::string(b.bytes.begin(), b.bytes.end()))) return "cannot write " + png.string();
                job.params.emplace_back(res.name, "@" + png.string());
              }
        }
      }
      out->jobs.push_back(std::move(job));
      out->sources.push_back(f.text);
      out->job_result.push_back(r);
      out->job_file.push_back(&f);
      out->job_plan.push_back(&r->plan);
    }
  }
  if (!shots.empty()) {
    std::error_code ec;
    fs::create_directories(shots, ec);
    if (ec) return "cannot create " + shots + ": " + ec.message();
  }
  return {};
}

void cross_check_uniforms(const FileResult& file, const PassPlan* pass, Diagnostics* diagnostics) {
  if (!file.answered || !file.uniforms_reported || !pass) return;
  std::map<std::string, std::string> seen;
  for (const auto& u : file.uniforms) seen.emplace(u.name, u.type);
  std::set<std::string> planned;
  for (const auto& u : pass->uniforms) {
    planned.insert(u.name);
    auto it = seen.find(u.name);
    if (it == seen.end()) {
      diagnostics->error(file.display_path, {},
                         "Godot does not see uniform `" + u.name + "`, which the plan has and the .tres sets");
      continue;
    }
    const char* want = u.type == UniformType::Color ? "color" : u.type == UniformType::Float ? "float" : nullptr;
    if (want && it->second != want) {
      diagnostics->error(file.display_path, {},
                         "Godot sees uniform `" + u.name + "` as " + it->second + ", the plan has " + want);
    }
  }
  if (pass->uses(ResourceId::BandCurve)) {
    planned.insert("band_curve");
    auto it = seen.find("band_curve");
    if (it == seen.end() || it->second != "sampler2D")
      diagnostics->error(file.display_path, {}, "Godot does not see the sampler2D `band_curve` the .tres sets");
  }
  for (const auto& u : file.uniforms) {
    // Textures belong to features the plan lists apart from the material block; other uniforms
    // Godot sees but the plan does not would stay at their shader default in every material.
    if (!planned.count(u.name) && u.type.rfind("sampler", 0) != 0)
      diagnostics->warning(file.display_path, {},
                           "Godot sees uniform `" + u.name + "` (" + u.type + "), which is not in the plan");
  }
}

GodotCheckReport check_godot_shaders(const std::vector<const BuildResult*>& results, const EngineLocation& engine,
                                     const PresetCheckOptions& options) {
  GodotCheckReport report;
  std::string error = plan_godot_check(results, options, &report.planned);
  if (!error.empty()) {
    report.run.error = error;
    return report;
  }
  for (const auto& note : report.planned.notes) report.diagnostics.add(note);
  const auto& jobs = report.planned.jobs;
  int timeout = options.timeout_s > 0 ? options.timeout_s : 90 + 30 * static_cast<int>(jobs.size());
  report.run = run_engine(engine, jobs, report.planned.sources, absolute(options.work_dir), timeout);
  for (size_t i = 0; i < report.run.files.size() && i < jobs.size(); ++i) {
    const FileResult& f = report.run.files[i];
    for (const auto& d : f.diagnostics) report.diagnostics.add(d);
    // The resolve's one uniform is its own, not a pass plan's.
    const EmittedFile& file = *report.planned.job_file[i];
    if (f.ok && file.kind == "shader")
      cross_check_uniforms(f, report.planned.job_plan[i]->pass(file.pass), &report.diagnostics);
  }
  return report;
}

}  // namespace toonc::godot_engine
