#include "pipeline/cost_report.h"

#include <cstdio>

#include "emit/template.h"
#include "validate/glslang_compiler.h"

namespace toonc {
namespace {

uint32_t count_uniforms(const Reflection& r) {
  for (const auto& b : r.resources)
    if (b.kind == "uniform_buffer" && b.name.ends_with("Material"))
      return static_cast<uint32_t>(b.members.size());
  return 0;
}

uint32_t count_samplers(const Reflection& r) {
  uint32_t n = 0;
  for (const auto& b : r.resources) n += b.kind == "texture" || b.kind == "combined_sampler";
  return n;
}

std::string cell(const StageCostRow* row) {
  char buf[64];
  if (!row) return "            -            ";
  std::snprintf(buf, sizeof buf, "%5u %4u %3u %3u %3u", row->cost.code_instructions, row->cost.arithmetic,
                row->cost.texture_samples, row->uniforms, row->samplers);
  return buf;
}

// The program a stage belongs to: its pass, or for a pass with two fragment programs (the edge
// pass's dilation) the GLSL file's or HLSL entry's own name, e.g. "edges_dilate".
std::string program_name(const EmittedFile& f, const StageResult& s) {
  std::string name = f.language == Target::Hlsl ? s.entry : f.path.substr(f.path.rfind('/') + 1);
  size_t cut = f.language == Target::Hlsl ? name.rfind('_') : name.rfind('.');
  return cut == std::string::npos ? pass_name(f.pass) : name.substr(0, cut);
}

}  // namespace

std::vector<StageCostRow> stage_costs(const BuildResult& result) {
  std::vector<StageCostRow> rows;
  for (const auto& f : result.files) {
    for (const auto& s : f.stages) {
      if (!s.cost_measured) continue;
      rows.push_back({std::string(target_name(f.language)) + " " + program_name(f, s) + " " + s.stage, s.cost,
                      count_uniforms(s.reflection), count_samplers(s.reflection)});
    }
  }
  return rows;
}

StyleModel everything_on(const StyleModel& style) {
  StyleModel s = style;
  if (s.diffuse.mode != BandMode::Curve && s.diffuse.feather_px == 0) s.diffuse.feather_px = 1;
  s.specular.enabled = true;
  if (s.specular.strength == 0) s.specular.strength = 1;
  if (s.specular.feather_px == 0) s.specular.feather_px = 1;
  s.rim.enabled = true;
  if (s.rim.strength == 0) s.rim.strength = 1;
  if (s.rim.feather_px == 0) s.rim.feather_px = 1;
  if (s.shadows == ShadowMode::None) s.shadows = ShadowMode::After;
  if (s.ambient_color == Color{0, 0, 0}) s.ambient_color = {0.05, 0.05, 0.07};
  s.clamp_light = true;
  s.outline.enabled = true;
  if (s.outline.width == 0) s.outline.width = s.outline.unit == OutlineUnit::Pixels ? 2 : 0.02;
  if (s.outline.unit == OutlineUnit::Pixels && s.outline.fade_distance == 0) s.outline.fade_distance = 30;
  return s;
}

StageCostRow handwritten_study_cost() {
  const std::string path = "tests/reference/study_handwritten.frag";
  std::string source(embedded_file(path));
  CompileOutput out = compile_to_spirv(source, SourceLanguage::Glsl, ShaderStage::Fragment, "main", path);
  StageCostRow row{"hand-written study fragment", {}, 0, 0};
  if (!out.ok) return row;
  row.cost = measure_cost(out.spirv);
  Reflection r = reflect_spirv(out.spirv);
  row.uniforms = count_uniforms(r);
  row.samplers = count_samplers(r);
  return row;
}

std::string cost_table(const std::vector<StageCostRow>& preset, const std::vector<StageCostRow>& full,
                       const StageCostRow& study) {
  std::string out =
      "SPIR-V after spirv-opt -O: code = instructions in functions, arith = math instructions,\n"
      "tex = texture samples, u = material uniforms, s = textures sampled\n\n";
  char line[256];
  std::snprintf(line, sizeof line, "%-26s %-25s %-25s %-25s\n", "stage", "this preset (scene)", "everything on",
                "hand-written study");
  out += line;
  std::snprintf(line, sizeof line, "%-26s %-25s %-25s %-25s\n", "", " code arith tex   u   s", " code arith tex   u   s",
                " code arith tex   u   s");
  out += line;
  for (const auto& f : full) {
    const StageCostRow* mine = nullptr;
    for (const auto& p : preset)
      if (p.label == f.label) mine = &p;
    bool study_row = f.label == "glsl toon fragment";
    std::snprintf(line, sizeof line, "%-26s %-25s %-25s %-25s\n", f.label.c_str(), cell(mine).c_str(), cell(&f).c_str(),
                  study_row ? cell(&study).c_str() : "");
    out += line;
  }
  return out;
}

}  // namespace toonc
