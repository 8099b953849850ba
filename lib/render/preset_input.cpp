#include "render/preset_input.h"

#include "plan/plan_maps.h"
#include "texture/hatch_texture.h"

namespace toonc::render {

std::vector<BlockValue> material_values(const PassPlan& pass) {
  std::vector<BlockValue> values;
  for (const UniformSpec& u : pass.uniforms) {
    BlockValue v;
    v.member = u.name;
    for (double d : u.shader_value()) v.values.push_back(static_cast<float>(d));
    values.push_back(std::move(v));
  }
  return values;
}

namespace {

// Appends the pass of `kind` to `input` when the plan has one.
bool add_pass(const BuildResult& build, Target target, PassKind kind, PassRole role, RenderInput* input,
              std::string* error) {
  const PassPlan* plan = build.plan.pass(kind);
  if (!plan) return true;
  const char* fragment_stage = target == Target::Hlsl ? "pixel" : "fragment";
  const StageResult* vs = build.find_stage(target, kind, "vertex");
  const StageResult* fs = build.find_stage(target, kind, fragment_stage);
  std::string where = std::string(target_name(target)) + " " + pass_name(kind) + " pass";
  if (!vs || !fs) {
    *error = "the " + where + " has no vertex and " + fragment_stage + " stage (was the target built?)";
    return false;
  }
  if (vs->spirv.empty() || fs->spirv.empty() || !vs->valid || !fs->valid) {
    *error = "the " + where + " did not compile to valid SPIR-V";
    return false;
  }
  PassInput* pass = &input->passes.emplace_back();
  pass->role = role;
  pass->vertex = {vs->spirv, vs->reflection};
  pass->fragment = {fs->spirv, fs->reflection};
  pass->material_block = plan->material_block;
  // Baked shaders hold the values as constants: there is no material block to fill.
  if (!build.plan.baked) pass->material = material_values(*plan);
  pass->plan_known = true;
  pass->band_curve_texture = plan->uses(ResourceId::BandCurve);
  pass->shadow_map = plan->uses(ResourceId::ShadowMap);
  pass->hatch_texture = plan->uses(ResourceId::HatchPattern);
  pass->resources = plan->resources;
  pass->reads_vertex_colors = kind == PassKind::Toon && build.plan.has("maps.vertex_color");
  return true;
}

// The texture maps the passes bind, decoded from the bytes the preset reader checked, with the
// sampler state of the first pass that binds each (every pass binds a map the same way).
bool add_map_textures(const BuildResult& build, RenderInput* input, std::string* error) {
  for (ResourceId id : kMapResources) {
    const ResourceSpec* spec = nullptr;
    for (const PassPlan& pass : build.plan.passes)
      if (!spec) spec = pass.resource(id);
    if (!spec) continue;
    TextureInput t;
    t.id = id;
    t.srgb = spec->srgb;
    t.filter = spec->filter;
    t.address = spec->address;
    std::string why;
    if (!decode_png(style_map(build.style, id).png, &t.image, &why)) {
      *error = "the " + spec->name + " texture does not decode: " + why;
      return false;
    }
    input->maps.push_back(std::move(t));
  }
  return true;
}

}  // namespace

bool make_render_input(const BuildResult& build, Target target, RenderInput* input, std::string* error) {
  if (target == Target::Godot) {
    *error = "the renderer draws GLSL or HLSL, not Godot shaders";
    return false;
  }
  *input = {};
  // Drawn in this order: the toon surface, the hatch layer over it, the outline hull last.
  if (!add_pass(build, target, PassKind::Toon, PassRole::Surface, input, error) ||
      !add_pass(build, target, PassKind::Hatch, PassRole::Overlay, input, error) ||
      !add_pass(build, target, PassKind::Outline, PassRole::Hull, input, error))
    return false;
  if (!input->find(PassRole::Surface)) {
    *error = "the preset's plan has no toon pass";
    return false;
  }
  // The hatch pass samples the pattern, or the toon pass when hatching is folded into it.
  bool samples_pattern = false;
  for (const PassInput& p : input->passes) samples_pattern = samples_pattern || p.hatch_texture;
  if (samples_pattern && !hatch_texture_image(build.style.hatching, &input->hatch_pattern, error)) return false;
  input->band_lut = build.plan.band_lut;
  return add_map_textures(build, input, error);
}

}  // namespace toonc::render
