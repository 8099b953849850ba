#include "emit/godot/godot_writer.h"

#include "emit/edges_emit.h"
#include "emit/godot/godot_uid.h"
#include "emit/shader_context.h"
#include "emit/uniform_blocks.h"
#include "plan/plan_hatch.h"

namespace toonc {
namespace {

std::string render_skeleton(const std::string& name, TemplateContext ctx, const PassPlan& pass, bool baked) {
  ctx.values["uniforms"] = godot_uniforms(pass, baked);
  std::string path = "templates/godot/" + name;
  return render_template(embedded_file(path), ctx, path);
}

std::string godot_color(const std::vector<double>& v) {
  return "Color(" + format_float(v[0]) + ", " + format_float(v[1]) + ", " + format_float(v[2]) + ", 1)";
}

std::string shader_parameters(const PassPlan& pass, bool baked) {
  if (baked) return "";  // the values are constants in the shader
  std::string out;
  for (const auto& u : pass.uniforms) {
    out += "shader_parameter/" + u.name + " = " +
           (u.type == UniformType::Color ? godot_color(u.value) : format_float(u.value[0])) + "\n";
  }
  return out;
}

// Godot's Curve `_data`: per point its position, left and right tangent, and tangent modes
// (1 = linear). The tangents are the slopes of the neighbouring segments, so Godot's cubic
// evaluates exactly the piecewise-linear curve that toonc bakes for GLSL and HLSL.
std::string curve_data(const std::vector<CurvePoint>& pts) {
  std::string out = "_data = [";
  for (size_t i = 0; i < pts.size(); ++i) {
    auto slope = [&](size_t a, size_t b) { return (pts[b].y - pts[a].y) / (pts[b].x - pts[a].x); };
    double left = i > 0 ? slope(i - 1, i) : 0.0;
    double right = i + 1 < pts.size() ? slope(i, i + 1) : 0.0;
    if (i) out += ", ";
    out += "Vector2(" + format_float(pts[i].x) + ", " + format_float(pts[i].y) + "), " + format_float(left) + ", " +
           format_float(right) + ", 1, 1";
  }
  return out + "]\npoint_count = " + std::to_string(pts.size()) + "\n";
}

// The hatch pass's ShaderMaterial: its uniforms, the shared band curve and the pattern texture;
// it chains on to the outline when there is one (toon -> hatch -> outline).
std::string hatch_material(const PassPlan& hatch, const Plan& plan, bool outline) {
  std::string out = "[sub_resource type=\"ShaderMaterial\" id=\"ShaderMaterial_hatch\"]\nrender_priority = 0\n";
  if (outline) out += "next_pass = SubResource(\"ShaderMaterial_outline\")\n";
  out += "shader = ExtResource(\"3_hatch\")\n" + shader_parameters(hatch, plan.baked);
  if (hatch.band_curve_texture) out += "shader_parameter/band_curve = SubResource(\"CurveTexture_band\")\n";
  if (hatch.hatch_texture) out += "shader_parameter/hatch_pattern = ExtResource(\"4_hatch_pattern\")\n";
  return out + "\n";
}

std::string material_tres(const StyleModel& style, const Plan& plan) {
  const PassPlan* toon = plan.pass(PassKind::Toon);
  const PassPlan* outline = plan.pass(PassKind::Outline);
  const PassPlan* hatch = plan.pass(PassKind::Hatch);
  bool curve = toon->band_curve_texture || (hatch && hatch->band_curve_texture);
  bool pattern = (hatch && hatch->hatch_texture) || toon->hatch_texture;  // toon: hatching folded in
  int load_steps = 1 + 1 + (outline ? 2 : 0) + (curve ? 2 : 0) + (hatch ? 2 : 0) + (pattern ? 1 : 0);
  std::string out = "[gd_resource type=\"ShaderMaterial\" load_steps=" + std::to_string(load_steps) + " format=3]\n\n";
  out += "[ext_resource type=\"Shader\" path=\"toon.gdshader\" id=\"1_toon\"]\n";
  if (outline) out += "[ext_resource type=\"Shader\" path=\"outline.gdshader\" id=\"2_outline\"]\n";
  if (hatch) out += "[ext_resource type=\"Shader\" path=\"hatch.gdshader\" id=\"3_hatch\"]\n";
  // The pattern lives beside the other textures; a path relative to this file (Godot 4 resolves it).
  if (pattern) out += "[ext_resource type=\"Texture2D\" path=\"../" + std::string(kHatchTexturePath) + "\" id=\"4_hatch_pattern\"]\n";
  out += "\n";
  if (curve) {
    out += "[sub_resource type=\"Curve\" id=\"Curve_band\"]\n" + curve_data(style.diffuse.curve) + "\n";
    out += "[sub_resource type=\"CurveTexture\" id=\"CurveTexture_band\"]\nwidth = " +
           std::to_string(style.diffuse.lut_size) + "\ncurve = SubResource(\"Curve_band\")\n\n";
  }
  if (outline) {
    out += "[sub_resource type=\"ShaderMaterial\" id=\"ShaderMaterial_outline\"]\nrender_priority = 0\n"
           "shader = ExtResource(\"2_outline\")\n" + shader_parameters(*outline, plan.baked) + "\n";
  }
  if (hatch) out += hatch_material(*hatch, plan, outline != nullptr);
  out += "[resource]\nrender_priority = 0\n";
  if (hatch) out += "next_pass = SubResource(\"ShaderMaterial_hatch\")\n";
  else if (outline) out += "next_pass = SubResource(\"ShaderMaterial_outline\")\n";
  out += "shader = ExtResource(\"1_toon\")\n" + shader_parameters(*toon, plan.baked);
  if (toon->band_curve_texture) out += "shader_parameter/band_curve = SubResource(\"CurveTexture_band\")\n";
  if (toon->hatch_texture) out += "shader_parameter/hatch_pattern = ExtResource(\"4_hatch_pattern\")\n";
  return out;
}

}  // namespace

std::vector<EmittedFile> write_godot(const StyleModel& style, const Plan& plan) {
  TemplateContext ctx = make_shader_context(plan, Target::Godot);
  add_shading_library(ctx, Target::Godot);

  std::vector<EmittedFile> files;
  for (const auto& pass : plan.passes) {
    EmittedFile f;
    f.language = Target::Godot;
    f.pass = pass.kind;
    f.path = std::string("godot/") + pass_name(pass.kind) + ".gdshader";
    if (pass.kind == PassKind::Edges) set_edges_values(ctx, plan, Target::Godot, false);
    f.text = render_skeleton(std::string(pass_name(pass.kind)) + ".gdshader", ctx, pass, plan.baked);
    f.godot_shader_type = "spatial";
    files.push_back(std::move(f));
  }
  EmittedFile tres;
  tres.language = Target::Godot;
  tres.kind = "material";
  tres.path = "godot/toon_material.tres";
  tres.text = material_tres(style, plan);
  files.push_back(std::move(tres));
  for (auto& f : godot_edges_resources(plan)) files.push_back(std::move(f));  // edges_material.tres, edges_quad.tscn
  add_godot_uids(style.name, files);  // godot_uid.h: uid= headers and ext_resources, .gdshader.uid sidecars
  return files;
}

}  // namespace toonc
