// A switched-off feature leaves no trace: no code, no uniform, no texture in any target.
// Each case builds a preset with everything on, then with one feature off, and checks that the
// feature's identifiers appear in the first and in none of the second's files (comments
// excluded: they are words for people, not code).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "pipeline/pipeline.h"

namespace toonc {
namespace {

using nlohmann::json;

json everything_on() {
  return json::parse(R"({
    "name": "full",
    "diffuse": {"mode": "step", "threshold": 0.4, "feather_px": 1},
    "specular": {"gloss": 8, "threshold": 0.5, "feather_px": 1},
    "rim": {"threshold": 0.3, "spread": 0.5, "shape": "graded", "feather_px": 1},
    "shadows": {"received": "after"},
    "lights": {"policy": "per_light", "clamp": true},
    "outline": {"unit": "pixels", "width": 2, "fade_distance": 10, "normals": "smoothed"}
  })");
}

// everything_on() with the layers over it as well: the hatch layer (textured, rotated, soft
// strokes) and the edge pass with every source, the grazing mask and 3 px lines.
json everything_on_with_layers() {
  json p = everything_on();
  p["hatching"] = json::parse(R"({"rotation_degrees": 30, "edge_softness": 0.05,
    "source": {"kind": "threshold_texture", "pattern": "cross_hatch", "texture_size": 64}})");
  p["edges"] = json::parse(R"({"grazing_mask": true, "sources": {"color": {}, "normal": {}, "depth": {}},
    "line": {"thickness_px": 3}})");
  return p;
}

// Identifier tokens of every emitted file (and binary file names), comments stripped.
std::set<std::string> tokens_of(const BuildResult& r, std::set<std::string>* paths = nullptr) {
  static const std::regex comment(R"(//[^\n]*)");
  static const std::regex ident(R"([A-Za-z_][A-Za-z0-9_]*)");
  std::set<std::string> out;
  for (const auto& f : r.files) {
    std::string code = std::regex_replace(f.text, comment, "");
    for (auto it = std::sregex_iterator(code.begin(), code.end(), ident); it != std::sregex_iterator(); ++it)
      out.insert(it->str());
    if (paths) paths->insert(f.path);
  }
  for (const auto& b : r.binaries)
    if (paths) paths->insert(b.path);
  return out;
}

BuildResult build(const json& preset) {
  BuildResult r = compile_preset_text(preset.dump(), "full.json", BuildOptions{});
  EXPECT_TRUE(r.preset_ok && r.shaders_ok) << r.diagnostics.format();
  return r;
}

struct StripCase {
  const char* name;
  std::function<void(json&)> switch_off;
  std::vector<std::string> identifiers;  // present when on, absent when off
  std::vector<std::string> files;        // emitted only when on
  std::vector<std::string> snippets = {}; // code text present when on, absent when off
};

// All emitted text, comments stripped, for snippet searches.
std::string code_of(const BuildResult& r) {
  static const std::regex comment(R"(//[^\n]*)");
  std::string all;
  for (const auto& f : r.files) all += std::regex_replace(f.text, comment, "");
  return all;
}

std::vector<StripCase> cases() {
  return {
      {"specular", [](json& p) { p["specular"]["enabled"] = false; },
       {"toon_specular", "specular_color", "specular_gloss", "specular_threshold", "specular_strength",
        "specular_feather_px", "SPECULAR_LIGHT", "specular", "light_specular"},
       {}},
      {"rim", [](json& p) { p.erase("rim"); },
       {"toon_rim", "rim_color", "rim_threshold", "rim_spread", "rim_strength", "rim_feather_px"}, {}},
      {"outline", [](json& p) { p["outline"]["enabled"] = false; },
       {"outline_color", "outline_width", "outline_fade_distance", "outline_offset_clip", "next_pass"},
       {"godot/outline.gdshader", "glsl/outline.vert", "glsl/outline.frag", "hlsl/outline.hlsl", "wgsl/outline.wgsl"}},
      {"outline_fade", [](json& p) { p["outline"].erase("fade_distance"); }, {"outline_fade_distance"}, {}},
      {"outline_smoothed", [](json& p) { p["outline"].erase("normals"); },
       {"smooth_normal", "outline_smoothed_normal", "CUSTOM0"}, {}},
      {"received_shadows", [](json& p) { p["shadows"]["received"] = "none"; },
       {"shadow_map", "shadow_sampler", "Shadow", "view_to_shadow", "toon_received_shadow", "key_shadow", "shadow",
},
       {},
       {"float shadow = LIGHT_IS_DIRECTIONAL ? ATTENUATION : 1.0"}},
      {"every_feather",
       [](json& p) {
         p["diffuse"]["feather_px"] = 0;
         p["specular"]["feather_px"] = 0;
         p["rim"]["feather_px"] = 0;
       },
       {"dFdx", "dFdy", "ddx", "ddy", "toon_feather_width", "toon_feathered_step", "band_feather_px", "specular_feather_px", "rim_feather_px"}, {}},
      {"light_clamp", [](json& p) { p["lights"]["clamp"] = false; }, {}, {},
       {"light_diffuse = clamp(light_diffuse, 0.0, 1.0)", "light_specular = clamp(light_specular, 0.0, 1.0)"}},
  };
}

// Builds `base`, then `base` with each case's feature off, and checks the case's identifiers,
// files and snippets appear in the first and nowhere in the second.
void expect_stripped(const json& base, const std::vector<StripCase>& cases) {
  const auto on_result = build(base);
  std::set<std::string> on_paths;
  const auto on_tokens = tokens_of(on_result, &on_paths);
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    json preset = base;
    c.switch_off(preset);
    BuildResult off_result = build(preset);
    std::set<std::string> off_paths;
    auto off_tokens = tokens_of(off_result, &off_paths);
    for (const auto& id : c.identifiers) {
      EXPECT_TRUE(on_tokens.count(id)) << "`" << id << "` should appear when " << c.name << " is on";
      EXPECT_FALSE(off_tokens.count(id)) << "`" << id << "` is still emitted with " << c.name << " off";
    }
    for (const auto& f : c.files) {
      EXPECT_TRUE(on_paths.count(f)) << f;
      EXPECT_FALSE(off_paths.count(f)) << f << " is still emitted with " << c.name << " off";
    }
    for (const auto& snippet : c.snippets) {
      EXPECT_NE(code_of(on_result).find(snippet), std::string::npos) << snippet;
      EXPECT_EQ(code_of(off_result).find(snippet), std::string::npos) << snippet << " is still emitted";
    }
    // The manifest lists no uniform of the switched-off feature either.
    auto manifest = json::parse(off_result.manifest_json);
    for (const auto& u : manifest["uniforms"])
      for (const auto& id : c.identifiers) EXPECT_NE(u["name"].get<std::string>(), id);
  }
}

TEST(FeatureStripping, SwitchedOffFeatureLeavesNoTrace) { expect_stripped(everything_on(), cases()); }

std::vector<StripCase> layer_cases() {
  return {
      {"hatching", [](json& p) { p.erase("hatching"); },
       {"hatch_color", "hatch_opacity", "hatch_scale", "hatch_max_density", "hatch_pattern", "hatch_pattern_sampler",
        "hatch_rotation_degrees", "hatch_edge_softness", "hatch_alpha"},
       {"godot/hatch.gdshader", "glsl/hatch.vert", "glsl/hatch.frag", "hlsl/hatch.hlsl", "wgsl/hatch.wgsl", "textures/hatch_pattern.png"}},
      {"hatch_rotation", [](json& p) { p["hatching"]["rotation_degrees"] = 0; }, {"hatch_rotation_degrees"}, {}},
      {"hatch_soft", [](json& p) { p["hatching"]["edge_softness"] = 0; }, {"hatch_edge_softness"}, {}},
      {"edges", [](json& p) { p.erase("edges"); },
       {"edge_line_color", "edge_opacity", "scene_color", "scene_normal", "scene_depth", "edge_mask",
        "screen_texture", "edge_fetch_color"},
       {"godot/edges.gdshader", "godot/edges_material.tres", "godot/edges_quad.tscn", "glsl/edges.vert",
        "glsl/edges.frag", "glsl/edges_dilate.frag", "hlsl/edges.hlsl", "wgsl/edges.wgsl"}},
      {"edges_dilate", [](json& p) { p["edges"]["line"]["thickness_px"] = 1; },
       {"edge_thickness_px", "edge_mask", "edges_dilate_ps", "edges_dilate_fs", "edge_dilate_source"}, {"glsl/edges_dilate.frag"}},
      {"edges_normal_buffer",
       [](json& p) {
         p["edges"]["sources"].erase("normal");
         p["edges"]["grazing_mask"] = false;
       },
       {"scene_normal", "edge_fetch_normal", "normal_roughness_texture", "edge_normal_weight"}, {}},
      {"edges_depth", [](json& p) {
         p["edges"]["sources"].erase("depth");
         p["edges"]["grazing_mask"] = false;
       },
       {"scene_depth", "edge_fetch_ndc_depth", "depth_texture", "edge_depth_weight"}, {}},
  };
}

// The hatch layer and the edge pass leave no trace either (textures and programs included).
TEST(FeatureStripping, SwitchedOffLayerLeavesNoTrace) { expect_stripped(everything_on_with_layers(), layer_cases()); }

TEST(FeatureStripping, CurveTextureOnlyInCurveMode) {
  json curve = everything_on();
  curve["diffuse"] = json::parse(R"({"mode": "curve", "curve": {"points": [[0, 0], [1, 1]], "log2_remap": true}})");
  std::set<std::string> paths;
  auto with_curve = tokens_of(build(curve), &paths);
  EXPECT_TRUE(paths.count("textures/band_curve.png"));
  for (const char* id : {"band_curve", "band_curve_sampler", "toon_sample_band_curve", "toon_lut_uv", "CurveTexture", "log2"})
    EXPECT_TRUE(with_curve.count(id)) << id;

  std::set<std::string> step_paths;
  auto step = tokens_of(build(everything_on()), &step_paths);
  EXPECT_FALSE(step_paths.count("textures/band_curve.png"));
  for (const char* id : {"band_curve", "band_curve_sampler", "toon_sample_band_curve", "toon_lut_uv", "CurveTexture", "log2"})
    EXPECT_FALSE(step.count(id)) << id;
}

TEST(FeatureStripping, AccumulateCodeOnlyWhenAsked) {
  json acc = everything_on();
  acc["lights"]["policy"] = "accumulate";
  auto with_acc = tokens_of(build(acc));
  auto per_light = tokens_of(build(everything_on()));
  for (const char* id : {"toon_accumulate_light", "toon_resolve_accumulated", "toon_luminance"}) {
    EXPECT_TRUE(with_acc.count(id)) << id;
    EXPECT_FALSE(per_light.count(id)) << id;
  }
}

}  // namespace
}  // namespace toonc
