// Scene-aware specialization: what a scene cannot run, and features whose parameters make them a
// no-op, leave no code; each removal makes the shader strictly smaller; --bake folds values in.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "pipeline/cost_report.h"
#include "pipeline/pipeline.h"
#include "scene/scene_model.h"

namespace toonc {
namespace {

using nlohmann::json;

const char* kPreset = R"({
  "name": "spec",
  "ambient_color": "#101010",
  "diffuse": {"mode": "step", "threshold": 0.4, "feather_px": 1},
  "specular": {"gloss": 8, "threshold": 0.5, "strength": 1},
  "rim": {"threshold": 0.3, "strength": 1},
  "shadows": {"received": "after"},
  "outline": {"unit": "pixels", "width": 2}
})";

SceneModel scene(const std::string& text) {
  Diagnostics d;
  auto s = read_scene_text(text, "scene.json", d);
  EXPECT_TRUE(s) << d.format();
  return s ? *s : default_scene();
}

BuildResult build(const std::string& preset, const SceneModel& sc = default_scene(), bool bake = false) {
  BuildOptions o;
  o.measure_cost = true;
  o.plan.scene = sc;
  o.plan.bake = bake;
  BuildResult r = compile_preset_text(preset, "spec.json", o);
  EXPECT_TRUE(r.preset_ok && r.shaders_ok) << r.diagnostics.format();
  return r;
}

std::string with(const std::string& base, const std::function<void(json&)>& change) {
  json j = json::parse(base);
  change(j);
  return j.dump();
}

uint32_t fragment_code(const BuildResult& r) {
  const StageResult* s = r.find_stage(Target::Glsl, PassKind::Toon, "fragment");
  return s ? s->cost.code_instructions : 0;
}

std::set<std::string> identifiers(const BuildResult& r) {
  static const std::regex comment(R"(//[^\n]*)"), ident(R"([A-Za-z_][A-Za-z0-9_]*)");
  std::set<std::string> out;
  for (const auto& f : r.files) {
    std::string code = std::regex_replace(f.text, comment, "");
    for (auto it = std::sregex_iterator(code.begin(), code.end(), ident); it != std::sregex_iterator(); ++it)
      out.insert(it->str());
  }
  return out;
}

bool has_note(const BuildResult& r, const std::string& part) {
  for (const auto& n : r.plan.notes)
    if (n.find(part) != std::string::npos) return true;
  return false;
}

TEST(SceneReader, DefaultsAndErrors) {
  SceneModel d = default_scene();
  EXPECT_EQ(d.directional_lights, 1);
  EXPECT_EQ(d.point_lights, 3);
  EXPECT_TRUE(d.receives_shadows);
  Diagnostics diags;
  EXPECT_FALSE(read_scene_text(R"({"lights": {"directional": 3, "point": 3}})", "s.json", diags));
  EXPECT_NE(diags.format().find("s.json:1:12: error: the scene has 6 lights; toonc's shaders take at most 4"),
            std::string::npos)
      << diags.format();
  Diagnostics d2;
  EXPECT_FALSE(read_scene_text(R"({"godot_renderer": "compatibility", "buffers": {"normal": true}, "sky": 1})", "s.json", d2));
  EXPECT_NE(d2.format().find("unknown field `sky` in the scene"), std::string::npos) << d2.format();
  EXPECT_NE(d2.format().find("compatibility renderer has no normal-roughness buffer"), std::string::npos) << d2.format();
}

TEST(Specialization, EachSceneRemovalIsStrictlySmallerAndLeavesNoTrace) {
  BuildResult base = build(kPreset);
  auto base_ids = identifiers(base);

  BuildResult directional = build(kPreset, scene(R"({"lights": {"directional": 2, "point": 0}})"));
  EXPECT_LT(fragment_code(directional), fragment_code(base));
  EXPECT_TRUE(base_ids.count("falloff"));
  EXPECT_FALSE(identifiers(directional).count("falloff"));

  BuildResult single = build(kPreset, scene(R"({"lights": {"directional": 1, "point": 0}})"));
  EXPECT_LT(fragment_code(single), fragment_code(directional));
  EXPECT_TRUE(identifiers(directional).count("count"));
  EXPECT_FALSE(identifiers(single).count("count"));

  BuildResult unshadowed = build(kPreset, scene(R"({"receives_shadows": false})"));
  EXPECT_LT(fragment_code(unshadowed), fragment_code(base));
  EXPECT_TRUE(has_note(unshadowed, "receives no shadows"));
  for (const char* id : {"shadow_map", "shadow_sampler", "toon_received_shadow", "view_to_shadow"}) {
    EXPECT_TRUE(base_ids.count(id)) << id;
    EXPECT_FALSE(identifiers(unshadowed).count(id)) << id;
  }
}

TEST(Specialization, NoOpParametersLeaveNoCode) {
  BuildResult base = build(kPreset);
  struct Case {
    const char* what;
    std::function<void(json&)> change;
    std::vector<std::string> gone;
    const char* note;
  } cases[] = {
      {"rim strength 0", [](json& p) { p["rim"]["strength"] = 0; }, {"toon_rim", "rim_color"}, "rim: strength is 0"},
      {"specular strength 0", [](json& p) { p["specular"]["strength"] = 0; }, {"toon_specular", "specular_color"},
       "specular: strength is 0"},
      {"black ambient", [](json& p) { p["ambient_color"] = "#000000"; }, {"ambient_color"}, nullptr},
      {"outline width 0", [](json& p) { p["outline"]["width"] = 0; }, {"outline_width", "outline_color"},
       "outline: width is 0"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    BuildResult r = build(with(kPreset, c.change));
    auto ids = identifiers(r);
    for (const auto& id : c.gone) {
      EXPECT_TRUE(identifiers(base).count(id)) << id;
      EXPECT_FALSE(ids.count(id)) << id;
    }
    if (c.note) EXPECT_TRUE(has_note(r, c.note));
    if (std::string(c.what) != "outline width 0") EXPECT_LT(fragment_code(r), fragment_code(base));
  }
}

TEST(Specialization, SingleStepCurveBecomesAStepWithoutTexture) {
  // 2048 texels: the sampled LUT's ramp (1/2047) is narrower than a hard step's tie width (2^-10).
  std::string curve = with(kPreset, [](json& p) {
    p["diffuse"] = json::parse(R"({"mode": "curve", "curve": {"points": [[0, 0], [0.5, 0], [0.5002, 1], [1, 1]], "lut_size": 2048}})");
  });
  BuildResult r = build(curve);
  EXPECT_TRUE(r.plan.has(Feature::DiffuseStep));
  EXPECT_FALSE(r.plan.has(Feature::DiffuseCurve));
  EXPECT_TRUE(r.binaries.empty());
  EXPECT_FALSE(identifiers(r).count("band_curve"));
  EXPECT_TRUE(has_note(r, "single step"));
  // A curve with two rises stays a curve.
  std::string two = with(kPreset, [](json& p) {
    p["diffuse"] = json::parse(R"({"mode": "curve", "curve": {"points": [[0, 0], [0.3, 0], [0.301, 1], [0.6, 1], [0.601, 0], [1, 0]]}})");
  });
  EXPECT_TRUE(build(two).plan.has(Feature::DiffuseCurve));
}

// Issue 16, class 3: a curve becomes a step only when the image is provably the same. The LUT is
// sampled with linear filtering, so a rise between two texels is a ramp one texel interval wide.
TEST(Specialization, CurveStaysACurveUnlessItsSampledLutIsAStep) {
  auto curve_of = [](const char* diffuse) {
    return with(kPreset, [&](json& p) { p["diffuse"] = json::parse(diffuse); });
  };
  // The identity curve in a 2-texel LUT is a linear ramp, not a step at 0.5.
  EXPECT_TRUE(build(curve_of(R"({"mode": "curve", "curve": {"points": [[0, 0], [1, 1]], "lut_size": 2}})"))
                  .plan.has(Feature::DiffuseCurve));
  // A sharp rise in a 256-texel LUT is a ramp 1/255 wide: four times the tie width.
  EXPECT_TRUE(build(curve_of(R"({"mode": "curve", "curve": {"points": [[0, 0], [0.5, 0], [0.502, 1], [1, 1]], "lut_size": 256}})"))
                  .plan.has(Feature::DiffuseCurve));
  // A gradual rise bakes partial texels: not binary.
  EXPECT_TRUE(build(curve_of(R"({"mode": "curve", "curve": {"points": [[0, 0], [0.25, 0], [0.75, 1], [1, 1]], "lut_size": 2049}})"))
                  .plan.has(Feature::DiffuseCurve));
  BuildResult step = build(curve_of(R"({"mode": "curve", "curve": {"points": [[0, 0], [0.5, 0], [0.5002, 1], [1, 1]], "lut_size": 2048}})"));
  ASSERT_TRUE(step.plan.has(Feature::DiffuseStep));
  // The step starts where the sampled ramp does: at the last 0 texel, 1023 / 2047.
  EXPECT_TRUE(has_note(step, std::to_string(1023.0 / 2047.0)));
}

TEST(Bake, ValuesBecomeConstantsAndNoMaterialBlockRemains) {
  BuildResult baked = build(kPreset, default_scene(), true);
  for (const auto& f : baked.files) {
    for (const auto& s : f.stages) {
      EXPECT_EQ(s.reflection.find("ToonMaterial"), nullptr) << f.path;
      EXPECT_EQ(s.reflection.find("OutlineMaterial"), nullptr) << f.path;
    }
  }
  const EmittedFile* frag = baked.find_file(Target::Glsl, PassKind::Toon);
  ASSERT_NE(frag, nullptr);
  const EmittedFile* glsl_frag = nullptr;
  for (const auto& f : baked.files)
    if (f.path == "glsl/toon.frag") glsl_frag = &f;
  ASSERT_NE(glsl_frag, nullptr);
  EXPECT_NE(glsl_frag->text.find("const float band_threshold = 0.4;"), std::string::npos);
  const EmittedFile* hlsl = baked.find_file(Target::Hlsl, PassKind::Toon);
  EXPECT_NE(hlsl->text.find("static const float band_threshold = 0.4;"), std::string::npos);
  const EmittedFile* godot = baked.find_file(Target::Godot, PassKind::Toon);
  EXPECT_EQ(godot->text.find("uniform float band_threshold"), std::string::npos);
  EXPECT_NE(godot->text.find("const float band_threshold = 0.4;"), std::string::npos);
  for (const auto& f : baked.files)
    if (f.kind == "material") EXPECT_EQ(f.text.find("shader_parameter/"), std::string::npos);
  // Folding the values lets the optimizer remove work.
  EXPECT_LT(fragment_code(baked), fragment_code(build(kPreset)));
}

TEST(Cost, EverythingOnIsNeverSmallerAndTheStudyReferenceCompiles) {
  BuildResult lean = build(R"({"name": "lean", "diffuse": {"mode": "step", "feather_px": 0}, "shadows": {"received": "none"}})");
  BuildOptions o;
  o.measure_cost = true;
  BuildResult full = compile_style(everything_on(lean.style), "lean.json", o);
  ASSERT_TRUE(full.shaders_ok) << full.diagnostics.format();
  EXPECT_LT(fragment_code(lean), fragment_code(full));
  StageCostRow study = handwritten_study_cost();
  EXPECT_GT(study.cost.code_instructions, 20u);
  EXPECT_EQ(study.cost.texture_samples, 1u);
  EXPECT_EQ(study.uniforms, 5u);
}

}  // namespace
}  // namespace toonc
