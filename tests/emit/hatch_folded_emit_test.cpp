// hatching.passes "folded" in the emitted files: one toon pass that mixes the ink itself. No hatch
// pass file and no HatchMaterial in any target; the hatch uniforms in ToonMaterial (block order,
// the band thresholds shared); the pattern and the received shadows in the toon shaders only when
// used; the layered mode's toon shaders untouched.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "pipeline/pipeline.h"

namespace toonc {
namespace {

using nlohmann::json;

json folded(json hatching) {
  json p = json::parse(R"({"name": "folded", "diffuse": {"mode": "step", "threshold": 0.4},
                          "ambient_color": "#202020", "specular": {"gloss": 8, "threshold": 0.5},
                          "shadows": {"received": "after"}})");
  hatching["passes"] = "folded";
  p["hatching"] = std::move(hatching);
  return p;
}

BuildResult build(const json& preset) {
  BuildResult r = compile_preset_text(preset.dump(), "folded.json", BuildOptions{});
  EXPECT_TRUE(r.preset_ok && r.shaders_ok) << r.diagnostics.format();
  return r;
}

// Identifier tokens of the emitted file(s), comments stripped; every file when `path` is empty.
std::set<std::string> tokens(const BuildResult& r, const std::string& path = "") {
  static const std::regex comment(R"(//[^\n]*)");
  static const std::regex ident(R"([A-Za-z_][A-Za-z0-9_]*)");
  std::set<std::string> out;
  for (const auto& f : r.files) {
    if (!path.empty() && f.path != path) continue;
    std::string code = std::regex_replace(f.text, comment, "");
    for (auto it = std::sregex_iterator(code.begin(), code.end(), ident); it != std::sregex_iterator(); ++it)
      out.insert(it->str());
  }
  return out;
}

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

TEST(HatchFoldedEmit, NoHatchPassFileOrHatchMaterialInAnyTarget) {
  BuildResult r = build(folded(json::object()));
  EXPECT_TRUE(r.plan.has(Feature::HatchingFolded));
  EXPECT_FALSE(r.plan.has(Feature::HatchingLayered));
  EXPECT_FALSE(r.plan.pass(PassKind::Hatch));
  for (const auto& f : r.files) {
    EXPECT_NE(f.pass, PassKind::Hatch) << f.path;
    EXPECT_EQ(f.path.find("hatch."), std::string::npos) << f.path;
  }
  auto all = tokens(r);
  for (const char* id : {"HatchMaterial", "ShaderMaterial_hatch", "hatch_vs", "hatch_ps", "next_pass"})
    EXPECT_FALSE(all.count(id)) << id;
  // The toon shaders of every target compute and mix the ink.
  for (const char* path : {"glsl/toon.frag", "hlsl/toon.hlsl", "godot/toon.gdshader"}) {
    auto t = tokens(r, path);
    for (const char* id : {"hatch_alpha", "hatch_color", "hatch_shadow_depth", "hatch_pattern"})
      EXPECT_TRUE(t.count(id)) << path << ": " << id;
  }
  EXPECT_NE(text_of(r, "glsl/toon.frag").find("mix(toon, hatch_color, toon_hatch_alpha())"), std::string::npos);
  EXPECT_NE(text_of(r, "hlsl/toon.hlsl").find("lerp(toon, hatch_color, toon_hatch_alpha(input))"), std::string::npos);
  bool noted = false;
  for (const auto& n : r.plan.notes) noted = noted || n.find("passes \"folded\"") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(HatchFoldedEmit, HatchUniformsJoinToonMaterialInBlockOrderSharingTheBandThreshold) {
  BuildResult r = build(folded(json::object()));
  const PassPlan* toon = r.plan.pass(PassKind::Toon);
  ASSERT_TRUE(toon);
  EXPECT_EQ(toon->material_block, "ToonMaterial");
  std::map<std::string, int> count;
  for (const auto& u : toon->uniforms) ++count[u.name];
  for (const char* name : {"hatch_color", "hatch_opacity", "hatch_light_shade_opacity", "hatch_max_density",
                           "hatch_scale", "hatch_edge_softness", "base_color", "band_threshold"})
    EXPECT_EQ(count[name], 1) << name;  // the banded mask reads the toon's own threshold: one uniform
  std::vector<std::string> names, ordered;
  for (const auto& u : toon->uniforms) names.push_back(u.name);
  for (const auto& u : order_for_block(toon->uniforms)) ordered.push_back(u.name);
  EXPECT_EQ(names, ordered);
  // Godot: the same names, each with a range.
  const std::string& godot = text_of(r, "godot/toon.gdshader");
  for (const auto& u : toon->uniforms)
    if (u.type == UniformType::Float) EXPECT_NE(godot.find(u.name + " : hint_range("), std::string::npos) << u.name;
  // GLSL and HLSL declare the pattern at the documented bindings of the toon pass.
  for (Target t : {Target::Glsl, Target::Hlsl}) {
    const StageResult* fs = r.find_stage(t, PassKind::Toon, t == Target::Hlsl ? "pixel" : "fragment");
    ASSERT_TRUE(fs && fs->valid) << target_name(t);
    const ResourceBinding* tex = fs->reflection.find("hatch_pattern");
    const ResourceBinding* smp = fs->reflection.find("hatch_pattern_sampler");
    ASSERT_TRUE(tex && smp) << target_name(t);
    EXPECT_EQ(tex->binding, 7u);
    EXPECT_EQ(smp->binding, 8u);
  }
  EXPECT_TRUE(toon->uses(ResourceId::HatchPattern));
  EXPECT_TRUE(has_binary(r, "textures/hatch_pattern.png"));
  // The .tres: one material, the pattern on the toon material.
  const std::string& tres = text_of(r, "godot/toon_material.tres");
  EXPECT_NE(tres.find("path=\"../textures/hatch_pattern.png\""), std::string::npos) << tres;
  EXPECT_NE(tres.find("shader_parameter/hatch_pattern = ExtResource(\"4_hatch_pattern\")"), std::string::npos);
  EXPECT_EQ(tres.find("hatch.gdshader"), std::string::npos);
}

TEST(HatchFoldedEmit, ProceduralFoldedHatchHasNoTextureSamplerOrFile) {
  BuildResult r = build(folded({{"source", {{"kind", "procedural"}, {"pattern", "lines"}}}}));
  auto all = tokens(r);
  for (const char* id : {"hatch_pattern", "hatch_pattern_sampler", "hatch_texel", "hatch_texture_size"})
    EXPECT_FALSE(all.count(id)) << id;
  EXPECT_TRUE(all.count("hatch_procedural_value"));
  EXPECT_FALSE(has_binary(r, "textures/hatch_pattern.png"));
  EXPECT_FALSE(r.plan.pass(PassKind::Toon)->uses(ResourceId::HatchPattern));
  EXPECT_EQ(text_of(r, "godot/toon_material.tres").find("hatch_pattern"), std::string::npos);
}

TEST(HatchFoldedEmit, TheToonPassSamplesTheReceivedShadowsForTheInkOnly) {
  BuildResult r = build(folded(json::object()));
  EXPECT_FALSE(r.plan.has(Feature::ShadowsAfter));  // the ink owns them, as in the layered mode
  EXPECT_TRUE(r.plan.has(Feature::HatchingReceivedShadow));
  EXPECT_TRUE(r.plan.pass(PassKind::Toon)->uses(ResourceId::ShadowMap));
  const std::string& frag = text_of(r, "glsl/toon.frag");
  EXPECT_NE(frag.find("float shadow = toon_received_shadow(view_position, view_normal);"), std::string::npos);
  EXPECT_EQ(frag.find("key_shadow"), std::string::npos);  // the toon light itself is unshadowed
  EXPECT_NE(text_of(r, "godot/toon.gdshader").find("hatch_shadow_depth(dot(NORMAL, LIGHT), ATTENUATION)"),
            std::string::npos);
  json p = folded(json::object());
  p["shadows"]["received"] = "none";
  BuildResult none = build(p);
  EXPECT_FALSE(tokens(none).count("shadow_map"));
  EXPECT_FALSE(none.plan.pass(PassKind::Toon)->uses(ResourceId::ShadowMap));
}

TEST(HatchFoldedEmit, GodotScalesTheKeyLightAndTakesBackTheAmbientUnderTheInk) {
  BuildResult r = build(folded(json::object()));
  const std::string& g = text_of(r, "godot/toon.gdshader");
  EXPECT_NE(g.find("DIFFUSE_LIGHT += diffuse * (1.0 - ink);"), std::string::npos) << g;
  // Colors read through toon_linear_color(): linear in every renderer (docs/godot.md, Godot parity).
  EXPECT_NE(g.find("SPECULAR_LIGHT += specular * (1.0 - ink) + ink * (toon_linear_color(hatch_color) - "
                   "toon_linear_color(base_color) * toon_linear_color(ambient_color));"),
            std::string::npos);
  json p = folded(json::object());
  p["ambient_color"] = "#000000";  // black ambient: no term, nothing to take back
  p.erase("specular");
  BuildResult plain = build(p);
  EXPECT_NE(text_of(plain, "godot/toon.gdshader").find("SPECULAR_LIGHT += ink * (toon_linear_color(hatch_color));"), std::string::npos);
}

TEST(HatchFoldedEmit, TriplanarFoldedAddsTheObjectVaryingsToTheToonPassOnly) {
  BuildResult r = build(folded({{"space", "object"}, {"source", {{"kind", "procedural"}, {"pattern", "dots"}}}}));
  EXPECT_NE(text_of(r, "glsl/toon.vert").find("layout(location = 2) out vec3 object_position;"), std::string::npos);
  EXPECT_NE(text_of(r, "hlsl/toon.hlsl").find("output.object_position = input.position;"), std::string::npos);
  EXPECT_NE(text_of(r, "godot/toon.gdshader").find("varying vec3 object_position;"), std::string::npos);
  json layered = folded({{"space", "object"}});
  layered["hatching"]["passes"] = "layered";
  BuildResult l = build(layered);
  EXPECT_TRUE(l.plan.has(Feature::HatchingLayered));
  EXPECT_TRUE(l.plan.pass(PassKind::Hatch));
  EXPECT_EQ(text_of(l, "glsl/toon.vert").find("object_position"), std::string::npos);
}

// The layered mode's toon shaders know nothing of the ink (the folded hooks are off).
TEST(HatchFoldedEmit, LayeredToonShadersHaveNoHatchCode) {
  json p = folded(json::object());
  p["hatching"].erase("passes");
  BuildResult r = build(p);
  ASSERT_TRUE(r.plan.pass(PassKind::Hatch));
  for (const char* path : {"glsl/toon.vert", "glsl/toon.frag", "hlsl/toon.hlsl", "godot/toon.gdshader"})
    for (const auto& id : tokens(r, path)) EXPECT_EQ(id.rfind("hatch", 0), std::string::npos) << path << ": " << id;
  for (const auto& u : r.plan.pass(PassKind::Toon)->uniforms) EXPECT_EQ(u.name.rfind("hatch", 0), std::string::npos);
}

}  // namespace
}  // namespace toonc
