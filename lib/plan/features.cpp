#include "plan/features.h"

#include <algorithm>
#include <cassert>
#include <stdexcept>

namespace toonc {

const std::vector<FeatureInfo>& all_features() {
  static const std::vector<FeatureInfo> table = {
      {Feature::DiffuseStep, "diffuse.step", false, ""},
      {Feature::DiffuseBands, "diffuse.bands", false, ""},
      {Feature::DiffuseCurve, "diffuse.curve", false, ""},
      {Feature::DiffuseCurveLog2Remap, "diffuse.curve.log2_remap", false, ""},
      {Feature::DiffuseGraded, "diffuse.graded", false, ""},
      {Feature::DiffuseFeather, "diffuse.feather", false, ""},
      {Feature::Specular, "specular", false, ""},
      {Feature::SpecularFeather, "specular.feather", false, ""},
      {Feature::Rim, "rim", false, ""},
      {Feature::RimGraded, "rim.graded", false, ""},
      {Feature::RimFeather, "rim.feather", false, ""},
      {Feature::ShadowsFold, "shadows.fold", false, ""},
      {Feature::ShadowsAfter, "shadows.after", false, ""},
      {Feature::LightsAccumulate, "lights.accumulate", false, ""},
      {Feature::LightsClamp, "lights.clamp", false, ""},
      {Feature::Outline, "outline", false, ""},
      {Feature::OutlinePixels, "outline.pixels", false, ""},
      {Feature::OutlineModel, "outline.model", false, ""},
      {Feature::OutlineFade, "outline.fade", false, ""},
      {Feature::OutlineSmoothed, "outline.smoothed", false, ""},
      {Feature::Ambient, "ambient", false, ""},
      {Feature::LightsPoint, "lights.point", false, ""},
      {Feature::LightsSpot, "lights.spot", false, ""},
      {Feature::LightsSingle, "lights.single", false, ""},
      {Feature::Hatching, "hatching", false, ""},
      {Feature::HatchingLayered, "hatching.layered", false, ""},
      {Feature::HatchingFolded, "hatching.folded", false, ""},
      {Feature::HatchingScreen, "hatching.screen", false, ""},
      {Feature::HatchingTriplanar, "hatching.triplanar", false, ""},
      {Feature::HatchingRgbTexture, "hatching.rgb_texture", false, ""},
      {Feature::HatchingThresholdTexture, "hatching.threshold_texture", false, ""},
      {Feature::HatchingProceduralLines, "hatching.procedural.lines", false, ""},
      {Feature::HatchingProceduralCrossHatch, "hatching.procedural.cross_hatch", false, ""},
      {Feature::HatchingProceduralDots, "hatching.procedural.dots", false, ""},
      {Feature::HatchingBanded, "hatching.banded", false, ""},
      {Feature::HatchingContinuous, "hatching.continuous", false, ""},
      {Feature::HatchingRotation, "hatching.rotation", false, ""},
      {Feature::HatchingSoft, "hatching.soft", false, ""},
      {Feature::HatchingReceivedShadow, "hatching.received_shadow", false, ""},
      {Feature::Edges, "edges", false, ""},
      {Feature::EdgesRoberts, "edges.roberts", false, ""},
      {Feature::EdgesCombineSum, "edges.combine_sum", false, ""},
      {Feature::EdgesColor, "edges.color", false, ""},
      {Feature::EdgesColorLightness, "edges.color.lightness", false, ""},
      {Feature::EdgesColorAverage, "edges.color.average", false, ""},
      {Feature::EdgesColorBt601, "edges.color.bt601", false, ""},
      {Feature::EdgesColorBt709, "edges.color.bt709", false, ""},
      {Feature::EdgesNormal, "edges.normal", false, ""},
      {Feature::EdgesNormalPerChannel, "edges.normal.per_channel", false, ""},
      {Feature::EdgesDepth, "edges.depth", false, ""},
      {Feature::EdgesDepthScaled, "edges.depth_scaled", false, ""},
      {Feature::EdgesGrazingMask, "edges.grazing_mask", false, ""},
      {Feature::EdgesDilate, "edges.dilate", false, ""},
      {Feature::MapsBase, "maps.base", false, ""},
      {Feature::MapsShade, "maps.shade", false, ""},
      {Feature::MapsNormal, "maps.normal", false, ""},
      {Feature::MapsControl, "maps.control", false, ""},
      {Feature::MapsEmission, "maps.emission", false, ""},
      {Feature::MapsBaseUv, "maps.base.uv", false, ""},
      {Feature::MapsShadeUv, "maps.shade.uv", false, ""},
      {Feature::MapsNormalUv, "maps.normal.uv", false, ""},
      {Feature::MapsControlUv, "maps.control.uv", false, ""},
      {Feature::MapsEmissionUv, "maps.emission.uv", false, ""},
      {Feature::MapsUv, "maps.uv", false, ""},
      {Feature::MapsSurface, "maps.surface", false, ""},
      {Feature::MapsLighting, "maps.lighting", false, ""},
      {Feature::MapsVertexColor, "maps.vertex_color", false, ""},
      {Feature::MapsAlphaCutout, "maps.alpha.cutout", false, ""},
      {Feature::ControlsShadingShift, "controls.shading_shift", false, ""},
      {Feature::ControlsSpecularMask, "controls.specular_mask", false, ""},
      {Feature::ControlsRimMask, "controls.rim_mask", false, ""},
      {Feature::AnyFeather, "any_feather", true, "some diffuse, specular or rim step is feathered (the shared feather helper)"},
      {Feature::AnyHardStep, "any_hard_step", true, "some step is hard (the tie-stable hard-step helper): a diffuse step or band, specular or rim without feather, or a banded hatch mask without a curve"},
      {Feature::ReceivedShadows, "shadow", true, "received shadows fold into the bands or attenuate after them"},
      {Feature::ToonShadowMap, "toon_shadow_map", true, "the toon pass samples the shadow map (its own attenuation, or the folded hatch mask)"},
      {Feature::HatchingProcedural, "hatching_procedural", true, "the hatch pattern is computed in the shader (any procedural pattern)"},
      {Feature::HatchingThresholds, "hatching_thresholds", true, "the hatch pattern is a threshold field (procedural or a threshold texture)"},
      {Feature::HatchTexture, "hatch_texture", true, "the hatch pattern is sampled from a texture (RGB or threshold)"},
      {Feature::HatchBandCurve, "hatch_band_curve", true, "a banded hatch mask reads the toon pass's baked band curve"},
      {Feature::EdgesNormalBuffer, "edges_normal_buffer", true, "the edge pass reads the scene normal buffer (normal edges or the grazing mask)"},
  };
  return table;
}

const FeatureInfo& feature_info(Feature feature) {
  const FeatureInfo& info = all_features()[static_cast<size_t>(feature)];
  assert(info.feature == feature && "the table's rows follow the enum's order");
  return info;
}

Feature feature_named(std::string_view name) {
  for (const FeatureInfo& info : all_features())
    if (info.name == name) return info.feature;
  throw std::logic_error("no feature is named `" + std::string(name) + "` (lib/plan/features.cpp)");
}

std::string feature_flag(Feature feature) {
  std::string flag(feature_info(feature).name);
  std::replace(flag.begin(), flag.end(), '.', '_');
  return flag;
}

std::vector<std::string> FeatureSet::listed_names() const {
  std::vector<std::string> names;
  for (const FeatureInfo& info : all_features())
    if (!info.derived && has(info.feature)) names.emplace_back(info.name);
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace toonc
