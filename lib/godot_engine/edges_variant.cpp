#include "godot_engine/edges_variant.h"

#include <filesystem>

#include "io/file_io.h"

namespace toonc::godot_engine {

std::string plan_edges_variant(const BuildResult& result, const EmittedFile& file, const std::string& work,
                               PlannedCheck* out) {
  const std::string& name = result.style.name;
  const std::string display = name + "/" + file.path;
  StyleModel variant = result.style;
  variant.edges.normal.enabled = false;
  variant.edges.grazing_mask = false;
  if (!variant.edges.any_source()) {
    out->notes.push_back({Severity::Note, display, {},
                          "not checked by Godot: this edge shader reads only the normal buffer "
                          "(hint_normal_roughness_texture), which the web export's Compatibility renderer cannot "
                          "compile; toonc's lint and glslang checked it"});
    return {};
  }
  BuildOptions options;
  options.targets = {Target::Godot};
  options.validate = false;
  options.plan.scene = result.plan.scene;
  options.plan.bake = result.plan.baked;
  out->variants.push_back(compile_style(variant, display, options));
  const BuildResult& built = out->variants.back();
  const EmittedFile* shader = nullptr;
  for (const auto& f : built.files)
    if (f.language == Target::Godot && f.kind == "shader" && f.pass == PassKind::Edges) shader = &f;
  if (!shader) return "the Compatibility variant of " + display + " has no edge shader";
  const std::string variant_path = "godot/edges.compatibility.gdshader";
  std::filesystem::path disk = std::filesystem::path(work) / name / variant_path;
  if (!write_file_text(disk.string(), shader->text)) return "cannot write " + disk.string();
  CheckJob job;
  job.disk_path = disk.string();
  job.display_path = name + "/" + variant_path;
  out->jobs.push_back(std::move(job));
  out->sources.push_back(shader->text);
  out->job_result.push_back(&result);
  out->job_file.push_back(shader);
  out->job_plan.push_back(&built.plan);
  out->notes.push_back({Severity::Note, display, {},
                        "checked by Godot as " + name + "/" + variant_path +
                            ", the same shader without the normal source and grazing mask: "
                            "hint_normal_roughness_texture needs Forward+, which the web export does not have; the "
                            "normal-buffer code was checked by toonc's lint and glslang only"});
  return {};
}

}  // namespace toonc::godot_engine
