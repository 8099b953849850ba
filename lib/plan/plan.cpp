#include "plan/plan.h"

#include <algorithm>
#include <cmath>

#include "plan/field_uniforms.h"
#include "plan/plan_edges.h"
#include "plan/plan_hatch.h"
#include "plan/plan_maps.h"

namespace toonc {

const char* target_name(Target t) {
  switch (t) {
    case Target::Godot: return "godot";
    case Target::Glsl: return "glsl";
    case Target::Hlsl: return "hlsl";
    case Target::Wgsl: return "wgsl";
  }
  return "?";
}

const char* pass_name(PassKind p) {
  switch (p) {
    case PassKind::Toon: return "toon";
    case PassKind::Outline: return "outline";
    case PassKind::Hatch: return "hatch";
    case PassKind::Edges: return "edges";
  }
  return "?";
}

std::vector<double> UniformSpec::shader_value() const {
  if (type != UniformType::Color) return value;
  return {srgb_to_linear(value[0]), srgb_to_linear(value[1]), srgb_to_linear(value[2])};
}

const ResourceSpec* PassPlan::resource(ResourceId id) const {
  for (const auto& r : resources)
    if (r.id == id) return &r;
  return nullptr;
}

const PassPlan* Plan::pass(PassKind kind) const {
  for (const auto& p : passes)
    if (p.kind == kind) return &p;
  return nullptr;
}

namespace {

void plan_diffuse(const StyleModel& s, Plan& plan, std::vector<UniformSpec>& u) {
  const DiffuseStyle& d = s.diffuse;
  switch (d.mode) {
    case BandMode::Step:
      plan.features.insert(Feature::DiffuseStep);
      u.push_back(field_uniform("/diffuse/threshold", d.threshold));
      break;
    case BandMode::Bands:
      plan.features.insert(Feature::DiffuseBands);
      for (size_t i = 0; i < d.bands.size(); ++i) {
        UniformFill band{.band = static_cast<int>(i + 1)};
        u.push_back(field_uniform("/diffuse/bands/*/threshold", d.bands[i].threshold, band));
        u.push_back(field_uniform("/diffuse/bands/*/color", d.bands[i].color, band));
      }
      break;
    case BandMode::Curve:
      plan.features.insert(Feature::DiffuseCurve);
      if (d.log2_remap) plan.features.insert(Feature::DiffuseCurveLog2Remap);
      plan.band_lut = bake_band_curve(d.curve, d.lut_size);
      break;
  }
  if (d.shape == BandShape::Graded && d.mode != BandMode::Bands) plan.features.insert(Feature::DiffuseGraded);
  if (d.feather_px > 0 && d.mode != BandMode::Curve) {  // a curve has no threshold to feather
    plan.features.insert(Feature::DiffuseFeather);
    u.push_back(field_uniform("/diffuse/feather_px", d.feather_px));
  }
}

void plan_specular(const SpecularStyle& sp, Plan& plan, std::vector<UniformSpec>& u) {
  if (!sp.enabled) return;
  plan.features.insert(Feature::Specular);
  u.push_back(field_uniform("/specular/color", sp.color));
  u.push_back(field_uniform("/specular/gloss", sp.gloss));
  u.push_back(field_uniform("/specular/threshold", sp.threshold));
  u.push_back(field_uniform("/specular/strength", sp.strength));
  if (sp.feather_px > 0) {
    plan.features.insert(Feature::SpecularFeather);
    u.push_back(field_uniform("/specular/feather_px", sp.feather_px));
  }
}

void plan_rim(const RimStyle& r, Plan& plan, std::vector<UniformSpec>& u) {
  if (!r.enabled) return;
  plan.features.insert(Feature::Rim);
  if (r.shape == BandShape::Graded) plan.features.insert(Feature::RimGraded);
  u.push_back(field_uniform("/rim/color", r.color));
  u.push_back(field_uniform("/rim/threshold", r.threshold));
  u.push_back(field_uniform("/rim/spread", r.spread));
  u.push_back(field_uniform("/rim/lift", r.lift));
  u.push_back(field_uniform("/rim/strength", r.strength));
  if (r.feather_px > 0) {
    plan.features.insert(Feature::RimFeather);
    u.push_back(field_uniform("/rim/feather_px", r.feather_px));
  }
}

PassPlan plan_toon_pass(const StyleModel& s, Plan& plan) {
  PassPlan pass;
  pass.kind = PassKind::Toon;
  pass.material_block = "ToonMaterial";
  std::vector<UniformSpec> u;
  u.push_back(field_uniform("/base_color", s.base_color));
  u.push_back(field_uniform("/shade_color", s.shade_color));
  if (!(s.ambient_color == Color{0, 0, 0})) {  // black ambient adds nothing: no term, no uniform
    plan.features.insert(Feature::Ambient);
    u.push_back(field_uniform("/ambient_color", s.ambient_color));
  }
  plan_diffuse(s, plan, u);
  plan_specular(s.specular, plan, u);
  plan_rim(s.rim, plan, u);
  if (s.shadows == ShadowMode::Fold) plan.features.insert(Feature::ShadowsFold);
  if (s.shadows == ShadowMode::After) plan.features.insert(Feature::ShadowsAfter);
  if (s.multi_light == MultiLightPolicy::Accumulate) {
    plan.features.insert(Feature::LightsAccumulate);
    plan.notes.push_back("godot: lights.policy \"accumulate\" needs every light at once, but Godot's light() runs "
                         "once per light; the Godot shader bands each light on its own (\"per_light\")");
  }
  if (s.clamp_light) plan.features.insert(Feature::LightsClamp);
  pass.uniforms = order_for_block(std::move(u));
  if (plan.has(Feature::DiffuseCurve)) pass.resources.push_back(make_resource(ResourceId::BandCurve));
  if (s.shadows != ShadowMode::None) pass.resources.push_back(make_resource(ResourceId::ShadowMap));
  return pass;
}

PassPlan plan_outline_pass(const OutlineStyle& o, Plan& plan) {
  PassPlan pass;
  pass.kind = PassKind::Outline;
  pass.material_block = "OutlineMaterial";
  plan.features.insert(Feature::Outline);
  plan.features.insert(o.unit == OutlineUnit::Pixels ? Feature::OutlinePixels : Feature::OutlineModel);
  if (o.normals == OutlineNormals::Smoothed) plan.features.insert(Feature::OutlineSmoothed);
  std::vector<UniformSpec> u;
  u.push_back(field_uniform("/outline/color", o.color));
  bool pixels = o.unit == OutlineUnit::Pixels;
  u.push_back(field_uniform(variant_row("/outline/width", pixels ? "pixels" : "model"), o.width));
  if (pixels && o.fade_distance > 0) {
    plan.features.insert(Feature::OutlineFade);
    u.push_back(field_uniform("/outline/fade_distance", o.fade_distance));
  }
  pass.uniforms = order_for_block(std::move(u));
  return pass;
}

// Frame's members for a scene with spot lights, after the ones of make_resource(Frame): the cones
// (docs/shader-interface.md, read by the toon host's toon_light_at).
void add_spot_light_members(ResourceSpec& frame) {
  frame.block_members.push_back(
      {"vec4", "light_spot", "spot lights, view space: xyz = where the cone points, w = cos(half angle)", 4});
  frame.block_members.push_back(
      {"vec4", "light_spot_params", "x = spot_angle_attenuation, y = 1 for a spot light, 0 otherwise", 4});
}

// Every pass reads the Frame block and, unless baked, its material block; then the numbers.
// A scene with spot lights adds their cones to Frame (docs/shader-interface.md).
void add_blocks_and_bindings(PassPlan& pass, bool baked, bool spot_lights) {
  std::vector<ResourceSpec> blocks{make_resource(ResourceId::Frame)};
  if (spot_lights) add_spot_light_members(blocks.front());
  if (!baked) {
    blocks.push_back(make_resource(ResourceId::Material));
    blocks.back().name = pass.material_block;
  }
  pass.resources.insert(pass.resources.begin(), blocks.begin(), blocks.end());
  allocate_bindings(pass.resources);
}

// The derived features (plan/features.h): facts that combine others, decided here once so that
// no emitter has to.
void derive_combined_features(Plan& plan) {
  auto set_if = [&](Feature f, bool on) {
    if (on) plan.features.insert(f);
  };
  auto hard_unless = [&](Feature step, Feature feather) { return plan.has(step) && !plan.has(feather); };
  set_if(Feature::AnyFeather, plan.has(Feature::DiffuseFeather) || plan.has(Feature::SpecularFeather) ||
                                  plan.has(Feature::RimFeather));
  set_if(Feature::AnyHardStep,
         hard_unless(Feature::DiffuseStep, Feature::DiffuseFeather) ||
             hard_unless(Feature::DiffuseBands, Feature::DiffuseFeather) ||
             hard_unless(Feature::Specular, Feature::SpecularFeather) || hard_unless(Feature::Rim, Feature::RimFeather) ||
             hard_unless(Feature::HatchingBanded, Feature::DiffuseCurve));  // the hatch mask's band edges
  set_if(Feature::ReceivedShadows, plan.has(Feature::ShadowsFold) || plan.has(Feature::ShadowsAfter));
  const PassPlan* toon = plan.pass(PassKind::Toon);
  set_if(Feature::ToonShadowMap, toon && toon->uses(ResourceId::ShadowMap));
  bool procedural = plan.has(Feature::HatchingProceduralLines) || plan.has(Feature::HatchingProceduralCrossHatch) ||
                    plan.has(Feature::HatchingProceduralDots);
  set_if(Feature::HatchingProcedural, procedural);
  set_if(Feature::HatchingThresholds, procedural || plan.has(Feature::HatchingThresholdTexture));
  set_if(Feature::HatchTexture, hatch_uses_texture(plan));
  set_if(Feature::HatchBandCurve, plan.has(Feature::HatchingBanded) && plan.has(Feature::DiffuseCurve));
  set_if(Feature::EdgesNormalBuffer, edges_reads_normal(plan));
}

}  // namespace

std::vector<UniformSpec> order_for_block(std::vector<UniformSpec> uniforms) {
  std::vector<UniformSpec> colors, floats, out;
  for (auto& u : uniforms) (u.type == UniformType::Color ? colors : floats).push_back(std::move(u));
  size_t next_float = 0;
  for (auto& c : colors) {
    out.push_back(std::move(c));
    if (next_float < floats.size()) out.push_back(std::move(floats[next_float++]));
  }
  for (; next_float < floats.size(); ++next_float) out.push_back(std::move(floats[next_float]));
  return out;
}

std::vector<float> bake_band_curve(const std::vector<CurvePoint>& points, int size) {
  std::vector<float> lut(static_cast<size_t>(std::max(size, 0)));
  if (points.empty() || size < 2) return lut;
  size_t segment = 0;
  for (int i = 0; i < size; ++i) {
    double x = static_cast<double>(i) / (size - 1);
    while (segment + 2 < points.size() && x > points[segment + 1].x) ++segment;
    const CurvePoint& a = points[segment];
    const CurvePoint& b = points[std::min(segment + 1, points.size() - 1)];
    double t = b.x > a.x ? std::clamp((x - a.x) / (b.x - a.x), 0.0, 1.0) : 1.0;
    lut[static_cast<size_t>(i)] = static_cast<float>(a.y + (b.y - a.y) * t);
  }
  return lut;
}

// A band curve whose *sampled* LUT is a hard step: the step that gives the same image, or a
// negative value. The LUT is read with linear filtering, so a baked 0 texel next to a 1 texel is
// a linear ramp one texel interval (1 / (lut_size - 1)) wide, never a step. A hard step is itself
// a ramp of the tie width 2^-10 (docs/shading-model.md, "Ties"), so the two are the same image
// exactly when every texel is 0 or 1, there is one 0-to-1 transition and no fall, and that ramp
// is no wider than the tie width: lut_size >= 1025. The step then starts where the ramp does,
// at the last 0 texel. (Comparing the curve's points instead would take any rise narrower than a
// texel: with lut_size 2 the identity curve would become a step at 0.5.)
double curve_as_step(const DiffuseStyle& d) {
  constexpr double kTieWidth = 1.0 / 1024;  // the hard step's ramp (templates/common/toon_helpers.glsl)
  if (d.lut_size < 2 || 1.0 / (d.lut_size - 1) > kTieWidth) return -1;
  std::vector<float> lut = bake_band_curve(d.curve, d.lut_size);
  int last_zero = -1;
  for (size_t i = 0; i < lut.size(); ++i) {
    if (lut[i] != 0.0f && lut[i] != 1.0f) return -1;
    if (i > 0 && lut[i - 1] == 1.0f && lut[i] == 0.0f) return -1;  // a fall
    if (lut[i] == 0.0f) last_zero = static_cast<int>(i);
  }
  if (last_zero < 0 || last_zero + 1 >= static_cast<int>(lut.size())) return -1;  // all 1 or all 0: no edge
  return static_cast<double>(last_zero) / (d.lut_size - 1);
}

StyleModel specialize(const StyleModel& style, const SceneModel& scene, std::vector<std::string>& notes) {
  StyleModel s = style;
  if (!scene.receives_shadows && s.shadows != ShadowMode::None) {
    s.shadows = ShadowMode::None;
    notes.push_back("shadows: the scene receives no shadows (receives_shadows: false); received-shadow code left out");
  }
  if (s.specular.enabled && s.specular.strength == 0) {
    s.specular.enabled = false;
    notes.push_back("specular: strength is 0, so the highlight is left out");
  }
  if (s.rim.enabled && s.rim.strength == 0) {
    s.rim.enabled = false;
    notes.push_back("rim: strength is 0, so the rim light is left out");
  }
  if (s.outline.enabled && s.outline.width == 0) {
    s.outline.enabled = false;
    notes.push_back("outline: width is 0, so the outline pass is left out");
  }
  s.maps = specialize_maps(s, notes);
  if (s.diffuse.mode == BandMode::Curve) {  // log2(1 + c) keeps 0 and 1, so the remap changes nothing here
    double threshold = curve_as_step(s.diffuse);
    if (threshold >= 0) {
      s.diffuse.mode = BandMode::Step;
      s.diffuse.threshold = threshold;
      s.diffuse.feather_px = 0;
      notes.push_back("diffuse: the band curve is a single step, so it is emitted as a step at " +
                      std::to_string(threshold) + " with no texture");
    }
  }
  return s;
}

Plan make_plan(const StyleModel& input, const PlanOptions& options) {
  Plan plan;
  plan.scene = options.scene;
  plan.baked = options.bake;
  StyleModel style = specialize(input, options.scene, plan.notes);
  plan.preset_name = style.name;
  plan.maps = style.maps;
  if (options.scene.point_lights + options.scene.spot_lights > 0) plan.features.insert(Feature::LightsPoint);
  if (options.scene.spot_lights > 0) plan.features.insert(Feature::LightsSpot);
  if (options.scene.total_lights() == 1) plan.features.insert(Feature::LightsSingle);
  plan.passes.push_back(plan_toon_pass(toon_style_under_hatching(style, plan.notes), plan));
  plan_hatching(style, style.shadows, plan);
  if (style.outline.enabled) plan.passes.push_back(plan_outline_pass(style.outline, plan));
  plan_maps(style, plan);   // after the passes it adds to (plan/plan_maps.cpp)
  plan_edges(style, plan);  // the screen pass comes last (plan/plan_edges.cpp)
  for (PassPlan& pass : plan.passes) add_blocks_and_bindings(pass, plan.baked, plan.has(Feature::LightsSpot));
  derive_combined_features(plan);
  return plan;
}

}  // namespace toonc
