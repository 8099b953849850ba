#include "emit/edges_emit.h"

#include "emit/hlsl/subset_to_hlsl.h"
#include "emit/shader_context.h"
#include "emit/uniform_blocks.h"
#include "plan/plan_edges.h"

namespace toonc {
namespace {

const char* kEdgeFeatures[] = {"edges", "edges.roberts", "edges.combine_sum", "edges.color", "edges.color.lightness",
                               "edges.color.average", "edges.color.bt601", "edges.color.bt709", "edges.normal",
                               "edges.normal.per_channel", "edges.depth", "edges.depth_scaled",
                               "edges.grazing_mask", "edges.dilate"};

std::string source_list(const Plan& plan) {
  std::vector<std::string> names;
  if (plan.has("edges.color")) names.push_back("color");
  if (plan.has("edges.normal")) names.push_back("normals");
  if (plan.has("edges.depth")) names.push_back("depth");
  std::string out;
  for (size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return out;
}

int thickness(const Plan& plan) {
  const PassPlan* pass = plan.pass(PassKind::Edges);
  for (const auto& u : pass->uniforms)
    if (u.name == "edge_thickness_px") return static_cast<int>(u.value[0]);
  return 1;
}

std::string glsl_textures(const Plan& plan, bool dilate_pass) {
  std::string out = "// The frame the scene passes left, read texel by texel (texelFetch; no sampler, no filtering).\n";
  out += "layout(set = 0, binding = 2) uniform texture2D scene_color;   // linear RGB, HDR allowed\n";
  if (!dilate_pass && edges_reads_normal(plan))
    out += "layout(set = 0, binding = 3) uniform texture2D scene_normal;  // view-space normal * 0.5 + 0.5\n";
  if (!dilate_pass && edges_reads_depth(plan))
    out += "layout(set = 0, binding = 4) uniform texture2D scene_depth;   // the depth buffer: NDC z, [0, 1]\n";
  out.pop_back();
  return out;
}

std::string glsl_fetches(const Plan& plan, bool dilate_pass) {
  std::string out = "vec3 edge_fetch_color(ivec2 q) {\n\treturn texelFetch(scene_color, q, 0).rgb;\n}\n";
  if (!dilate_pass && edges_reads_normal(plan))
    out += "\n// Decoded as Godot documents its normal_roughness buffer: xyz * 2 - 1, renormalized.\n"
           "vec3 edge_fetch_normal(ivec2 q) {\n\treturn normalize(texelFetch(scene_normal, q, 0).xyz * 2.0 - 1.0);\n}\n";
  if (!dilate_pass && edges_reads_depth(plan))
    out += "\nfloat edge_fetch_ndc_depth(ivec2 q) {\n\treturn texelFetch(scene_depth, q, 0).r;\n}\n";
  out.pop_back();
  return out;
}

std::string hlsl_textures(const Plan& plan) {
  std::string out = "// The frame the scene passes left, read texel by texel (Load; no sampler, no filtering).\n";
  out += "[[vk::binding(2, 0)]] Texture2D<float4> scene_color : register(t2);   // linear RGB, HDR allowed\n";
  if (edges_reads_normal(plan))
    out += "[[vk::binding(3, 0)]] Texture2D<float4> scene_normal : register(t3);  // view-space normal * 0.5 + 0.5\n";
  if (edges_reads_depth(plan))
    out += "[[vk::binding(4, 0)]] Texture2D<float4> scene_depth : register(t4);   // the depth buffer: NDC z, [0, 1]\n";
  if (plan.has("edges.dilate"))
    out += "[[vk::binding(5, 0)]] Texture2D<float4> edge_mask : register(t5);     // edges_ps's output (alpha = mask)\n";
  out.pop_back();
  return out;
}

std::string hlsl_fetches(const Plan& plan) {
  std::string out = "float3 edge_fetch_color(int2 q) {\n\treturn scene_color.Load(int3(q, 0)).rgb;\n}\n";
  if (edges_reads_normal(plan))
    out += "\n// Decoded as Godot documents its normal_roughness buffer: xyz * 2 - 1, renormalized.\n"
           "float3 edge_fetch_normal(int2 q) {\n\treturn normalize(scene_normal.Load(int3(q, 0)).xyz * 2.0 - 1.0);\n}\n";
  if (edges_reads_depth(plan))
    out += "\nfloat edge_fetch_ndc_depth(int2 q) {\n\treturn scene_depth.Load(int3(q, 0)).r;\n}\n";
  if (plan.has("edges.dilate"))
    out += "\n// The second pass reads the first pass's mask.\n"
           "float edge_dilate_source(int2 q, int2 size, float2 depth_terms, float4 ray_terms) {\n"
           "\treturn edge_mask.Load(int3(q, 0)).a;\n}\n";
  out.pop_back();
  return out;
}

std::string godot_textures(const Plan& plan) {
  std::string out =
      "// The frame as the scene left it, read texel by texel: nearest, and no wrap at the border.\n"
      "uniform sampler2D screen_texture : hint_screen_texture, filter_nearest, repeat_disable;\n";
  if (edges_reads_normal(plan))
    out += "// View-space normals (Forward+ only).\n"
           "uniform sampler2D normal_roughness_texture : hint_normal_roughness_texture, filter_nearest, repeat_disable;\n";
  if (edges_reads_depth(plan))
    out += "// Raw depth: NDC z (reversed Z) in Forward+ and Mobile; [0, 1] for NDC [-1, 1] in Compatibility.\n"
           "uniform sampler2D depth_texture : hint_depth_texture, filter_nearest, repeat_disable;\n";
  out.pop_back();
  return out;
}

std::string godot_fetches(const Plan& plan) {
  std::string out = "vec3 edge_fetch_color(ivec2 q) {\n\treturn texelFetch(screen_texture, q, 0).rgb;\n}\n";
  if (edges_reads_normal(plan))
    out += "\n// The documented unpacking of the normal_roughness buffer: xyz * 2 - 1, renormalized.\n"
           "vec3 edge_fetch_normal(ivec2 q) {\n\treturn normalize(texelFetch(normal_roughness_texture, q, 0).xyz * 2.0 - "
           "1.0);\n}\n";
  if (edges_reads_depth(plan))
    out += "\nfloat edge_fetch_ndc_depth(ivec2 q) {\n\tfloat depth = texelFetch(depth_texture, q, 0).r;\n"
           "#if CURRENT_RENDERER == RENDERER_COMPATIBILITY\n\treturn depth * 2.0 - 1.0;\n#else\n\treturn depth;\n#endif\n}\n";
  out.pop_back();
  return out;
}

std::string godot_color(const std::vector<double>& v) {
  return "Color(" + format_float(v[0]) + ", " + format_float(v[1]) + ", " + format_float(v[2]) + ", 1)";
}

}  // namespace

void add_edges_flags(TemplateContext& ctx, const Plan& plan, Target target) {
  for (const char* f : kEdgeFeatures) {
    std::string flag = f;
    for (char& c : flag)
      if (c == '.') c = '_';
    ctx.set_flag(flag, plan.has(f));
  }
  ctx.set_flag("edges_detector", true);
  ctx.set_flag("edges_one_pass_dilate", target == Target::Godot && plan.has("edges.dilate"));
  ctx.set_flag("edges_normal_buffer", edges_reads_normal(plan));
}

void set_edges_values(TemplateContext& ctx, const Plan& plan, Target target, bool dilate_pass) {
  ctx.values["edge_sources"] = source_list(plan);
  ctx.values["edge_thickness"] = std::to_string(thickness(plan));
  TemplateContext math = ctx;
  if (target == Target::Glsl) {
    // GLSL splits the work: edges.frag detects (no dilation), edges_dilate.frag only dilates.
    math.set_flag("edges_detector", !dilate_pass);
    math.set_flag("edges_dilate", dilate_pass);
  }
  std::string library = render_common("edge_math.glsl", math);
  switch (target) {
    case Target::Glsl:
      ctx.values["edge_textures"] = glsl_textures(plan, dilate_pass);
      ctx.values["edge_fetches"] = glsl_fetches(plan, dilate_pass);
      ctx.values["edge_math"] = library;
      break;
    case Target::Hlsl:
      ctx.values["edge_textures"] = hlsl_textures(plan);
      ctx.values["edge_fetches"] = hlsl_fetches(plan);
      ctx.values["edge_math"] = subset_to_hlsl(library, "templates/common/edge_math.glsl");
      break;
    case Target::Godot:
      ctx.values["edge_textures"] = godot_textures(plan);
      ctx.values["edge_fetches"] = godot_fetches(plan);
      ctx.values["edge_math"] = library;
      break;
  }
}

std::vector<EmittedFile> glsl_edges_extra_files(TemplateContext ctx, const Plan& plan) {
  if (!plan.has("edges.dilate")) return {};
  set_edges_values(ctx, plan, Target::Glsl, true);
  EmittedFile f;
  f.language = Target::Glsl;
  f.pass = PassKind::Edges;
  f.path = "glsl/edges_dilate.frag";
  const std::string path = "templates/glsl/edges_dilate.frag";
  f.text = render_template(embedded_file(path), ctx, path);
  StageResult s;
  s.stage = "fragment";
  s.entry = "main";
  f.stages.push_back(std::move(s));
  return {f};
}

std::vector<EmittedFile> godot_edges_resources(const Plan& plan) {
  const PassPlan* pass = plan.pass(PassKind::Edges);
  if (!pass) return {};
  EmittedFile tres;
  tres.language = Target::Godot;
  tres.kind = "material";
  tres.pass = PassKind::Edges;
  tres.path = "godot/edges_material.tres";
  tres.text = "[gd_resource type=\"ShaderMaterial\" load_steps=2 format=3]\n\n"
              "[ext_resource type=\"Shader\" path=\"edges.gdshader\" id=\"1_edges\"]\n\n"
              "[resource]\nrender_priority = 0\nshader = ExtResource(\"1_edges\")\n";
  if (!plan.baked)
    for (const auto& u : pass->uniforms)
      tres.text += "shader_parameter/" + u.name + " = " +
                   (u.type == UniformType::Color ? godot_color(u.value) : format_float(u.value[0])) + "\n";

  EmittedFile tscn;
  tscn.language = Target::Godot;
  tscn.kind = "scene";
  tscn.pass = PassKind::Edges;
  tscn.path = "godot/edges_quad.tscn";
  // The advanced post-processing setup of the Godot docs: a 2 x 2 QuadMesh with flipped faces
  // whose vertex shader writes clip space directly; the large cull margin keeps the engine from
  // culling it by its (meaningless) world-space bounds. It casts no shadow.
  tscn.text = "[gd_scene load_steps=3 format=3]\n\n"
              "[ext_resource type=\"Material\" path=\"edges_material.tres\" id=\"1_edges_material\"]\n\n"
              "[sub_resource type=\"QuadMesh\" id=\"QuadMesh_edges\"]\nflip_faces = true\nsize = Vector2(2, 2)\n\n"
              "[node name=\"EdgeLines\" type=\"MeshInstance3D\"]\ncast_shadow = 0\nextra_cull_margin = 16384.0\n"
              "mesh = SubResource(\"QuadMesh_edges\")\nsurface_material_override/0 = ExtResource(\"1_edges_material\")\n";
  return {tres, tscn};
}

}  // namespace toonc
