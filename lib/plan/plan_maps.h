// The texture maps' part of the plan (docs/preset.md#maps, docs/shading-model.md#maps): which map
// features a style needs, their uniforms and their textures, each with the preset's sampler state.
// A map or control that is absent, or whose parameters make it a no-op, has no feature here, so it
// leaves no sampler, no uniform and no code. Called from make_plan.
#pragma once

#include "plan/plan.h"

namespace toonc {

// The style with no-op maps and controls switched off, each with a note (strength 0, a mask on
// a term that is off, a control map no control reads).
MapsStyle specialize_maps(const StyleModel& style, std::vector<std::string>& notes);

// Adds the map features, the toon pass's map uniforms and textures and, for an alpha cutout, the
// outline pass's (it cuts the same pixels). Run after the passes exist.
void plan_maps(const StyleModel& style, Plan& plan);

// The texture a map resource stands for in the style (BaseMap -> style.maps.base, ...).
const TextureMap& style_map(const StyleModel& style, ResourceId id);

// The shader expression feature flags: "maps.base" -> the map's prefix "base".
const char* map_prefix(ResourceId id);

}  // namespace toonc
