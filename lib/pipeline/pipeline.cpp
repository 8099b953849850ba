#include "pipeline/pipeline.h"

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "concurrency/parallel_for.h"
#include "emit/glsl/glsl_writer.h"
#include "emit/godot/godot_uid.h"
#include "emit/godot/godot_writer.h"
#include "emit/hlsl/hlsl_writer.h"
#include "io/file_io.h"
#include "pipeline/build_inputs.h"
#include "pipeline/lut_texture.h"
#include "pipeline/manifest.h"
#include "plan/plan_edges.h"
#include "plan/plan_hatch.h"
#include "preset/preset_reader.h"
#include "texture/hatch_texture.h"
#include "validate/glslang_compiler.h"
#include "validate/godot_lint.h"
#include "validate/godot_scene_check.h"
#include "validate/spirv_validator.h"

namespace toonc {
namespace {

// Turns a positioned message ("path:line:col: error: text") back into a diagnostic.
void add_message(Diagnostics& diags, const std::string& message) {
  static const std::regex re(R"(^(.*?):(\d+):(\d+): (error|warning|note): (.*)$)");
  static const std::regex file_only(R"(^(.*?): (error|warning|note): (.*)$)");
  std::smatch m;
  auto severity = [&](const std::string& s) {
    return s == "error" ? Severity::Error : s == "warning" ? Severity::Warning : Severity::Note;
  };
  Diagnostic d;
  if (std::regex_match(message, m, re)) {
    d = {severity(m[4]), m[1], {std::stoi(m[2]), std::stoi(m[3])}, m[5]};
  } else if (std::regex_match(message, m, file_only)) {
    d = {severity(m[2]), m[1], {}, m[3]};
  } else {
    d = {Severity::Error, "", {}, message};
  }
  diags.add(d);
}

void validate_stage(const EmittedFile& f, StageResult& s, const std::string& display) {
  SourceLanguage lang = f.language == Target::Hlsl ? SourceLanguage::Hlsl : SourceLanguage::Glsl;
  CompileOutput out = compile_to_spirv(f.text, lang, stage_from_name(s.stage), s.entry, display);
  s.messages = out.messages;
  if (!out.ok) return;
  s.spirv = std::move(out.spirv);
  auto val = validate_spirv(s.spirv, display + " (" + s.entry + ")");
  s.messages.insert(s.messages.end(), val.begin(), val.end());
  if (!val.empty()) return;
  s.reflection = reflect_spirv(s.spirv);
  s.valid = true;
}

// The material block each stage sees must hold exactly the plan's uniforms, in order.
void check_block_against_plan(const Plan& plan, const EmittedFile& f, StageResult& s, const std::string& display) {
  const PassPlan* pass = plan.pass(f.pass);
  const ResourceBinding* block = s.reflection.find(pass->material_block);
  if (!block) return;  // a stage that does not use the material (e.g. a pixel stage of flat color) may omit it
  bool same = block->members.size() == pass->uniforms.size();
  for (size_t i = 0; same && i < block->members.size(); ++i) same = block->members[i].name == pass->uniforms[i].name;
  if (!same) {
    s.valid = false;
    s.messages.push_back(display + ": error: block `" + pass->material_block +
                         "` does not hold the plan's uniforms in plan order");
  }
}

// A .tres is plain text: check its section headers and that every ext_resource it names is
// emitted beside it.
std::vector<std::string> check_tres(const EmittedFile& tres, const std::vector<EmittedFile>& files,
                                    const std::vector<BinaryFile>& binaries, const std::string& display) {
  std::vector<std::string> out;
  static const std::regex header(R"(^\[(gd_resource|ext_resource|sub_resource|resource)( [^\]]*)?\]$)");
  static const std::regex ext_path(R"re(path="([^"]+)")re");
  std::istringstream in(tres.text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] != '[') continue;
    if (!std::regex_match(line, header)) {
      out.push_back(display + ":" + std::to_string(n) + ":1: error: malformed resource header");
      continue;
    }
    std::smatch m;
    if (line.rfind("[ext_resource", 0) == 0 && std::regex_search(line, m, ext_path)) {
      std::string target = std::filesystem::path("godot/" + m[1].str()).lexically_normal().generic_string();
      bool found = false;
      for (const auto& f : files) found = found || f.path == target;
      for (const auto& b : binaries) found = found || b.path == target;  // textures/, beside godot/
      if (!found) out.push_back(display + ":" + std::to_string(n) + ":1: error: ext_resource `" + m[1].str() + "` is not emitted");
    }
  }
  return out;
}

// Every file and stage validates on its own (glslang, spirv-val, reflection, the Godot lint), so
// they run on worker threads (-j); their messages are then added in file order, so the report
// is the same at any -j.
void validate_files(BuildResult& r, const std::string& display_root, bool measure) {
  struct Task {
    EmittedFile* file;
    StageResult* stage;  // null: a Godot file
    std::vector<std::string> godot_messages;
  };
  std::vector<Task> tasks;
  for (auto& f : r.files) {
    if (f.language == Target::Godot) tasks.push_back({&f, nullptr, {}});
    for (auto& s : f.stages) tasks.push_back({&f, &s, {}});
  }
  parallel_for(tasks.size(), [&](size_t i) {
    Task& t = tasks[i];
    EmittedFile& f = *t.file;
    std::string display = display_root + f.path;
    if (!t.stage) {
      t.godot_messages = f.kind == "material" ? check_tres(f, r.files, r.binaries, display)
                         : f.kind == "scene"  ? check_godot_scene(f, r.files, display)  // validate/godot_scene_check.cpp
                         : f.kind == "uid"    ? check_godot_uid_file(f, display)        // emit/godot/godot_uid.h
                                              : lint_godot_shader(f.text, display);
      return;
    }
    StageResult& s = *t.stage;
    validate_stage(f, s, display);
    if (s.valid) check_block_against_plan(r.plan, f, s, display);
    if (s.valid && measure) {
      s.cost = measure_cost(s.spirv);
      s.cost_measured = true;
    }
  });
  for (auto& f : r.files) f.valid = true;
  for (const Task& t : tasks) {
    const auto& msgs = t.stage ? t.stage->messages : t.godot_messages;
    for (const auto& m : msgs) add_message(r.diagnostics, m);
    t.file->valid = t.file->valid && (t.stage ? t.stage->valid : msgs.empty());
  }
}

// The HLSL entry that mirrors a GLSL file: glsl/<name>.vert -> <name>_vs, glsl/<name>.frag ->
// <name>_ps (toon.frag -> toon_ps, edges_dilate.frag -> edges_dilate_ps).
std::string hlsl_entry_for(const EmittedFile& glsl) {
  std::string file = glsl.path.substr(glsl.path.rfind('/') + 1);
  size_t dot = file.rfind('.');
  return file.substr(0, dot) + (file.substr(dot) == ".vert" ? "_vs" : "_ps");
}

// The GLSL and HLSL versions of each stage must declare the same interface.
void cross_check_reflection(BuildResult& r, const std::string& display_root) {
  for (const EmittedFile& gf : r.files) {
    if (gf.language != Target::Glsl || gf.stages.empty()) continue;
    const StageResult& g = gf.stages[0];
    std::string entry = hlsl_entry_for(gf);
    for (EmittedFile& hf : r.files) {
      if (hf.language != Target::Hlsl || hf.pass != gf.pass) continue;
      for (const StageResult& h : hf.stages) {
        if (h.entry != entry || !g.valid || !h.valid) continue;
        for (const auto& d : compare_reflections(g.reflection, "glsl", h.reflection, "hlsl")) {
          r.diagnostics.error(display_root + hf.path, {}, std::string(pass_name(gf.pass)) + " " + entry +
                                                              ": reflection mismatch: " + d);
          hf.valid = false;
        }
      }
    }
  }
}

std::vector<EmittedFile> emit_all(const StyleModel& style, const Plan& plan, const std::set<Target>& targets) {
  std::vector<EmittedFile> files;
  auto append = [&](std::vector<EmittedFile> more) {
    for (auto& f : more) files.push_back(std::move(f));
  };
  if (targets.count(Target::Godot)) append(write_godot(style, plan));
  if (targets.count(Target::Glsl)) append(write_glsl(plan));
  if (targets.count(Target::Hlsl)) append(write_hlsl(plan));
  return files;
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

BuildResult compile_preset_text(const std::string& json_text, const std::string& display_path,
                                const BuildOptions& options) {
  Diagnostics diags;
  auto style = read_preset_text(json_text, display_path, diags, options.preset);
  if (!style) {
    BuildResult r;
    r.diagnostics = diags;
    return r;
  }
  BuildOptions with_inputs = options;
  with_inputs.inputs_fingerprint = inputs_fingerprint(json_text, *style, options);
  return compile_style(*style, display_path, with_inputs);
}

BuildResult read_preset_only(const std::string& path, const BuildOptions& options) {
  BuildResult r;
  std::string text;
  if (!read_file_text(path, &text)) {
    r.diagnostics.error(path, {}, "cannot open the preset file");
    return r;
  }
  auto style = read_preset_text(text, path, r.diagnostics, options.preset);
  if (!style) return r;
  r.style = *style;
  r.preset_ok = true;
  r.inputs_fingerprint = inputs_fingerprint(text, r.style, options);
  return r;
}

BuildResult compile_style(const StyleModel& style, const std::string& display_path, const BuildOptions& options) {
  BuildResult r;
  r.style = style;
  r.inputs_fingerprint = options.inputs_fingerprint;
  // The edge pass reads buffers the scene must have (plan/plan_edges.cpp): a preset error.
  for (const auto& problem : edges_scene_problems(style.edges, options.plan.scene, options.targets))
    r.diagnostics.error(display_path, {}, problem);
  if (r.diagnostics.has_errors()) return r;
  r.preset_ok = true;
  r.plan = make_plan(r.style, options.plan);
  r.files = emit_all(r.style, r.plan, options.targets);
  bool gpu_targets = options.targets.count(Target::Glsl) || options.targets.count(Target::Hlsl);
  if (gpu_targets && !r.plan.band_lut.empty())
    r.binaries.push_back({"textures/band_curve.png", encode_lut_png16(r.plan.band_lut)});
  if (hatch_uses_texture(r.plan)) {  // every target samples it (Godot through the .tres)
    BinaryFile png{kHatchTexturePath, {}};
    std::string why;
    // A generated pattern is deterministic and needs no checking: `check` lists it unmade.
    if (!options.textures && r.style.hatching.source.generated) png.deferred = true, r.binaries.push_back(std::move(png));
    else if (hatch_texture_png(r.style.hatching, &png.bytes, &why)) r.binaries.push_back(std::move(png));
    else r.diagnostics.error(display_path, {}, why);
  }
  std::string display_root = (options.output_dir.empty() ? "" : options.output_dir + "/") + r.style.name + "/";
  if (options.validate) {
    validate_files(r, display_root, options.measure_cost);
    cross_check_reflection(r, display_root);
  }
  r.shaders_ok = !r.diagnostics.has_errors();
  r.manifest_json = make_manifest(r, std::filesystem::path(display_path).filename().string());
  return r;
}

BuildResult compile_preset_file(const std::string& path, const BuildOptions& options) {
  std::string text;
  if (!read_file_text(path, &text)) {
    BuildResult r;
    r.diagnostics.error(path, {}, "cannot open the preset file");
    return r;
  }
  return compile_preset_text(text, path, options);
}

}  // namespace toonc
