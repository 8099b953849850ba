// Features: what a plan switches on. Each is one row of the table in features.cpp, with the name
// the manifest lists and the template flag the skeletons test (`{{#diffuse_step}}`). Only the
// plan sets them (plan.cpp, plan_hatch.cpp, plan_edges.cpp); emitters read them and decide
// nothing. A derived feature combines others ("some step is feathered") so that no emitter has
// to; it is not listed in the manifest. Adding a feature: one enumerator, one table row, set it
// in the plan, test its flag in the templates.
#pragma once

#include <bitset>
#include <string>
#include <string_view>
#include <vector>

namespace toonc {

enum class Feature {
  DiffuseStep,
  DiffuseBands,
  DiffuseCurve,
  DiffuseCurveLog2Remap,
  DiffuseGraded,
  DiffuseFeather,
  Specular,
  SpecularFeather,
  Rim,
  RimGraded,
  RimFeather,
  ShadowsFold,
  ShadowsAfter,
  LightsAccumulate,
  LightsClamp,
  Outline,
  OutlinePixels,
  OutlineModel,
  OutlineFade,
  OutlineSmoothed,
  Ambient,
  LightsPoint,
  LightsSpot,
  LightsSingle,
  Hatching,
  HatchingLayered,
  HatchingFolded,
  HatchingScreen,
  HatchingTriplanar,
  HatchingRgbTexture,
  HatchingThresholdTexture,
  HatchingProceduralLines,
  HatchingProceduralCrossHatch,
  HatchingProceduralDots,
  HatchingBanded,
  HatchingContinuous,
  HatchingRotation,
  HatchingSoft,
  HatchingReceivedShadow,
  Edges,
  EdgesRoberts,
  EdgesCombineSum,
  EdgesColor,
  EdgesColorLightness,
  EdgesColorAverage,
  EdgesColorBt601,
  EdgesColorBt709,
  EdgesNormal,
  EdgesNormalPerChannel,
  EdgesDepth,
  EdgesDepthScaled,
  EdgesGrazingMask,
  EdgesDilate,
  // The texture maps and controls (lib/plan/plan_maps.cpp).
  MapsBase,
  MapsShade,
  MapsNormal,
  MapsControl,
  MapsEmission,
  MapsBaseUv,
  MapsShadeUv,
  MapsNormalUv,
  MapsControlUv,
  MapsEmissionUv,
  MapsUv,
  MapsSurface,
  MapsLighting,
  MapsVertexColor,
  MapsAlphaCutout,
  ControlsShadingShift,
  ControlsSpecularMask,
  ControlsRimMask,
  // Derived from the ones above by the plan (derive_combined_features), for the templates only.
  AnyFeather,
  AnyHardStep,
  ReceivedShadows,
  ToonShadowMap,
  HatchingProcedural,
  HatchingThresholds,
  HatchTexture,
  HatchBandCurve,
  EdgesNormalBuffer,
  kCount
};

struct FeatureInfo {
  Feature feature;
  std::string_view name;  // "diffuse.curve": the manifest's name; a derived one's is its flag
  bool derived;           // combined by the plan from others; not in the manifest
  std::string_view doc;   // a derived one: what it means
};

const std::vector<FeatureInfo>& all_features();  // in enum order
// The row named `name`; a name that is no row is a programming error (std::logic_error), so a
// misspelt feature fails the first test that reaches it instead of switching nothing.
Feature feature_named(std::string_view name);
const FeatureInfo& feature_info(Feature feature);
// The template flag: the name with '.' as '_' ("diffuse_curve").
std::string feature_flag(Feature feature);

class FeatureSet {
 public:
  void insert(Feature f) { bits_.set(static_cast<size_t>(f)); }
  bool has(Feature f) const { return bits_.test(static_cast<size_t>(f)); }
  // By name, for names composed at run time ("maps." + a map's prefix): must be a row.
  void insert(std::string_view name) { insert(feature_named(name)); }
  bool has(std::string_view name) const { return has(feature_named(name)); }
  // The names of the features that are on and not derived, sorted: the manifest's list.
  std::vector<std::string> listed_names() const;

 private:
  std::bitset<static_cast<size_t>(Feature::kCount)> bits_;
};

}  // namespace toonc
