// Texture maps in the emitted shaders: each absent map or control leaves no identifier (the
// feature-stripping rule; identifiers, since Godot's `/** */` tooltips are words for people), bindings come from the plan's one table, Godot gets the right hints,
// NORMAL_MAP, COLOR and the .tres ext_resources (docs/preset.md#maps).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "pipeline/pipeline.h"
#include "test_support.h"

namespace toonc {
namespace {

using nlohmann::json;

json all_maps() {
  json p = json::parse(R"({
    "name": "maps",
    "specular": {}, "rim": {}, "outline": {"width": 2},
    "maps": {
      "base": {"texture": "textures/base.png", "scale_u": 2},
      "shade": {"texture": "textures/shade.png"},
      "normal": {"texture": "textures/ridges_normal.png", "strength": 0.5},
      "control": {"texture": "textures/control.png", "shading_shift": "r", "specular_mask": "g", "rim_mask": "vertex.b"},
      "emission": {"texture": "textures/glow_band.png"},
      "alpha": {"mode": "cutout"}
    }
  })");
  return p;
}

BuildResult build(const json& preset) {
  // Inside tests/golden/inputs/, so the textures resolve beside it.
  BuildResult r = compile_preset_text(preset.dump(), test::source_path("tests/golden/inputs/maps_test.json"), BuildOptions{});
  EXPECT_TRUE(r.preset_ok && r.shaders_ok) << r.diagnostics.format();
  return r;
}

std::set<std::string> tokens_of(const BuildResult& r) {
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

bool has_binary(const BuildResult& r, const std::string& path) {
  for (const auto& b : r.binaries)
    if (b.path == path) return true;
  return false;
}

struct MapCase {
  const char* name;
  std::function<void(json&)> switch_off;
  std::vector<std::string> identifiers;
  std::string texture;  // the file that must go with it
};

TEST(MapsEmit, EachAbsentMapOrControlLeavesNoTrace) {
  const std::vector<MapCase> cases = {
      {"base", [](json& p) { p["maps"].erase("base"); p["maps"].erase("alpha"); },
       {"base_map", "base_map_sampler", "base_map_texel", "base_map_uv", "base_map_scale_u", "toon_alpha",
        "alpha_cutoff", "ALPHA_SCISSOR_THRESHOLD"},
       "textures/base_map.png"},
      {"base_uv", [](json& p) { p["maps"]["base"].erase("scale_u"); }, {"base_map_scale_u", "base_map_offset_v"}, ""},
      {"shade", [](json& p) { p["maps"].erase("shade"); },
       {"shade_map", "shade_map_sampler", "shade_map_texel", "shade_tint", "toon_shade_tint"}, "textures/shade_map.png"},
      {"normal", [](json& p) { p["maps"].erase("normal"); },
       {"normal_map", "normal_map_sampler", "normal_map_strength", "toon_normal_mapped", "tangent", "view_tangent",
        "NORMAL_MAP", "NORMAL_MAP_DEPTH"},
       "textures/normal_map.png"},
      {"control", [](json& p) { p["maps"]["control"] = json::parse(R"({"rim_mask": "vertex.b"})"); },
       {"control_map", "control_map_sampler", "control_map_texel", "shading_shift", "shading_shift_strength",
        "specular_mask", "toon_shading_shift"},
       "textures/control_map.png"},
      {"vertex_color", [](json& p) { p["maps"]["control"].erase("rim_mask"); },
       {"vertex_color", "rim_mask", "COLOR"}, ""},
      {"emission", [](json& p) { p["maps"].erase("emission"); },
       {"emission_map", "emission_map_sampler", "emission_strength", "emission"}, "textures/emission_map.png"},
      {"alpha", [](json& p) { p["maps"].erase("alpha"); }, {"toon_alpha", "alpha_cutoff", "discard", "ALPHA", "ALPHA_SCISSOR_THRESHOLD"}, ""},
      {"all", [](json& p) { p.erase("maps"); },
       {"ToonSurface", "toon_surface", "texcoord", "UV", "view_tangent", "base_map_texel"}, ""},
  };
  BuildResult on = build(all_maps());
  auto on_tokens = tokens_of(on);
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    json p = all_maps();
    c.switch_off(p);
    BuildResult off = build(p);
    auto off_tokens = tokens_of(off);
    for (const auto& id : c.identifiers) {
      EXPECT_TRUE(on_tokens.count(id)) << "`" << id << "` should appear with every map on";
      EXPECT_FALSE(off_tokens.count(id)) << "`" << id << "` is still emitted with " << c.name << " off";
    }
    if (!c.texture.empty()) {
      EXPECT_TRUE(has_binary(on, c.texture)) << c.texture;
      EXPECT_FALSE(has_binary(off, c.texture)) << c.texture << " is still written";
    }
    json manifest = json::parse(off.manifest_json);  // a named json: a range over a temporary's member dangles
    for (const auto& u : manifest["uniforms"])
      for (const auto& id : c.identifiers) EXPECT_NE(u["name"].get<std::string>(), id);
  }
}

TEST(MapsEmit, BindingsComeFromThePlansTable) {
  BuildResult r = build(all_maps());
  const PassPlan* toon = r.plan.pass(PassKind::Toon);
  ASSERT_NE(toon, nullptr);
  const char* names[] = {"base_map", "shade_map", "normal_map", "control_map", "emission_map"};
  int expected = 9;  // after the hatch pattern's 7 and 8
  for (const char* name : names) {
    const ResourceSpec* spec = nullptr;
    for (const auto& res : toon->resources)
      if (res.name == name) spec = &res;
    ASSERT_NE(spec, nullptr) << name;
    EXPECT_EQ(spec->binding, expected) << name;
    EXPECT_EQ(spec->sampler_binding, expected + 1) << name;
    expected += 2;
    // The reflected SPIR-V declares it where the plan says.
    const StageResult* fs = r.find_stage(Target::Glsl, PassKind::Toon, "fragment");
    ASSERT_NE(fs, nullptr);
    bool found = false;
    for (const auto& b : fs->reflection.resources) found = found || (b.name == name && int(b.binding) == spec->binding);
    EXPECT_TRUE(found) << name;
  }
  // The outline binds the base map alone (alpha cutout), at the same binding.
  const PassPlan* outline = r.plan.pass(PassKind::Outline);
  ASSERT_NE(outline, nullptr);
  EXPECT_TRUE(outline->uses(ResourceId::BaseMap));
  EXPECT_FALSE(outline->uses(ResourceId::ShadeMap));
  // The manifest lists each map with its binding, sampler state and file.
  int listed = 0;
  json manifest = json::parse(r.manifest_json);
  for (const auto& t : manifest["textures"])
    if (t["name"].get<std::string>().find("_map") != std::string::npos && t["name"] != "shadow_map") {
      ++listed;
      EXPECT_TRUE(t.contains("filter") && t.contains("address") && t.contains("file")) << t.dump();
    }
  EXPECT_EQ(listed, 6);  // five in the toon pass, the base map again in the outline
}

TEST(MapsEmit, GodotHintsNormalMapColorAndMaterial) {
  json p = all_maps();
  p["maps"]["shade"]["filter"] = "nearest";
  p["maps"]["shade"]["mipmaps"] = false;
  p["maps"]["normal"]["repeat"] = false;
  BuildResult r = build(p);
  const EmittedFile* toon = r.find_file(Target::Godot, PassKind::Toon);
  ASSERT_NE(toon, nullptr);
  const std::string& t = toon->text;
  for (const char* line :
       {"uniform sampler2D base_map : source_color, hint_default_white, filter_linear_mipmap, repeat_enable;",
        "uniform sampler2D shade_map : source_color, hint_default_white, filter_nearest, repeat_enable;",
        "uniform sampler2D normal_map : hint_normal, filter_linear_mipmap, repeat_disable;",
        "uniform sampler2D control_map : hint_default_white, filter_linear_mipmap, repeat_enable;",
        "uniform sampler2D emission_map : source_color, hint_default_black, filter_linear_mipmap, repeat_enable;",
        "NORMAL_MAP = normal_map_texel(normal_map_uv(UV)).rgb;", "NORMAL_MAP_DEPTH = normal_map_strength;",
        "ToonSurface surface = toon_surface(UV, COLOR);", "ALPHA_SCISSOR_THRESHOLD = alpha_cutoff;"})
    EXPECT_NE(t.find(line), std::string::npos) << line << "\n" << t;
  const EmittedFile* tres = nullptr;
  for (const auto& f : r.files)
    if (f.path == "godot/toon_material.tres") tres = &f;
  ASSERT_NE(tres, nullptr);
  for (const char* name : {"base_map", "shade_map", "normal_map", "control_map", "emission_map"}) {
    EXPECT_NE(tres->text.find("path=\"../textures/" + std::string(name) + ".png\""), std::string::npos) << name;
    EXPECT_NE(tres->text.find("shader_parameter/" + std::string(name) + " = ExtResource("), std::string::npos) << name;
  }
  // The GLSL sampler state is the preset's too (manifest: nearest, clamp for these).
  json manifest = json::parse(r.manifest_json);
  for (const auto& tex : manifest["textures"]) {
    if (tex["name"] == "shade_map") EXPECT_EQ(tex["filter"], "nearest");
    if (tex["name"] == "normal_map") EXPECT_EQ(tex["address"], "clamp_to_edge");
  }
}

}  // namespace
}  // namespace toonc
