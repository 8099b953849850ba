#include "godot_render/godot_parity.h"

#include "compare/render_check.h"
#include "render/preset_input.h"

namespace toonc::godot_render {

bool ParityRun::ok() const {
  if (!godot.booted || !godot.error.empty()) return false;
  for (const auto& p : presets)
    if (!p.pass()) return false;
  return true;
}

GodotRenderJob parity_job(const BuildResult& build, const render::Scene& scene, int samples) {
  GodotRenderJob job;
  job.id = build.style.name + "." + scene.name;
  job.build = &build;
  job.scene = scene;
  job.samples = samples;
  return job;
}

bool check_godot_parity(render::Renderer& renderer, const std::vector<const BuildResult*>& builds,
                        const render::Scene& scene, const godot_engine::EngineLocation& engine,
                        const ParityOptions& options, ParityRun* out, std::string* error, bool* environment_missing) {
  *environment_missing = false;
  std::vector<GodotRenderJob> jobs;
  out->presets.clear();
  for (const BuildResult* b : builds) {
    jobs.push_back(parity_job(*b, scene, options.samples));
    PresetParity p;
    p.build = b;
    render::RenderOptions ro;
    ro.samples = options.samples;
    render::RenderError rerr;
    compare::RenderCheck check;
    // The GLSL render, and on the sphere scene the CPU reference for the probes.
    if (compare::check_against_reference(renderer, *b, Target::Glsl, scene, ro, options.compare,
                                         options.probe_tolerance, &check, &rerr)) {
      p.glsl = check.gpu.image;
      p.probes = check.probes;  // positions and expected values; re-checked on Godot's frame below
    } else if (rerr.kind == render::RenderErrorKind::Unsupported) {
      render::RenderInput input;
      std::string why;
      if (!render::make_render_input(*b, Target::Glsl, &input, &why)) {
        *error = b->style.name + ": " + why;
        return false;
      }
      rerr = {};
      if (!renderer.render(scene, input, ro, &check.gpu, &rerr)) {
        *error = b->style.name + ": " + rerr.message;
        return false;
      }
      p.glsl = check.gpu.image;
    } else {
      *error = b->style.name + ": " + rerr.message;
      return false;
    }
    out->presets.push_back(std::move(p));
  }
  jobs.insert(jobs.end(), options.extra_jobs.begin(), options.extra_jobs.end());
  out->godot = render_in_godot(engine, jobs, options.project, options.work_dir, options.timeout_s);
  if (!out->godot.booted && out->godot.frames.empty()) {
    *environment_missing = out->godot.environment_missing;
    *error = out->godot.error;
    return false;
  }
  for (size_t i = 0; i < out->presets.size() && i < out->godot.frames.size(); ++i) {
    PresetParity& p = out->presets[i];
    p.godot = out->godot.frames[i];
    if (!p.godot.rendered) continue;
    p.report = compare::compare_images(p.godot.image, p.glsl, options.compare);
    std::vector<compare::Probe> probes;
    for (const auto& r : p.probes) probes.push_back(r.probe);
    p.probes = compare::check_probes(p.godot.image, probes, options.probe_tolerance);
    p.probes_pass = true;
    for (const auto& r : p.probes) p.probes_pass = p.probes_pass && r.pass;
  }
  return true;
}

}  // namespace toonc::godot_render
