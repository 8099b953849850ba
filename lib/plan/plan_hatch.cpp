#include "plan/plan_hatch.h"

#include "plan/field_uniforms.h"

namespace toonc {
namespace {

Feature source_feature(const HatchSource& s) {
  switch (s.kind) {
    case HatchSourceKind::RgbTexture: return Feature::HatchingRgbTexture;
    case HatchSourceKind::ThresholdTexture: return Feature::HatchingThresholdTexture;
    case HatchSourceKind::Procedural: break;
  }
  switch (s.pattern) {
    case HatchPattern::Lines: return Feature::HatchingProceduralLines;
    case HatchPattern::CrossHatch: return Feature::HatchingProceduralCrossHatch;
    case HatchPattern::Dots: return Feature::HatchingProceduralDots;
  }
  return Feature::HatchingProceduralLines;
}

// The banded mode masks with the toon pass's own bands, so the hatch pass reads the same
// thresholds (same names, same preset fields) from its own block.
void add_band_uniforms(const StyleModel& s, std::vector<UniformSpec>& u) {
  const DiffuseStyle& d = s.diffuse;
  // The same fields read for another purpose: the comment and the owning feature are the hatch pass's.
  auto for_hatching = [](UniformSpec spec, std::string comment) {
    spec.comment = std::move(comment);
    spec.feature = "hatching.banded";
    return spec;
  };
  if (d.mode == BandMode::Step) {
    u.push_back(for_hatching(field_uniform("/diffuse/threshold", d.threshold),
                             "N.L below which the toon pass shades: the hatch mask's edge"));
  } else if (d.mode == BandMode::Bands) {
    for (size_t i = 0; i < d.bands.size(); ++i) {
      UniformSpec spec = field_uniform("/diffuse/bands/*/threshold", d.bands[i].threshold, {.band = static_cast<int>(i + 1)});
      u.push_back(for_hatching(spec, spec.comment + ": one step less hatch above it"));
    }
  }  // curve mode: the band curve texture, bound to the hatch pass too
}

std::vector<UniformSpec> hatch_uniforms(const StyleModel& s, const Plan& plan) {
  const HatchStyle& h = s.hatching;
  std::vector<UniformSpec> u;
  u.push_back(field_uniform("/hatching/shadow_color", Color{h.shadow_color[0], h.shadow_color[1], h.shadow_color[2]}));
  u.push_back(field_uniform("/hatching/opacity", h.opacity));
  u.push_back(field_uniform("/hatching/light_shade_opacity", h.light_shade_opacity));
  bool thresholds = h.source.kind != HatchSourceKind::RgbTexture;
  if (thresholds) u.push_back(field_uniform("/hatching/max_density", h.max_density));
  u.push_back(field_uniform(variant_row("/hatching/scale", h.space == HatchSpace::Screen ? "screen" : "object"), h.scale));
  if (plan.has(Feature::HatchingRotation)) u.push_back(field_uniform("/hatching/rotation_degrees", h.rotation_degrees));
  if (plan.has(Feature::HatchingSoft)) u.push_back(field_uniform("/hatching/edge_softness", h.edge_softness));
  if (plan.has(Feature::HatchingContinuous)) u.push_back(field_uniform("/hatching/tone_start", h.tone_start));
  if (plan.has(Feature::HatchingBanded)) add_band_uniforms(s, u);
  return order_for_block(std::move(u));
}

// The pattern texture: generated from the preset's procedural pattern, or the preset's own PNG.
ResourceSpec hatch_pattern(const StyleModel& s) {
  ResourceSpec r = make_resource(ResourceId::HatchPattern);
  if (!s.hatching.source.generated) r.source = ResourceSource::PresetFile;
  return r;
}

// Folded: the toon pass mixes the ink into its own color, so the hatch uniforms join ToonMaterial
// (the band thresholds it already has are shared: same names, same preset fields) and the toon
// pass samples the pattern and, when the hatch layer owns them, the received shadows.
void fold_into_toon_pass(const StyleModel& s, std::vector<UniformSpec> hatch, Plan& plan) {
  PassPlan* toon = nullptr;
  for (PassPlan& p : plan.passes)
    if (p.kind == PassKind::Toon) toon = &p;
  if (!toon) return;
  for (UniformSpec& u : hatch) {
    bool shared = false;
    for (const UniformSpec& t : toon->uniforms) shared = shared || t.name == u.name;
    if (!shared) toon->uniforms.push_back(std::move(u));
  }
  toon->uniforms = order_for_block(std::move(toon->uniforms));
  if (hatch_uses_texture(plan)) toon->resources.push_back(hatch_pattern(s));
  if (!toon->uses(ResourceId::ShadowMap) && plan.has(Feature::HatchingReceivedShadow))
    toon->resources.push_back(make_resource(ResourceId::ShadowMap));
  plan.notes.push_back("hatching: passes \"folded\": the toon pass mixes the ink into its own color (one draw, no "
                       "hatch pass), so the hatch uniforms are part of ToonMaterial");
}

}  // namespace

// Ink with no opacity anywhere draws nothing: the layer is a no-op.
bool hatching_draws(const HatchStyle& h) { return h.enabled && (h.opacity > 0 || h.light_shade_opacity > 0); }

StyleModel toon_style_under_hatching(const StyleModel& style, std::vector<std::string>& notes) {
  StyleModel s = style;
  if (!hatching_draws(style.hatching) || style.shadows == ShadowMode::None) return s;
  s.shadows = ShadowMode::None;
  notes.push_back("hatching: the hatch layer owns the received shadows, so the toon pass leaves the shadow "
                  "attenuation out (as the study's week 4 did)");
  return s;
}

void plan_hatching(const StyleModel& s, ShadowMode received_shadows, Plan& plan) {
  const HatchStyle& h = s.hatching;
  if (!h.enabled) return;
  if (!hatching_draws(h)) {
    plan.notes.push_back("hatching: opacity and light_shade_opacity are 0, so the hatch pass is left out");
    return;
  }
  plan.features.insert(Feature::Hatching);
  bool folded = h.passes == HatchPasses::Folded;
  plan.features.insert(folded ? Feature::HatchingFolded : Feature::HatchingLayered);
  plan.features.insert(h.space == HatchSpace::Screen ? Feature::HatchingScreen : Feature::HatchingTriplanar);
  plan.features.insert(source_feature(h.source));
  plan.features.insert(h.tone == HatchTone::Banded ? Feature::HatchingBanded : Feature::HatchingContinuous);
  if (h.rotation_degrees != 0) plan.features.insert(Feature::HatchingRotation);
  if (h.edge_softness > 0 && h.source.kind != HatchSourceKind::RgbTexture) plan.features.insert(Feature::HatchingSoft);
  if (received_shadows != ShadowMode::None) plan.features.insert(Feature::HatchingReceivedShadow);
  if (folded) {
    fold_into_toon_pass(s, hatch_uniforms(s, plan), plan);
    return;
  }

  PassPlan pass;
  pass.kind = PassKind::Hatch;
  pass.material_block = "HatchMaterial";
  pass.uniforms = hatch_uniforms(s, plan);
  if (plan.has(Feature::HatchingBanded) && s.diffuse.mode == BandMode::Curve) {
    pass.resources.push_back(make_resource(ResourceId::BandCurve));
    pass.resources.back().comment = "The toon pass's band curve LUT (lut_size x 1, red channel): the banded mask follows it.";
    pass.resources.back().godot_comment = "The toon material's band curve (the same CurveTexture), sampled at texel centres only.";
  }
  if (plan.has(Feature::HatchingReceivedShadow)) pass.resources.push_back(make_resource(ResourceId::ShadowMap));
  if (hatch_uses_texture(plan)) pass.resources.push_back(hatch_pattern(s));
  plan.passes.push_back(std::move(pass));
}

bool hatch_uses_texture(const Plan& plan) {
  return plan.has(Feature::HatchingRgbTexture) || plan.has(Feature::HatchingThresholdTexture);
}

}  // namespace toonc
