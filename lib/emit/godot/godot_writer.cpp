#include "emit/godot/godot_writer.h"

#include <algorithm>
#include <cstdint>
#include <regex>
#include <tuple>

#include "emit/edges_emit.h"
#include "emit/godot/godot_uid.h"
#include "emit/shader_context.h"
#include "emit/uniform_blocks.h"
#include "plan/plan_edges.h"
#include "style/preset_fields.h"
#include "validate/glslang_compiler.h"
#include "validate/godot_lint.h"
#include "validate/godot_scene_check.h"

namespace toonc {
namespace {

// Godot's engine runs the light loop in light() and applies received shadows (ATTENUATION).
const TargetTraits kTraits{Target::Godot, "gdshader", shading::Language::Glsl, true};

// The shading library reads the pass's color uniforms by name; in a Godot toon shader they go
// through toon_linear_color() (templates/godot/toon.gdshader says why: the Compatibility
// renderer hands source_color uniforms over sRGB-encoded). Baked constants are left as they are.
std::string linear_color_reads(const std::string& code, const PassPlan& pass) {
  std::vector<std::regex> names;
  std::vector<std::string> replacements;
  for (const auto& u : pass.uniforms) {
    if (u.type != UniformType::Color) continue;
    names.emplace_back("\\b" + u.name + "\\b");
    replacements.push_back("toon_linear_color(" + u.name + ")");
  }
  std::string out;
  size_t start = 0;
  while (start < code.size()) {
    size_t end = code.find('\n', start);
    if (end == std::string::npos) end = code.size();
    std::string line = code.substr(start, end - start);
    size_t comment = line.find("//");  // comments keep the plain names
    std::string body = line.substr(0, comment);
    for (size_t i = 0; i < names.size(); ++i) body = std::regex_replace(body, names[i], replacements[i]);
    out += body + (comment == std::string::npos ? "" : line.substr(comment));
    if (end < code.size()) out += '\n';
    start = end + 1;
  }
  return out;
}

std::string godot_color(const std::vector<double>& v) {
  return "Color(" + format_float(v[0]) + ", " + format_float(v[1]) + ", " + format_float(v[2]) + ", 1)";
}

std::string sampler_hints(const ResourceSpec& r) {
  const char* filter = "filter_linear";
  switch (r.filter) {
    case TextureFilter::Linear: filter = "filter_linear"; break;
    case TextureFilter::LinearMipmaps: filter = "filter_linear_mipmap"; break;
    case TextureFilter::Nearest: filter = "filter_nearest"; break;
    case TextureFilter::NearestMipmaps: filter = "filter_nearest_mipmap"; break;
  }
  return std::string(filter) + (r.address == TextureAddress::Repeat ? ", repeat_enable" : ", repeat_disable");
}

// The engine's own buffers that stand for the edge pass's host textures (Godot names and hints).
struct EngineTexture {
  ResourceId id;
  const char* name;
  const char* hint;
  const char* comment;
};
constexpr EngineTexture kEngineTextures[] = {
    {ResourceId::SceneColor, "screen_texture", "hint_screen_texture",
     "The frame as the scene left it, read texel by texel: nearest, and no wrap at the border."},
    {ResourceId::SceneNormal, "normal_roughness_texture", "hint_normal_roughness_texture",
     "View-space normals (Forward+ only)."},
    {ResourceId::SceneDepth, "depth_texture", "hint_depth_texture",
     "Raw depth: NDC z (reversed Z) in Forward+ and Mobile; [0, 1] for NDC [-1, 1] in Compatibility."},
};

// The textures the material supplies (generated or the preset's): sampler2D uniforms with hints.
// Host textures are the engine's: its shadows (ATTENUATION) and its screen buffers (edge_textures).
std::string texture_declarations(const PassPlan& pass) {
  std::string out;
  for (const auto& r : pass.resources)
    if (!r.is_block() && r.source != ResourceSource::Host)
      out += "// " + r.godot_comment + "\n" + "uniform sampler2D " + r.name + " : " +
             (r.godot_hint.empty() ? "" : r.godot_hint + ", ") + sampler_hints(r) + ";\n\n";
  return without_last_newline(out);
}

std::string edge_textures(const PassPlan& pass) {
  std::string out;
  for (const auto& t : kEngineTextures)
    if (const ResourceSpec* r = pass.resource(t.id))
      out += "// " + std::string(t.comment) + "\nuniform sampler2D " + t.name + " : " + t.hint + ", " +
             sampler_hints(*r) + ";\n";
  return without_last_newline(out);
}

// Where a uniform sits in the preset: its field table row and, for band rows, the band. Godot's
// inspector lists the uniforms in this order (the GLSL/HLSL blocks keep their packing order).
struct PresetPlace {
  size_t row = 0, band = 0, band_row = 0;
  bool operator<(const PresetPlace& o) const {
    return std::tie(row, band, band_row) < std::tie(o.row, o.band, o.band_row);
  }
};

PresetPlace preset_place(const UniformSpec& u) {
  const FieldDef* f = u.preset_field.empty() ? nullptr : find_preset_field(u.preset_field);
  if (!f) return {SIZE_MAX, 0, 0};  // set by the host: after the preset's own
  size_t star = f->path.find('*');
  if (star == std::string_view::npos) return {field_order(*f), 0, 0};
  const FieldDef& array = preset_field(f->path.substr(0, star - 1));
  size_t band = std::stoul(u.preset_field.substr(star));
  return {field_order(array), band, field_order(*f)};
}

// The inspector group: the preset section the field lives in; the top-level colors are "surface".
std::string inspector_group(const UniformSpec& u) {
  // A uniform the host sets (no preset field) joins its feature's section: "edges".
  if (u.preset_field.empty()) return u.feature.substr(0, u.feature.find('.'));
  std::string_view path = u.preset_field;
  size_t second = path.find('/', 1);
  return second == std::string_view::npos ? "surface" : std::string(path.substr(1, second - 1));
}

std::vector<const UniformSpec*> in_preset_order(const PassPlan& pass) {
  std::vector<const UniformSpec*> out;
  for (const auto& u : pass.uniforms) out.push_back(&u);
  std::stable_sort(out.begin(), out.end(),
                   [](const UniformSpec* a, const UniformSpec* b) { return preset_place(*a) < preset_place(*b); });
  return out;
}

std::string godot_uniform(const UniformSpec& u) {
  // `/** ... */` right above a uniform is its tooltip in Godot's inspector (Godot 4.4+).
  std::string out = "/** " + u.comment + " */\n";
  if (u.type == UniformType::Color)
    return out + "uniform vec3 " + u.name + " : source_color = " + format_vec3(u.value) + ";\n";
  double step = u.whole ? 1 : (u.max - u.min) > 10 ? 0.01 : 0.001;
  return out + "uniform float " + u.name + " : hint_range(" + format_float(u.min) + ", " + format_float(u.max) +
         ", " + format_float(step) + ") = " + format_float(u.value[0]) + ";\n";
}

// In the preset's order (the field table's), one `group_uniforms` heading per preset section, so
// the inspector reads like the preset (surface colors, diffuse, specular, rim, ...).
std::string godot_uniforms(const PassPlan& pass, bool baked) {
  if (baked) return baked_constants(pass, glsl_block_syntax());
  std::string out, group;
  for (const UniformSpec* u : in_preset_order(pass)) {
    std::string g = inspector_group(*u);
    if (g != group) out += (group.empty() ? "" : "\n") + std::string("group_uniforms ") + g + ";\n";
    group = g;
    out += godot_uniform(*u);
  }
  if (!group.empty()) out += "group_uniforms;";
  return out;
}

std::string shader_parameters(const PassPlan& pass, bool baked) {
  if (baked) return "";  // the values are constants in the shader
  std::string out;
  for (const auto& u : pass.uniforms)
    out += "shader_parameter/" + u.name + " = " +
           (u.type == UniformType::Color ? godot_color(u.value) : format_float(u.value[0])) + "\n";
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

// The band curve travels as an editable Curve + CurveTexture inside the material, not as a file.
constexpr const char* kCurveTextureId = "CurveTexture_band";

// One material's external resources: its shaders and the texture files it references, numbered
// by their slot among all the material could reference, so an id means the same in every preset.
struct ExtResource {
  std::string type, path, id;
};

std::string ext_id(int slot, const std::string& name) { return std::to_string(slot) + "_" + name; }

bool material_file_texture(const ResourceSpec& r) {
  return !r.is_block() && r.source != ResourceSource::Host && r.id != ResourceId::BandCurve;
}

std::string texture_parameters(const PassPlan& pass, const std::vector<ExtResource>& ext) {
  std::string out;
  for (const auto& r : pass.resources) {
    if (r.id == ResourceId::BandCurve) out += "shader_parameter/" + r.name + " = SubResource(\"" + kCurveTextureId + "\")\n";
    if (!material_file_texture(r)) continue;
    for (const auto& e : ext)
      if (e.path == "../" + r.file) out += "shader_parameter/" + r.name + " = ExtResource(\"" + e.id + "\")\n";
  }
  return out;
}

std::string material_id(PassKind kind) { return std::string("ShaderMaterial_") + pass_name(kind); }

// toon_material.tres: the toon pass's material with the other geometry passes chained as
// next_pass (toon -> hatch -> outline, the plan's order).
std::string material_tres(const StyleModel& style, const Plan& plan) {
  std::vector<const PassPlan*> chain;
  for (const auto& p : plan.passes)
    if (p.kind != PassKind::Edges) chain.push_back(&p);
  std::vector<ExtResource> ext;
  for (PassKind kind : {PassKind::Toon, PassKind::Outline, PassKind::Hatch})
    if (plan.pass(kind))
      ext.push_back({"Shader", std::string(pass_name(kind)) + ".gdshader", ext_id(static_cast<int>(kind) + 1, pass_name(kind))});
  int slot = static_cast<int>(PassKind::Hatch) + 2;  // textures after the three geometry shaders
  for (ResourceId id : {ResourceId::HatchPattern, ResourceId::BaseMap, ResourceId::ShadeMap, ResourceId::NormalMap,
                        ResourceId::ControlMap, ResourceId::EmissionMap}) {
    for (const PassPlan* p : chain)
      if (const ResourceSpec* r = p->resource(id); r && material_file_texture(*r)) {
        // A path relative to this file (Godot 4 resolves it): textures/ sits beside godot/.
        ext.push_back({"Texture2D", "../" + r->file, ext_id(slot, r->name)});
        break;
      }
    ++slot;
  }
  bool curve = false;
  for (const PassPlan* p : chain) curve = curve || p->uses(ResourceId::BandCurve);
  auto shader_id = [&](PassKind kind) {
    for (const auto& e : ext)
      if (e.path == std::string(pass_name(kind)) + ".gdshader") return e.id;
    return std::string();
  };
  auto body = [&](size_t i) {
    std::string out = "render_priority = 0\n";
    if (i + 1 < chain.size()) out += "next_pass = SubResource(\"" + material_id(chain[i + 1]->kind) + "\")\n";
    out += "shader = ExtResource(\"" + shader_id(chain[i]->kind) + "\")\n" + shader_parameters(*chain[i], plan.baked);
    return out + texture_parameters(*chain[i], ext);
  };

  int sub_resources = (curve ? 2 : 0) + static_cast<int>(chain.size()) - 1;
  std::string out = "[gd_resource type=\"ShaderMaterial\" load_steps=" +
                    std::to_string(1 + ext.size() + sub_resources) + " format=3]\n\n";
  for (const auto& e : ext)
    out += "[ext_resource type=\"" + e.type + "\" path=\"" + e.path + "\" id=\"" + e.id + "\"]\n";
  out += "\n";
  if (curve) {
    out += "[sub_resource type=\"Curve\" id=\"Curve_band\"]\n" + curve_data(style.diffuse.curve) + "\n";
    out += "[sub_resource type=\"CurveTexture\" id=\"" + std::string(kCurveTextureId) + "\"]\nwidth = " +
           std::to_string(style.diffuse.lut_size) + "\ncurve = SubResource(\"Curve_band\")\n\n";
  }
  for (size_t i = chain.size(); i-- > 1;)  // the last of the chain first: each one names the next
    out += "[sub_resource type=\"ShaderMaterial\" id=\"" + material_id(chain[i]->kind) + "\"]\n" + body(i) + "\n";
  return out + "[resource]\n" + body(0);
}

// The color functions a pass prints (templates/godot/color_space.gdshader): toon_linear_color
// for every pass; toon_emission_color (the inverse of Godot's cubic decode) for the toon pass,
// which writes EMISSION through it, and the edge pass, which writes its line color as ALBEDO
// (decoded by the same cubic); toon_frame_color for the passes that read the frame back (the
// hatch pass under Compatibility, the edge pass); `resolve`: instead of a pass's, the view's
// curves of edges_resolve.gdshader. The transfer curves themselves (sRGB both ways,
// Compatibility's power decode) are printed where a function printed calls them.
std::string render_color_space(const TemplateContext& ctx, bool pass_colors, bool emission, bool frame, bool resolve) {
  TemplateContext color_space = ctx;
  color_space.set_flag("color_space_pass", pass_colors);
  color_space.set_flag("color_space_emission", emission);
  color_space.set_flag("color_space_frame", frame);
  color_space.set_flag("color_space_resolve", resolve);
  color_space.set_flag("color_space_srgb_encode", emission || resolve);
  color_space.set_flag("color_space_power_decode", frame || resolve);
  return render_target_piece(kTraits, "color_space", color_space);
}

std::string color_space_for(PassKind pass, const TemplateContext& ctx) {
  return render_color_space(ctx, true, pass == PassKind::Toon || pass == PassKind::Edges,
                            pass == PassKind::Hatch || pass == PassKind::Edges, false);
}

// godot/edges_material.tres, godot/edges_quad.tscn and godot/edges_resolve.gdshader (the
// canvas shader that resolves a supersampled view: anti-aliased lines), for the edge pass.
std::vector<EmittedFile> edges_resources(const PassPlan& pass, bool baked, const TemplateContext& ctx) {
  EmittedFile tres;
  tres.language = Target::Godot;
  tres.kind = "material";
  tres.pass = PassKind::Edges;
  tres.path = "godot/edges_material.tres";
  std::string shader = ext_id(1, pass_name(PassKind::Edges));
  tres.text = "[gd_resource type=\"ShaderMaterial\" load_steps=2 format=3]\n\n"
              "[ext_resource type=\"Shader\" path=\"edges.gdshader\" id=\"" + shader + "\"]\n\n"
              "[resource]\nrender_priority = 0\nshader = ExtResource(\"" + shader + "\")\n" +
              shader_parameters(pass, baked);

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

  EmittedFile resolve;
  resolve.language = Target::Godot;
  resolve.kind = "resolve";  // a shader of its own: no pass plan's uniforms, not a spatial pass
  resolve.pass = PassKind::Edges;
  resolve.path = "godot/edges_resolve.gdshader";
  resolve.godot_shader_type = "canvas_item";
  const std::string name = "templates/godot/edges_resolve.gdshader";
  TemplateContext resolve_ctx = ctx;
  resolve_ctx.values["color_space"] = render_color_space(ctx, false, false, false, true);
  resolve.text = render_template(embedded_file(name), resolve_ctx, name);
  return {tres, tscn, resolve};
}


class GodotBackend final : public Backend {
 public:
  Target target() const override { return Target::Godot; }

  std::vector<Refusal> refusals(const Plan& plan) const override {
    if (!edges_reads_normal(plan) || plan.scene.godot_renderer == GodotRenderer::ForwardPlus) return {};
    return {{plan.has(Feature::EdgesNormal) ? "/edges/sources/normal" : "/edges/grazing_mask",
             std::string("edges: Godot's normal buffer (hint_normal_roughness_texture) exists only in the "
                         "Forward+ renderer, but the scene's godot_renderer is \"") +
                 godot_renderer_name(plan.scene.godot_renderer) + "\"; use the color and depth sources there"}};
  }

  std::vector<EmittedFile> generate(const StyleModel& style, const Plan& plan) const override {
    TemplateContext ctx = make_shader_context(plan, kTraits);
    // light() runs once per light: it cannot accumulate before banding (the plan notes this).
    ctx.set_flag("lights_accumulate", false);
    // Lines wider than a pixel are widened in the one edge pass (a next pass cannot read a mask).
    ctx.set_flag("edges_one_pass_dilate", plan.has(Feature::EdgesDilate));
    shading::Library helpers = add_shading_library(ctx, kTraits, plan);

    std::vector<EmittedFile> files;
    for (const auto& pass : plan.passes) {
      std::string textures = texture_declarations(pass);
      ctx.set_flag("texture_declarations", !textures.empty());
      ctx.values["texture_declarations"] = textures;
      ctx.values["uniforms"] = godot_uniforms(pass, plan.baked);
      set_pass_maps(ctx, plan, pass, kTraits, helpers);
      if (pass.kind == PassKind::Edges) {
        set_edges_values(ctx, plan, kTraits, ctx);
        ctx.values["edge_textures"] = edge_textures(pass);
        ctx.values["edge_fetches"] = render_target_piece(kTraits, "edge_fetches", ctx);
      }
      EmittedFile f;
      f.language = Target::Godot;
      f.pass = pass.kind;
      std::string name = std::string(pass_name(pass.kind)) + ".gdshader";
      f.path = "godot/" + name;
      TemplateContext pass_ctx = ctx;
      pass_ctx.values["color_space"] = color_space_for(pass.kind, ctx);
      if (pass.kind == PassKind::Toon && !plan.baked)
        pass_ctx.values["lighting"] = linear_color_reads(ctx.values["lighting"], pass);
      f.text = render_template(embedded_file("templates/godot/" + name), pass_ctx, "templates/godot/" + name);
      f.godot_shader_type = "spatial";
      files.push_back(std::move(f));
    }
    EmittedFile tres;
    tres.language = Target::Godot;
    tres.kind = "material";
    tres.path = "godot/toon_material.tres";
    tres.text = material_tres(style, plan);
    files.push_back(std::move(tres));
    if (const PassPlan* edges = plan.pass(PassKind::Edges))
      for (auto& f : edges_resources(*edges, plan.baked, ctx)) files.push_back(std::move(f));
    add_godot_uids(style.name, files);  // godot_uid.h: uid= headers and ext_resources, .gdshader.uid sidecars
    return files;
  }

  std::vector<std::string> validate(EmittedFile& file, const ValidationContext& ctx) const override {
    std::string display = ctx.display_root + file.path;
    auto messages = file.kind == "material" ? check_godot_material(file, ctx.files, ctx.binaries, display)
                    : file.kind == "scene"  ? check_godot_scene(file, ctx.files, display)
                    : file.kind == "uid"    ? check_godot_uid_file(file, display)  // emit/godot/godot_uid.h
                                            : lint_godot_shader(file.text, display);
    file.valid = messages.empty();
    return messages;
  }

  // The shader lint compiles the library's functions as GLSL (validate/godot_lint.h).
  void prepare_validation() const override { prepare_compiler(SourceLanguage::Glsl); }

  // Godot holds the band curve as a CurveTexture inside toon_material.tres.
  bool reads_texture_file(const ResourceSpec& texture) const override { return texture.id != ResourceId::BandCurve; }
};

}  // namespace

const Backend& godot_backend() {
  static const GodotBackend backend;
  return backend;
}

}  // namespace toonc
