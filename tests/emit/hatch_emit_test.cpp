// The hatching layer in the emitted files: a pattern source, tone or option that is not used
// leaves no code, no uniform, no texture and no sampler; the toon pass gives the received
// shadows to the hatch layer; the .tres chains the passes and references the texture.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "godot_text/godot_text_resource.h"
#include "pipeline/pipeline.h"

namespace toonc {
namespace {

using nlohmann::json;

json hatched(json hatching) {
  json p = json::parse(R"({"name": "hatched", "diffuse": {"mode": "step", "threshold": 0.4},
                          "shadows": {"received": "after"}})");
  p["hatching"] = std::move(hatching);
  return p;
}

BuildResult build(const json& preset) {
  BuildResult r = compile_preset_text(preset.dump(), "hatched.json", BuildOptions{});
  EXPECT_TRUE(r.preset_ok && r.shaders_ok) << r.diagnostics.format();
  return r;
}

// Identifier tokens of every emitted file, comments stripped.
std::set<std::string> tokens(const BuildResult& r) {
  static const std::regex comment(R"(//[^\n]*)");
  static const std::regex ident(R"([A-Za-z_][A-Za-z0-9_]*)");
  std::set<std::string> out;
  for (const auto& f : r.files) {
    std::string code = std::regex_replace(f.text, comment, "");
    for (auto it = std::sregex_iterator(code.begin(), code.end(), ident); it != std::sregex_iterator(); ++it)
      out.insert(it->str());
  }
  return out;
}

// The emitted file at `path` (e.g. "glsl/hatch.frag").
const std::string& text_of(const BuildResult& r, const std::string& path) {
  for (const auto& f : r.files)
    if (f.path == path) return f.text;
  static const std::string none;
  ADD_FAILURE() << "no " << path;
  return none;
}

bool has_binary(const BuildResult& r, const std::string& path) {
  for (const auto& b : r.binaries)
    if (b.path == path) return true;
  return false;
}

TEST(HatchEmit, OffMeansNoHatchFileCodeOrTexture) {
  json p = hatched({{"enabled", false}});
  BuildResult r = build(p);
  for (const auto& f : r.files) EXPECT_EQ(f.path.find("hatch"), std::string::npos) << f.path;
  auto t = tokens(r);
  for (const char* id : {"hatch_color", "hatch_pattern", "hatch_alpha", "HatchMaterial"}) EXPECT_FALSE(t.count(id)) << id;
  EXPECT_FALSE(has_binary(r, "textures/hatch_pattern.png"));
  EXPECT_FALSE(r.plan.has(Feature::Hatching));
}

TEST(HatchEmit, InvisibleInkIsLeftOutWithANote) {
  BuildResult r = build(hatched({{"opacity", 0}, {"light_shade_opacity", 0}}));
  EXPECT_FALSE(r.plan.pass(PassKind::Hatch));
  EXPECT_TRUE(r.plan.has(Feature::ShadowsAfter));  // the toon pass keeps its shadows then
  bool noted = false;
  for (const auto& n : r.plan.notes) noted = noted || n.find("hatch pass is left out") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(HatchEmit, EveryTargetHasTheHatchPassWithTheSameUniforms) {
  BuildResult r = build(hatched(json::object()));
  for (Target t : {Target::Godot, Target::Glsl, Target::Hlsl}) ASSERT_TRUE(r.find_file(t, PassKind::Hatch)) << target_name(t);
  const PassPlan* hatch = r.plan.pass(PassKind::Hatch);
  ASSERT_TRUE(hatch);
  EXPECT_EQ(hatch->material_block, "HatchMaterial");
  const std::string& godot = r.find_file(Target::Godot, PassKind::Hatch)->text;
  for (const auto& u : hatch->uniforms) {
    EXPECT_NE(godot.find("uniform " + std::string(u.type == UniformType::Color ? "vec3 " : "float ") + u.name), std::string::npos) << u.name;
    if (u.type == UniformType::Float) EXPECT_NE(godot.find(u.name + " : hint_range("), std::string::npos) << u.name;
  }
  // The GLSL and HLSL material blocks are the plan's list, checked by reflection on every build;
  // here: both declare the pattern at the documented bindings.
  const StageResult* glsl = r.find_stage(Target::Glsl, PassKind::Hatch, "fragment");
  ASSERT_TRUE(glsl && glsl->valid);
  const ResourceBinding* tex = glsl->reflection.find("hatch_pattern");
  ASSERT_TRUE(tex);
  EXPECT_EQ(tex->binding, 7u);
  EXPECT_TRUE(has_binary(r, "textures/hatch_pattern.png"));
}

TEST(HatchEmit, TheHatchLayerOwnsTheReceivedShadows) {
  BuildResult r = build(hatched(json::object()));
  EXPECT_FALSE(r.plan.has(Feature::ShadowsAfter));
  EXPECT_TRUE(r.plan.has(Feature::HatchingReceivedShadow));
  EXPECT_FALSE(r.plan.pass(PassKind::Toon)->uses(ResourceId::ShadowMap));
  EXPECT_TRUE(r.plan.pass(PassKind::Hatch)->uses(ResourceId::ShadowMap));
  EXPECT_EQ(text_of(r, "glsl/toon.frag").find("shadow_map"), std::string::npos);
  EXPECT_NE(text_of(r, "glsl/hatch.frag").find("toon_received_shadow(view_position, view_normal)"), std::string::npos);
  EXPECT_NE(text_of(r, "godot/hatch.gdshader").find("ATTENUATION"), std::string::npos);
  bool noted = false;
  for (const auto& n : r.plan.notes) noted = noted || n.find("owns the received shadows") != std::string::npos;
  EXPECT_TRUE(noted);
  // Without received shadows neither pass samples a shadow map.
  json p = hatched(json::object());
  p["shadows"]["received"] = "none";
  BuildResult none = build(p);
  EXPECT_FALSE(tokens(none).count("shadow_map"));
}

struct SourceCase {
  json source;
  std::vector<std::string> present, absent;
  bool texture;
};

TEST(HatchEmit, UnusedPatternSourcesLeaveNoCodeAndNoSampler) {
  std::vector<SourceCase> cases = {
      {{{"kind", "threshold_texture"}}, {"hatch_pattern", "hatch_threshold_coverage", "hatch_max_density"},
       {"hatch_rgb_coverage", "hatch_procedural_value"}, true},
      {{{"kind", "rgb_texture"}}, {"hatch_pattern", "hatch_rgb_coverage"},
       {"hatch_threshold_coverage", "hatch_procedural_value", "hatch_max_density", "hatch_edge_softness"}, true},
      {{{"kind", "procedural"}, {"pattern", "dots"}}, {"hatch_procedural_value", "hatch_procedural_detail"},
       {"hatch_pattern", "hatch_pattern_sampler", "hatch_texel", "hatch_texture_size", "hatch_rgb_coverage"}, false},
  };
  for (const auto& c : cases) {
    BuildResult r = build(hatched({{"source", c.source}}));
    auto t = tokens(r);
    for (const auto& id : c.present) EXPECT_TRUE(t.count(id)) << c.source.dump() << " lacks " << id;
    for (const auto& id : c.absent) EXPECT_FALSE(t.count(id)) << c.source.dump() << " has " << id;
    EXPECT_EQ(has_binary(r, "textures/hatch_pattern.png"), c.texture) << c.source.dump();
    EXPECT_EQ(r.plan.pass(PassKind::Hatch)->uses(ResourceId::HatchPattern), c.texture);
  }
}

TEST(HatchEmit, OptionsLeaveNoCodeWhenNotUsed) {
  auto t_plain = tokens(build(hatched(json::object())));
  for (const char* id : {"hatch_rotate", "hatch_rotation_degrees", "hatch_tone_start", "hatch_triplanar_weights",
                         "object_position"})
    EXPECT_FALSE(t_plain.count(id)) << id;
  EXPECT_TRUE(t_plain.count("hatch_banded_light"));
  auto t_all = tokens(build(hatched({{"rotation_degrees", 20}, {"tone", "continuous"}, {"space", "object"}})));
  for (const char* id : {"hatch_rotate", "hatch_rotation_degrees", "hatch_tone_start", "hatch_triplanar_weights",
                         "object_position", "hatch_derivative_lod"})
    EXPECT_TRUE(t_all.count(id)) << id;
  EXPECT_FALSE(t_all.count("hatch_banded_light"));  // continuous tone: no band thresholds in the hatch pass
  auto t_hard = tokens(build(hatched({{"edge_softness", 0}})));
  EXPECT_FALSE(t_hard.count("hatch_edge_softness"));
}

TEST(HatchEmit, BandsAndCurveMasksFollowTheToonBands) {
  json bands = hatched(json::object());
  bands["diffuse"] = json::parse(R"({"mode": "bands", "bands": [{"threshold": 0.2, "color": "#808080"},
                                                                {"threshold": 0.6, "color": "#ffffff"}]})");
  BuildResult b = build(bands);
  const std::string& frag = text_of(b, "glsl/hatch.frag");
  EXPECT_NE(frag.find("lit += toon_hard_step(band_2_threshold, d) * (1.0 / 2.0);"), std::string::npos);
  json curve = hatched(json::object());
  curve["diffuse"] = json::parse(R"({"mode": "curve", "curve": {"points": [[0, 0], [0.5, 0.5], [1, 1]]}})");
  BuildResult c = build(curve);
  EXPECT_TRUE(c.plan.pass(PassKind::Hatch)->uses(ResourceId::BandCurve));
  EXPECT_NE(text_of(c, "hlsl/hatch.hlsl").find("toon_lut_uv"), std::string::npos);  // clamped
}

TEST(HatchEmit, TresChainsToonHatchOutlineAndReferencesTheTexture) {
  json p = hatched(json::object());
  p["outline"] = {{"width", 2}};
  BuildResult r = build(p);
  const EmittedFile* tres = nullptr;
  for (const auto& f : r.files)
    if (f.path == "godot/toon_material.tres") tres = &f;
  ASSERT_TRUE(tres);
  EXPECT_NE(tres->text.find("[ext_resource type=\"Texture2D\" path=\"../textures/hatch_pattern.png\" id=\"4_hatch_pattern\"]"),
            std::string::npos);
  EXPECT_NE(tres->text.find("shader_parameter/hatch_pattern = ExtResource(\"4_hatch_pattern\")"), std::string::npos);
  size_t toon_next = tres->text.find("[resource]");
  EXPECT_NE(tres->text.find("next_pass = SubResource(\"ShaderMaterial_hatch\")", toon_next), std::string::npos);
  size_t hatch_section = tres->text.find("id=\"ShaderMaterial_hatch\"");
  EXPECT_NE(tres->text.find("next_pass = SubResource(\"ShaderMaterial_outline\")", hatch_section), std::string::npos);
  EXPECT_NE(tres->text.find("load_steps=7 "), std::string::npos);
}

TEST(HatchEmit, GeneratedTextureIsDeterministicAcrossBuilds) {
  json p = hatched({{"source", {{"kind", "rgb_texture"}, {"pattern", "cross_hatch"}, {"texture_size", 128}}}});
  BuildResult a = build(p), b = build(p);
  ASSERT_EQ(a.binaries.size(), b.binaries.size());
  for (size_t i = 0; i < a.binaries.size(); ++i) EXPECT_EQ(a.binaries[i].bytes, b.binaries[i].bytes);
}

}  // namespace
}  // namespace toonc
