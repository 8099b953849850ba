#include "pipeline/pipeline.h"

#include "plan/plan_maps.h"

#include <filesystem>
#include <regex>

#include "concurrency/parallel_for.h"
#include "io/file_io.h"
#include "pipeline/build_inputs.h"
#include "pipeline/lut_texture.h"
#include "pipeline/manifest.h"
#include "pipeline/targets.h"
#include "plan/plan_edges.h"
#include "shading_lang/library_parser.h"
#include "preset/preset_reader.h"
#include "texture/hatch_texture.h"
#include "validate/glslang_compiler.h"
#include "validate/reflection.h"

namespace toonc {
namespace {

// Turns a positioned message ("path:line:col: error: text") back into a diagnostic.
void add_message(Diagnostics& diags, const std::string& message, const char* rule) {
  Diagnostic d = parse_diagnostic(message);
  d.rule = rule;
  diags.add(d);
}

// Every file validates on its own (its backend: glslang, spirv-val, reflection per stage; the
// Godot lint and resource checks), so files run on worker threads (-j); their messages are then
// added in file order, so the report is the same at any -j.
void validate_files(BuildResult& r, const std::string& display_root, bool measure) {
  ValidationContext ctx{r.plan, r.files, r.binaries, display_root, measure};
  std::vector<std::vector<std::string>> messages(r.files.size());
  parallel_for(r.files.size(), [&](size_t i) { messages[i] = backend_for(r.files[i].language).validate(r.files[i], ctx); });
  for (size_t i = 0; i < r.files.size(); ++i) {
    const EmittedFile& f = r.files[i];
    // The rule id a report (SARIF, --json) names: what kind of file the message is about.
    const char* rule = f.kind == "material" || f.kind == "uid" ? "godot-resource" : f.kind == "scene" ? "godot-scene" : "shader";
    for (const auto& m : messages[i]) add_message(r.diagnostics, m, rule);
  }
}

// Every pair of targets that compile to SPIR-V must declare the same interface for each stage of
// each program: the later target's file carries the error.
void cross_check_reflection(BuildResult& r, const std::string& display_root) {
  for (const EmittedFile& a : r.files) {
    for (EmittedFile& b : r.files) {
      if (a.language >= b.language || a.pass != b.pass) continue;
      for (const StageResult& sa : a.stages) {
        for (const StageResult& sb : b.stages) {
          if (sa.program != sb.program || stage_from_name(sa.stage) != stage_from_name(sb.stage)) continue;
          if (!sa.valid || !sb.valid || sa.spirv.empty() || sb.spirv.empty()) continue;  // WGSL: no SPIR-V
          for (const auto& d : compare_reflections(sa.reflection, target_name(a.language), sb.reflection,
                                                   target_name(b.language))) {
            r.diagnostics.error(display_root + b.path, {}, std::string(pass_name(b.pass)) + " " + sb.entry +
                                                               ": reflection mismatch: " + d);
            b.valid = false;
          }
        }
      }
    }
  }
}

std::vector<EmittedFile> emit_all(const StyleModel& style, const Plan& plan, const std::set<Target>& targets) {
  std::vector<EmittedFile> files;
  for (const Backend* backend : backends()) {
    if (!targets.count(backend->target())) continue;
    for (auto& f : backend->generate(style, plan)) files.push_back(std::move(f));
  }
  return files;
}

// The bytes of a texture the build writes (plan/resources.h: source generated or preset file).
bool texture_bytes(const ResourceSpec& texture, const BuildResult& r, std::vector<uint8_t>* bytes, std::string* why) {
  switch (texture.id) {
    case ResourceId::BandCurve:
      *bytes = encode_lut_png16(r.plan.band_lut);
      return true;
    case ResourceId::HatchPattern:
      return hatch_texture_png(r.style.hatching, bytes, why);
    case ResourceId::BaseMap:
    case ResourceId::ShadeMap:
    case ResourceId::NormalMap:
    case ResourceId::ControlMap:
    case ResourceId::EmissionMap:
      *bytes = style_map(r.style, texture.id).png;  // the preset's PNG as the reader checked it
      return true;
    case ResourceId::Frame:
    case ResourceId::Material:
    case ResourceId::ShadowMap:
    case ResourceId::SceneColor:
    case ResourceId::SceneNormal:
    case ResourceId::SceneDepth:
    case ResourceId::EdgeMask:
      break;  // supplied by the host
  }
  *why = std::string("no file for the host's `") + texture.name + "`";
  return false;
}

// Each texture file some requested target reads, once (the toon and hatch passes share them).
// With BuildOptions::textures off (`check`), a generated texture is listed unmade: it is
// deterministic and needs no checking. A preset's own file is still read and checked.
void add_texture_files(BuildResult& r, const BuildOptions& options, const std::string& display_path) {
  const std::set<Target>& targets = options.targets;
  std::set<ResourceId> written;
  for (const PassPlan& pass : r.plan.passes) {
    for (const ResourceSpec& res : pass.resources) {
      if (res.is_block() || res.source == ResourceSource::Host || written.count(res.id)) continue;
      bool read = false;
      for (Target t : targets) read = read || backend_for(t).reads_texture_file(res);
      if (!read) continue;
      written.insert(res.id);
      BinaryFile file{res.file, {}};
      std::string why;
      if (!options.textures && res.source == ResourceSource::Generated) file.deferred = true, r.binaries.push_back(std::move(file));
      else if (texture_bytes(res, r, &file.bytes, &why)) r.binaries.push_back(std::move(file));
      else r.diagnostics.error(display_path, {}, why);
    }
  }
}

}  // namespace

const EmittedFile* BuildResult::find_file(Target language, PassKind pass) const {
  for (const auto& f : files)
    if (f.language == language && f.pass == pass && f.kind == "shader") return &f;
  return nullptr;
}

std::vector<std::pair<std::string, std::string_view>> BuildResult::outputs() const {
  std::vector<std::pair<std::string, std::string_view>> out;
  for (const auto& f : files) out.emplace_back(f.path, f.text);
  for (const auto& b : binaries)
    if (!b.deferred) out.emplace_back(b.path, std::string_view(reinterpret_cast<const char*>(b.bytes.data()), b.bytes.size()));
  return out;
}

const StageResult* BuildResult::find_stage(Target language, PassKind pass, const std::string& stage) const {
  for (const auto& f : files)
    if (f.language == language && f.pass == pass)
      for (const auto& s : f.stages)
        if (s.stage == stage) return &s;
  return nullptr;
}

BuildResult emit_preset_text(const std::string& json_text, const std::string& display_path,
                             const BuildOptions& options) {
  Diagnostics diags;
  auto style = read_preset_text(json_text, display_path, diags, options.preset);
  if (!style) {
    BuildResult r;
    r.diagnostics = diags;
    r.diagnostics.set_missing_rules("preset");
    return r;
  }
  BuildOptions with_inputs = options;
  with_inputs.inputs_fingerprint = inputs_fingerprint(json_text, *style, options);
  return emit_style(*style, display_path, with_inputs);
}

BuildResult compile_preset_text(const std::string& json_text, const std::string& display_path,
                                const BuildOptions& options) {
  BuildResult r = emit_preset_text(json_text, display_path, options);
  validate_emitted(r, display_path, options);
  return r;
}

BuildResult read_preset_only(const std::string& path, const BuildOptions& options) {
  BuildResult r;
  CheckedRead file = read_checked_file(path, {kMaxDocumentBytes, "", "the preset file"});
  if (!file.ok) {
    r.diagnostics.error(path, {}, file.error);
    r.diagnostics.set_missing_rules("preset");
    return r;
  }
  auto style = read_preset_text(file.bytes, path, r.diagnostics, options.preset);
  r.diagnostics.set_missing_rules("preset");
  if (!style) return r;
  r.style = *style;
  r.folder = options.folder_name.empty() ? r.style.name : options.folder_name;
  r.preset_ok = true;
  r.inputs_fingerprint = inputs_fingerprint(file.bytes, r.style, options);
  return r;
}

BuildResult emit_style(const StyleModel& style, const std::string& display_path, const BuildOptions& options) {
  BuildResult r;
  r.style = style;
  r.inputs_fingerprint = options.inputs_fingerprint;
  // The edge pass reads buffers the scene must have (plan/plan_edges.cpp): a preset error.
  for (const auto& problem : edges_scene_problems(style.edges, options.plan.scene))
    r.diagnostics.error(display_path, {}, problem);
  r.diagnostics.set_missing_rules("preset");
  if (r.diagnostics.has_errors()) return r;
  r.folder = options.folder_name.empty() ? r.style.name : options.folder_name;
  r.plan = make_plan(r.style, options.plan);
  // What a requested target cannot generate is a preset error too (e.g. Godot's normal buffer).
  for (Target t : options.targets)
    for (const Refusal& refusal : backend_for(t).refusals(r.plan)) r.diagnostics.error(display_path, {}, refusal.message);
  if (r.diagnostics.has_errors()) return r;
  r.preset_ok = true;
  try {
    r.files = emit_all(r.style, r.plan, options.targets);
  } catch (const shading::LibraryError& e) {
    // The shading library (templates/common) left the subset: positioned at the library's line.
    Diagnostic d = parse_diagnostic(e.what());
    d.rule = "shading-library";
    r.diagnostics.add(d);
    return r;
  }
  add_texture_files(r, options, display_path);
  r.diagnostics.set_missing_rules("preset");  // the hatch texture the preset names
  r.validation_pending = true;
  return r;
}

void validate_emitted(BuildResult& r, const std::string& display_path, const BuildOptions& options) {
  if (!r.validation_pending) return;  // stopped before emitting: nothing to validate, no manifest
  r.validation_pending = false;
  std::string display_root = (options.output_dir.empty() ? "" : options.output_dir + "/") + r.folder + "/";
  if (options.validate) {
    validate_files(r, display_root, options.measure_cost);
    cross_check_reflection(r, display_root);
    r.diagnostics.set_missing_rules("shader");
  }
  r.shaders_ok = !r.diagnostics.has_errors();
  // A file name need not be UTF-8; the manifest (JSON) names it escaped.
  r.manifest_json = make_manifest(r, printable_text(std::filesystem::path(display_path).filename().string()));
}

BuildResult compile_style(const StyleModel& style, const std::string& display_path, const BuildOptions& options) {
  BuildResult r = emit_style(style, display_path, options);
  validate_emitted(r, display_path, options);
  return r;
}

BuildResult emit_preset_file(const std::string& path, const BuildOptions& options) {
  CheckedRead file = read_checked_file(path, {kMaxDocumentBytes, "", "the preset file"});
  if (!file.ok) {
    BuildResult r;
    r.diagnostics.error(path, {}, file.error);
    r.diagnostics.set_missing_rules("preset");
    return r;
  }
  return emit_preset_text(file.bytes, path, options);
}

BuildResult compile_preset_file(const std::string& path, const BuildOptions& options) {
  BuildResult r = emit_preset_file(path, options);
  validate_emitted(r, path, options);
  return r;
}

}  // namespace toonc
