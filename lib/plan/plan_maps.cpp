#include "plan/plan_maps.h"

#include "plan/field_uniforms.h"

namespace toonc {

const char* map_prefix(ResourceId id) {
  switch (id) {
    case ResourceId::BaseMap: return "base";
    case ResourceId::ShadeMap: return "shade";
    case ResourceId::NormalMap: return "normal";
    case ResourceId::ControlMap: return "control";
    case ResourceId::EmissionMap: return "emission";
    default: return "";
  }
}

const TextureMap& style_map(const StyleModel& style, ResourceId id) {
  switch (id) {
    case ResourceId::ShadeMap: return style.maps.shade;
    case ResourceId::NormalMap: return style.maps.normal;
    case ResourceId::ControlMap: return style.maps.control;
    case ResourceId::EmissionMap: return style.maps.emission;
    default: return style.maps.base;
  }
}

MapsStyle specialize_maps(const StyleModel& style, std::vector<std::string>& notes) {
  MapsStyle m = style.maps;
  if (m.normal.present && m.normal_strength == 0) {
    m.normal.present = false;
    notes.push_back("maps: normal strength is 0, so the normal map is left out");
  }
  if (m.emission.present && m.emission_strength == 0) {
    m.emission.present = false;
    notes.push_back("maps: emission strength is 0, so the emission map is left out");
  }
  if (m.shading_shift != ControlSource::None && m.shading_shift_strength == 0) {
    m.shading_shift = ControlSource::None;
    notes.push_back("maps: shading_shift_strength is 0, so the shading shift is left out");
  }
  if (m.specular_mask != ControlSource::None && !style.specular.enabled) {
    m.specular_mask = ControlSource::None;
    notes.push_back("maps: the specular mask has no highlight to mask (specular is off), so it is left out");
  }
  if (m.rim_mask != ControlSource::None && !style.rim.enabled) {
    m.rim_mask = ControlSource::None;
    notes.push_back("maps: the rim mask has no rim to mask (rim is off), so it is left out");
  }
  if (m.control.present && !reads_map(m.shading_shift) && !reads_map(m.specular_mask) && !reads_map(m.rim_mask)) {
    m.control.present = false;
    notes.push_back("maps: no control reads the control map, so it is not bound");
  }
  return m;
}

namespace {

// The map's texture with the preset's sampler state.
ResourceSpec map_resource(ResourceId id, const TextureMap& map) {
  ResourceSpec r = make_resource(id);
  bool nearest = map.filter == MapFilter::Nearest;
  r.filter = map.mipmaps ? (nearest ? TextureFilter::NearestMipmaps : TextureFilter::LinearMipmaps)
                         : (nearest ? TextureFilter::Nearest : TextureFilter::Linear);
  r.address = map.repeat ? TextureAddress::Repeat : TextureAddress::ClampToEdge;
  return r;
}

// Its uv transform's four uniforms, when it is not the identity.
void add_uv_uniforms(ResourceId id, const TextureMap& map, Plan& plan, std::vector<UniformSpec>& u) {
  if (!map.has_uv_transform()) return;
  std::string path = std::string("/maps/") + map_prefix(id);
  plan.features.insert("maps." + std::string(map_prefix(id)) + ".uv");
  u.push_back(field_uniform(path + "/scale_u", map.scale_u));
  u.push_back(field_uniform(path + "/scale_v", map.scale_v));
  u.push_back(field_uniform(path + "/offset_u", map.offset_u));
  u.push_back(field_uniform(path + "/offset_v", map.offset_v));
}

void add_control(ControlSource source, const char* feature, Plan& plan) {
  if (source == ControlSource::None) return;
  plan.features.insert(feature);
  if (reads_vertex_color(source)) plan.features.insert("maps.vertex_color");
}

PassPlan* find_pass(Plan& plan, PassKind kind) {
  for (PassPlan& p : plan.passes)
    if (p.kind == kind) return &p;
  return nullptr;
}

}  // namespace

void plan_maps(const StyleModel& style, Plan& plan) {
  const MapsStyle& m = style.maps;  // already specialized (specialize_maps)
  PassPlan* toon = find_pass(plan, PassKind::Toon);
  if (!toon) return;
  std::vector<UniformSpec> u;
  for (ResourceId id : kMapResources) {
    const TextureMap& map = style_map(style, id);
    if (!map.present) continue;
    plan.features.insert("maps." + std::string(map_prefix(id)));
    plan.features.insert("maps.uv");
    toon->resources.push_back(map_resource(id, map));
    add_uv_uniforms(id, map, plan, u);
  }
  if (plan.has("maps.normal")) u.push_back(field_uniform("/maps/normal/strength", m.normal_strength));
  if (plan.has("maps.emission")) u.push_back(field_uniform("/maps/emission/strength", m.emission_strength));
  add_control(m.shading_shift, "controls.shading_shift", plan);
  add_control(m.specular_mask, "controls.specular_mask", plan);
  add_control(m.rim_mask, "controls.rim_mask", plan);
  if (plan.has("controls.shading_shift")) u.push_back(field_uniform("/maps/control/shading_shift_strength", m.shading_shift_strength));
  bool controls = plan.has("controls.shading_shift") || plan.has("controls.specular_mask") || plan.has("controls.rim_mask");
  if (plan.has("maps.shade") || controls) plan.features.insert("maps.lighting");
  if (plan.has("maps.lighting") || plan.has("maps.base") || plan.has("maps.emission")) plan.features.insert("maps.surface");
  if (m.alpha == AlphaMode::Cutout && plan.has("maps.base")) {
    plan.features.insert("maps.alpha.cutout");
    UniformSpec cutoff = field_uniform("/maps/alpha/threshold", m.alpha_threshold);
    u.push_back(cutoff);
    // The outline and the layered hatch pass cut the same pixels: they read the base map's
    // alpha through the same uv.
    for (PassKind kind : {PassKind::Outline, PassKind::Hatch})
      if (PassPlan* pass = find_pass(plan, kind)) {
        std::vector<UniformSpec> o = pass->uniforms;
        o.push_back(cutoff);
        add_uv_uniforms(ResourceId::BaseMap, m.base, plan, o);
        pass->uniforms = order_for_block(std::move(o));
        pass->resources.push_back(map_resource(ResourceId::BaseMap, m.base));
      }
  }
  for (UniformSpec& spec : u) toon->uniforms.push_back(std::move(spec));
  toon->uniforms = order_for_block(std::move(toon->uniforms));
}

}  // namespace toonc
