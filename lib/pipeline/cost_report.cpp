#include "pipeline/cost_report.h"

#include <cstdio>
#include <stdexcept>

#include "emit/template.h"
#include "validate/cost.h"
#include "validate/glslang_compiler.h"
#include "validate/reflection.h"

namespace toonc {
namespace {

// Members of the stage's material block (0 when baked: the plan has no block).
uint32_t count_uniforms(const Reflection& r, const std::string& material_block) {
  const ResourceBinding* block = r.find(material_block);
  return block && block->kind == "uniform_buffer" ? static_cast<uint32_t>(block->members.size()) : 0;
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

}  // namespace

std::vector<StageCostRow> stage_costs(const BuildResult& result) {
  std::vector<StageCostRow> rows;
  for (const auto& f : result.files) {
    for (const auto& s : f.stages) {
      if (!s.cost_measured) continue;
      const PassPlan* pass = result.plan.pass(f.pass);
      rows.push_back({std::string(target_name(f.language)) + " " + s.program + " " + s.stage, s.cost,
                      count_uniforms(s.reflection, pass ? pass->material_block : ""), count_samplers(s.reflection)});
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
  // The hatching layer, with its optional parts (rotation, soft stroke edges).
  HatchStyle& h = s.hatching;
  h.enabled = true;
  if (h.opacity == 0 && h.light_shade_opacity == 0) h.opacity = 1;
  if (h.rotation_degrees == 0) h.rotation_degrees = 45;
  if (h.edge_softness == 0) h.edge_softness = 0.04;
  // The edge pass with every source, the grazing mask and the dilation program.
  EdgeStyle& e = s.edges;
  e.enabled = true;
  e.color.enabled = e.normal.enabled = e.depth.enabled = true;
  e.grazing_mask = true;
  if (e.thickness_px < 2) e.thickness_px = 2;
  return s;
}

StageCostRow handwritten_study_cost() {
  const std::string path = "lib/pipeline/study_handwritten.frag";
  std::string source(embedded_file(path));
  CompileOutput out = compile_to_spirv(source, SourceLanguage::Glsl, ShaderStage::Fragment, "main", path);
  if (!out.ok) {  // the library's own data: a failure is a bug, never an empty row
    std::string why;
    for (const auto& m : out.messages) why += "\n" + m;
    throw std::runtime_error("the study's hand-written shader (" + path + ") does not compile:" + why);
  }
  StageCostRow row{"hand-written study fragment", {}, 0, 0};
  row.cost = measure_cost(out.spirv);
  Reflection r = reflect_spirv(out.spirv);
  row.uniforms = count_uniforms(r, "StudyMaterial");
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
