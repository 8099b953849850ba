#include "render/edges_pass.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "render/preset_input.h"
#include "render/screen_pass.h"
#include "render/vulkan_util.h"
#include "validate/glslang_compiler.h"

namespace toonc::render {
namespace {

// The renderer-owned prepass: view-space normal encoded as Godot's normal_roughness buffer
// (n * 0.5 + 0.5) in rgb and the fragment's depth in alpha. The depth test keeps the nearest
// fragment, so alpha holds exactly the value the D32 depth attachment holds.
const char* kPrepassVertex = R"(#version 450
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 0) out vec3 view_normal;
layout(std140, set = 0, binding = 0) uniform Frame {
	mat4 model_view;
	mat4 projection;
	mat4 normal_matrix;
};
void main() {
	view_normal = mat3(normal_matrix) * normal;
	gl_Position = projection * model_view * vec4(position, 1.0);
}
)";

const char* kPrepassFragment = R"(#version 450
layout(location = 0) in vec3 view_normal;
layout(location = 0) out vec4 out_normal_depth;
void main() {
	vec3 n = normalize(gl_FrontFacing ? view_normal : -view_normal);
	out_normal_depth = vec4(n * 0.5 + 0.5, gl_FragCoord.z);
}
)";

ShaderModuleInput compile_prepass(const char* source, ShaderStage stage, const char* name) {
  CompileOutput out = compile_to_spirv(source, SourceLanguage::Glsl, stage, "main", name);
  if (!out.ok) throw std::runtime_error(std::string("the G-buffer prepass shader does not compile: ") + name);
  return {out.spirv, reflect_spirv(out.spirv)};
}

}  // namespace

bool fill_screen_frame(const Scene& scene, const ResourceBinding& block, uint8_t* data, RenderError* error) {
  for (const BlockMember& m : block.members) {
    bool ok = true;
    if (m.name == "projection" || m.name == "model_view" || m.name == "normal_matrix") {
      auto f = mat_floats(m.name == "projection" ? scene.projection() : Mat4::identity());
      ok = write_member(data, block.size, block, m.name, f.data(), 64, 0, error);
    } else if (m.name == "viewport") {
      float v[4] = {float(scene.width), float(scene.height), 1.0f / scene.width, 1.0f / scene.height};
      ok = write_member(data, block.size, block, m.name, v, 16, 0, error);
    } else if (m.name != "light_position" && m.name != "light_color" && m.name != "light_count" &&
               m.name != "light_spot" && m.name != "light_spot_params") {
      *error = {RenderErrorKind::BadInput, "the Frame block member `" + m.name + "` is not in docs/shader-interface.md"};
      return false;
    }
    if (!ok) return false;
  }
  return true;
}

bool fill_edges_material(const std::vector<BlockValue>& values, const ResourceBinding& block, uint8_t* data,
                         RenderError* error) {
  for (const BlockMember& m : block.members) {
    const BlockValue* v = nullptr;
    for (const auto& candidate : values)
      if (candidate.member == m.name) v = &candidate;
    if (!v) {
      *error = {RenderErrorKind::BadInput, "material block `" + block.name + "` member `" + m.name + "` has no value"};
      return false;
    }
    if (!write_member(data, block.size, block, m.name, v->values.data(), uint32_t(v->values.size() * 4), 0, error))
      return false;
  }
  return true;
}

const ShaderModuleInput& gbuffer_prepass_vertex() {
  static const ShaderModuleInput m = compile_prepass(kPrepassVertex, ShaderStage::Vertex, "gbuffer_prepass.vert");
  return m;
}

const ShaderModuleInput& gbuffer_prepass_fragment() {
  static const ShaderModuleInput m = compile_prepass(kPrepassFragment, ShaderStage::Fragment, "gbuffer_prepass.frag");
  return m;
}

Scene gbuffer_prepass_scene(const Scene& scene) {
  Scene prepass = scene;
  prepass.background = {0.5, 0.5, 1.0};  // the sky faces the camera: normal (0, 0, 1)
  return prepass;
}

RenderInput gbuffer_prepass_input() {
  RenderInput prepass;
  PassInput& surface = prepass.passes.emplace_back();
  surface.vertex = gbuffer_prepass_vertex();
  surface.fragment = gbuffer_prepass_fragment();
  surface.material_block = "none";
  return prepass;
}

bool render_gbuffer(Renderer& renderer, const Scene& scene, const RenderInput& passes, GBuffer* g,
                    RenderError* error) {
  RenderOptions color_options;
  color_options.float_target = true;
  RenderOutput color;
  if (!renderer.render(scene, passes, color_options, &color, error)) return false;

  const Scene prepass_scene = gbuffer_prepass_scene(scene);
  const RenderInput prepass = gbuffer_prepass_input();
  RenderOptions prepass_options;
  prepass_options.float_target = true;
  prepass_options.clear_alpha = scene.camera.reversed_z ? 0.0f : 1.0f;  // the far plane's depth
  RenderOutput normal_depth;
  if (!renderer.render(prepass_scene, prepass, prepass_options, &normal_depth, error)) return false;

  const size_t pixels = size_t(scene.width) * scene.height;
  g->width = scene.width;
  g->height = scene.height;
  g->color = color.linear;
  g->normal.assign(pixels * 4, 1.0f);
  g->depth.assign(pixels, 0.0f);
  for (size_t i = 0; i < pixels; ++i) {
    for (int c = 0; c < 3; ++c)  // 8 bits per channel, as Godot's RGBA8 normal_roughness buffer
      g->normal[i * 4 + c] = std::round(std::clamp(normal_depth.linear[i * 4 + c], 0.0f, 1.0f) * 255.0f) / 255.0f;
    g->depth[i] = normal_depth.linear[i * 4 + 3];
  }
  return true;
}

bool render_edges(Renderer& renderer, const Scene& scene, const GBuffer& g, const EdgesPassInput& input,
                  EdgesOutput* out, RenderError* error) {
  ScreenPass pass;
  pass.width = g.width;
  pass.height = g.height;
  pass.vertex = input.vertex;
  pass.fragment = input.fragment;
  pass.textures["scene_color"] = {ScreenTextureFormat::Rgba32Float, &g.color};
  pass.textures["scene_normal"] = {ScreenTextureFormat::Rgba8Unorm, &g.normal};
  pass.textures["scene_depth"] = {ScreenTextureFormat::Depth32Float, &g.depth};
  pass.fill_block = [&](const ResourceBinding& block, uint8_t* data, RenderError* e) {
    if (block.name == "Frame") return fill_screen_frame(scene, block, data, e);
    if (block.name == "EdgesMaterial") return fill_edges_material(input.material, block, data, e);
    *e = {RenderErrorKind::BadInput, "unknown uniform block `" + block.name + "` in the edge pass"};
    return false;
  };
  double ms = 0;
  if (!run_screen_pass(renderer, pass, &out->first_pass, &ms, error)) return false;
  out->gpu_ms = ms;
  out->final_rgba = out->first_pass;
  if (!input.dilate.spirv.empty()) {
    pass.fragment = input.dilate;
    pass.textures["edge_mask"] = {ScreenTextureFormat::Rgba32Float, &out->first_pass};
    if (!run_screen_pass(renderer, pass, &out->final_rgba, &ms, error)) return false;
    out->gpu_ms += ms;
  }
  out->image = opaque_srgb_image(g.width, g.height, out->final_rgba);
  return true;
}

bool make_edges_input(const BuildResult& build, Target target, EdgesPassInput* input, std::string* error) {
  const PassPlan* plan = build.plan.pass(PassKind::Edges);
  if (!plan) {
    *error = "the preset has no edge pass (`edges` is off or absent)";
    return false;
  }
  const char* fragment_stage = target == Target::Hlsl ? "pixel" : "fragment";
  const StageResult *vs = nullptr, *fs = nullptr, *dilate = nullptr;
  for (const auto& f : build.files) {
    if (f.language != target || f.pass != PassKind::Edges) continue;
    for (const auto& s : f.stages) {
      bool is_dilate = s.entry == "edges_dilate_ps" || f.path == "glsl/edges_dilate.frag";
      if (s.stage == "vertex") vs = &s;
      else if (s.stage == fragment_stage) (is_dilate ? dilate : fs) = &s;
    }
  }
  if (!vs || !fs || !vs->valid || !fs->valid || (dilate && !dilate->valid)) {
    *error = std::string("the ") + target_name(target) + " edge pass did not compile to valid SPIR-V";
    return false;
  }
  if (build.plan.has(Feature::EdgesDilate) != (dilate != nullptr)) {
    *error = "the plan and the emitted files disagree about the dilation pass";
    return false;
  }
  input->vertex = {vs->spirv, vs->reflection};
  input->fragment = {fs->spirv, fs->reflection};
  input->dilate = dilate ? ShaderModuleInput{dilate->spirv, dilate->reflection} : ShaderModuleInput{};
  input->material = build.plan.baked ? std::vector<BlockValue>{} : material_values(*plan);
  return true;
}

}  // namespace toonc::render
