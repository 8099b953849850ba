#include "godot_render/godot_edges.h"

#include <algorithm>
#include <cmath>

#include "render/preset_input.h"
#include "render/renderer.h"
#include "render/supersample.h"
#include "style/supersampling.h"

namespace toonc::godot_render {

namespace {

// The probes: full-screen quads set up like edges_quad.tscn, that show what the edge quad reads.
// Their shaders serve the web export (Compatibility) only: there Godot turns ALBEDO into the
// output byte as linear_to_srgb(srgb_to_linear(ALBEDO)), its cubic decode then its encode
// 1.055 x^(1/2.4) - 0.055 (no linear segment), so a texel's byte does not come out as it is.
// probe_output_albedo() hands over the value that makes that the byte asked for: the encode's
// inverse, then the cubic's inverse by Newton's method (the cubic is within 2% of it).
constexpr const char* kProbeShaderHead = R"(shader_type spatial;
render_mode unshaded, fog_disabled, depth_draw_never;

vec3 probe_output_albedo(vec3 srgb) {
	vec3 linear = pow((srgb + 0.055) / 1.055, vec3(2.4));
	vec3 e = srgb;
	for (int i = 0; i < 4; i++) {
		vec3 decoded = e * (e * (e * 0.305306011 + 0.682171111) + 0.012522878);
		vec3 slope = e * (e * 0.915918033 + 1.364342222) + 0.012522878;
		e = max(e - (decoded - linear) / slope, vec3(0.0));
	}
	return e;
}

void vertex() {
	POSITION = vec4(VERTEX.xy, 1.0, 1.0);
}
)";

constexpr const char* kScreenProbe = R"(
uniform sampler2D screen_texture : hint_screen_texture, filter_nearest, repeat_disable;

void fragment() {
	ALBEDO = probe_output_albedo(texelFetch(screen_texture, ivec2(FRAGCOORD.xy), 0).rgb);
}
)";

// The depth texture's [0, 1] value as 24 bits in R, G, B (the copy is a depth24 buffer).
constexpr const char* kDepthProbe = R"(
uniform sampler2D depth_texture : hint_depth_texture, filter_nearest, repeat_disable;

void fragment() {
	float depth = texelFetch(depth_texture, ivec2(FRAGCOORD.xy), 0).r;
	uint bits = uint(round(clamp(depth, 0.0, 1.0) * 16777215.0));
	vec3 bytes = vec3(float(bits >> 16u), float((bits >> 8u) & 255u), float(bits & 255u));
	ALBEDO = probe_output_albedo(bytes / 255.0);
}
)";

constexpr const char* kScreenProbeScene = "res://toonc/probes/screen.tscn";
constexpr const char* kDepthProbeScene = "res://toonc/probes/depth.tscn";

std::string probe_scene(const std::string& shader_path) {
  return "[gd_scene load_steps=4 format=3]\n\n"
         "[ext_resource type=\"Shader\" path=\"" + shader_path + "\" id=\"1_probe\"]\n\n"
         "[sub_resource type=\"ShaderMaterial\" id=\"ShaderMaterial_probe\"]\nshader = ExtResource(\"1_probe\")\n\n"
         "[sub_resource type=\"QuadMesh\" id=\"QuadMesh_probe\"]\nflip_faces = true\nsize = Vector2(2, 2)\n\n"
         "[node name=\"Probe\" type=\"MeshInstance3D\"]\ncast_shadow = 0\nextra_cull_margin = 16384.0\n"
         "mesh = SubResource(\"QuadMesh_probe\")\nsurface_material_override/0 = SubResource(\"ShaderMaterial_probe\")\n";
}

void add_probes(ProjectOptions* project) {
  for (const auto& [path, text] : project->replacements)
    if (path == "toonc/probes/screen.tscn") return;
  project->replacements.push_back({"toonc/probes/screen.gdshader", std::string(kProbeShaderHead) + kScreenProbe});
  project->replacements.push_back({"toonc/probes/screen.tscn", probe_scene("res://toonc/probes/screen.gdshader")});
  project->replacements.push_back({"toonc/probes/depth.gdshader", std::string(kProbeShaderHead) + kDepthProbe});
  project->replacements.push_back({"toonc/probes/depth.tscn", probe_scene("res://toonc/probes/depth.gdshader")});
}

// A byte of Godot's frame back to linear: the inverse of Compatibility's encode 1.055 x^(1/2.4)
// - 0.055 (no linear segment), as the emitted shaders' toon_frame_color() decodes it.
double frame_byte_to_linear(uint8_t v) { return std::pow((v / 255.0 + 0.055) / 1.055, 2.4); }

// Its inverse: linear light to a byte of Godot's frame.
uint8_t linear_to_frame_byte(double linear) {
  const double encoded = 1.055 * std::pow(std::max(linear, 0.0), 1 / 2.4) - 0.055;
  return uint8_t(std::lround(std::clamp(encoded, 0.0, 1.0) * 255));
}

// Godot's depth copy at one pixel, as the view distance: Godot 4.3+ renders Compatibility with
// a reversed-Z OpenGL projection (its depth correction negates NDC z: near 1, far -1; the depth
// buffer is cleared to 0 and tested GL_GEQUAL), so NDC z = 2 d - 1 and, solving the projection,
// distance = 2 f n / ((f - n) z + f + n).
double godot_view_distance(const uint8_t* rgb, double near_z, double far_z) {
  const double d = ((uint32_t(rgb[0]) << 16) | (uint32_t(rgb[1]) << 8) | rgb[2]) / 16777215.0;
  const double ndc = 2 * d - 1;
  return 2 * far_z * near_z / ((far_z - near_z) * ndc + far_z + near_z);
}

}  // namespace

std::vector<GodotRenderJob> EdgesOverlay::jobs() const {
  GodotRenderJob plain = job, screen = job, depth = job;
  plain.id += ".plain";
  plain.overlay.clear();
  screen.id += ".screen_probe";
  screen.overlay = kScreenProbeScene;
  depth.id += ".depth_probe";
  depth.overlay = kDepthProbeScene;
  std::vector<GodotRenderJob> all = {job, plain, screen, depth};
  if (supersampling == 1) return all;
  GodotRenderJob resolved = job;
  resolved.id += ".resolved";
  resolved.resolve_shader = "godot/edges_resolve.gdshader";
  resolved.resolve_factor = supersampling;
  all.push_back(resolved);
  if (!has_scaling_3d()) return all;
  GodotRenderJob scaled = job;
  scaled.id += ".scaling_3d";
  scaled.scene.width /= supersampling;
  scaled.scene.height /= supersampling;
  scaled.scaling_3d_scale = supersampling;
  all.push_back(scaled);
  return all;
}

bool edges_overlay_job(const BuildResult& build, const render::Scene& scene, std::deque<BuildResult>* variants,
                       ProjectOptions* project, EdgesOverlay* out, std::string* error) {
  if (!build.plan.pass(PassKind::Edges)) {
    *error = build.style.name + " has no edge pass";
    return false;
  }
  add_probes(project);
  out->job.id = build.style.name + "." + scene.name + ".edges";
  out->job.build = &build;
  out->job.scene = scene;
  out->job.overlay = "godot/edges_quad.tscn";
  out->compared = &build;
  out->variant = build.style.edges.normal.enabled || build.style.edges.grazing_mask;
  if (!out->variant) return true;
  StyleModel variant = build.style;
  variant.edges.normal.enabled = false;
  variant.edges.grazing_mask = false;
  if (!variant.edges.any_source()) {
    *error = build.style.name + ": its edge lines read only the normal buffer, which needs Forward+";
    return false;
  }
  BuildOptions options;
  options.targets = {Target::Glsl, Target::Hlsl, Target::Godot};
  options.plan.scene = build.plan.scene;
  variants->push_back(compile_style(variant, build.style.name + " (Compatibility variant)", options));
  const BuildResult& v = variants->back();
  if (!v.shaders_ok) {
    *error = build.style.name + ": the Compatibility variant of its edge shaders did not validate";
    return false;
  }
  for (const auto& f : v.files) {
    if (f.language == Target::Godot && f.kind == "shader" && f.pass == PassKind::Edges)
      project->replacements.push_back({pack_path(build, f.path), f.text});
  }
  out->compared = &v;
  return true;
}

bool supersampled_edges_overlay_job(const BuildResult& build, const render::Scene& scene, int factor,
                                    std::deque<BuildResult>* variants, ProjectOptions* project, EdgesOverlay* out,
                                    std::string* error) {
  if (factor < 2 || render::supersampling_factor(factor * factor) != factor ||
      scene.width * factor > render::kMaxSupersampledSide || scene.height * factor > render::kMaxSupersampledSide) {
    *error = "cannot supersample " + scene.name + " " + std::to_string(factor) + " times";
    return false;
  }
  StyleModel scaled = build.style;
  scale_for_supersampling(&scaled, factor);
  // Its own name: the pack holds its files beside the preset's, under their own uids.
  scaled.name = build.style.name + "_aa" + std::to_string(factor);
  BuildOptions options;
  options.targets = {Target::Glsl, Target::Hlsl, Target::Godot};
  options.plan.scene = build.plan.scene;
  variants->push_back(compile_style(scaled, scaled.name, options));
  const BuildResult& v = variants->back();
  if (!v.shaders_ok) {
    *error = scaled.name + ": its shaders did not validate";
    return false;
  }
  if (!edges_overlay_job(v, render::supersampled_scene(scene, factor), variants, project, out, error)) return false;
  out->supersampling = factor;
  return true;
}

render::GBuffer gbuffer_from_godot(const render::Scene& scene, const ImageRGBA8& screen, const ImageRGBA8& depth,
                                   const render::GBuffer& normals) {
  render::GBuffer g = normals;
  const render::Mat4 projection = scene.projection();
  const size_t pixels = size_t(g.width) * g.height;
  for (size_t i = 0; i < pixels; ++i) {
    for (int c = 0; c < 3; ++c) g.color[i * 4 + c] = float(frame_byte_to_linear(screen.pixels[i * 4 + c]));
    g.color[i * 4 + 3] = 1.0f;
    const double distance = godot_view_distance(&depth.pixels[i * 4], scene.camera.near_z, scene.camera.far_z);
    g.depth[i] = float(render::transform_point(projection, {0, 0, -distance}).z);
  }
  return g;
}

namespace {

// The lavapipe lines (the last pass's mask, times the opacity) over Godot's frame without the
// quad, mixed in linear light as the lavapipe edge pass mixes them; untouched where no line is.
ImageRGBA8 lines_over(const ImageRGBA8& frame, const std::vector<float>& final_rgba, const EdgeStyle& style) {
  ImageRGBA8 out = frame;
  const Color line = to_linear(style.line_color);
  const double line_rgb[3] = {line.r, line.g, line.b};
  for (size_t i = 0; i < size_t(frame.width) * frame.height; ++i) {
    const double a = final_rgba[i * 4 + 3] * style.opacity;
    if (a <= 0) continue;
    for (int c = 0; c < 3; ++c) {
      const double under = frame_byte_to_linear(frame.pixels[i * 4 + c]);
      out.pixels[i * 4 + c] = render::linear_to_srgb8(float(under + (line_rgb[c] - under) * a));
    }
  }
  return out;
}

// The view distance of a lavapipe G-buffer depth (NDC z of scene.projection(): clip w = -z).
double lavapipe_view_distance(const render::Mat4& projection, double ndc) {
  return projection.at(2, 3) / (ndc + projection.at(2, 2));
}

size_t depth_differs(const render::Scene& scene, const render::GBuffer& a, const render::GBuffer& b) {
  const render::Mat4 projection = scene.projection();
  size_t n = 0;
  for (size_t i = 0; i < a.depth.size(); ++i) {
    const double da = lavapipe_view_distance(projection, a.depth[i]);
    const double db = lavapipe_view_distance(projection, b.depth[i]);
    if (std::abs(da - db) > 1e-3 * std::min(da, db)) ++n;
  }
  return n;
}

size_t masks_differ(const std::vector<float>& a_rgba, const std::vector<float>& b_rgba) {
  size_t n = 0;
  for (size_t i = 3; i < a_rgba.size(); i += 4)
    if (std::abs(a_rgba[i] - b_rgba[i]) > 1e-4) ++n;
  return n;
}

// A supersampled Godot frame box-filtered to its picture's pixels (render/supersample.h): in
// linear light, decoded and encoded again as Godot's frame is; or, `in_linear_light` false, on
// the encoded bytes themselves (what a filter that ignores the encoding makes).
ImageRGBA8 resolve_godot_frame(const ImageRGBA8& frame, int factor, bool in_linear_light) {
  std::vector<double> values(frame.pixels.size());
  for (size_t i = 0; i < values.size(); ++i)
    values[i] = in_linear_light && i % 4 != 3 ? frame_byte_to_linear(frame.pixels[i]) : frame.pixels[i] / 255.0;
  const std::vector<double> mean = render::box_resolve(values, frame.width, frame.height, 4, factor);
  ImageRGBA8 out;
  out.width = frame.width / factor;
  out.height = frame.height / factor;
  out.pixels.resize(mean.size());
  for (size_t i = 0; i < mean.size(); ++i)
    out.pixels[i] = in_linear_light && i % 4 != 3 ? linear_to_frame_byte(mean[i])
                                                   : uint8_t(std::lround(std::clamp(mean[i], 0.0, 1.0) * 255));
  return out;
}

// The supersampled overlay's pictures resolved to the picture's pixels and compared again;
// Godot's own resolves against Godot's supersampled frame resolved on the CPU.
void compare_resolved(const EdgesOverlay& overlay, const GodotFrame* frames, EdgesParity* out) {
  const int factor = overlay.supersampling;
  out->factor = factor;
  out->godot_resolved = resolve_godot_frame(frames[0].image, factor, true);
  out->expected_resolved = resolve_godot_frame(out->expected, factor, true);
  out->resolved = compare::compare_images(out->godot_resolved, out->expected_resolved, {});
  out->coverage = compare::resolve_supersampled(out->lavapipe, overlay.compared->style.edges, {}, factor).coverage;
  out->resolved_in_godot = frames[EdgesOverlay::kResolvedJob].image;
  out->in_godot = compare::compare_images(out->resolved_in_godot, out->godot_resolved, {});
  out->has_scaling_3d = overlay.has_scaling_3d();
  if (!out->has_scaling_3d) return;
  const ImageRGBA8& scaled = frames[EdgesOverlay::kScaling3dJob].image;
  out->scaling_3d = compare::compare_images(scaled, out->godot_resolved, {});
  out->scaling_3d_max_vs_linear = out->scaling_3d.max_abs;
  out->scaling_3d_max_vs_encoded =
      compare::compare_images(scaled, resolve_godot_frame(frames[0].image, factor, false), {}).max_abs;
}

}  // namespace

bool compare_edges_with_lavapipe(render::Renderer& renderer, const EdgesOverlay& overlay, const GodotFrame* frames,
                                 EdgesParity* out, std::string* error) {
  const size_t frame_count = overlay.jobs().size();
  for (size_t k = 0; k < frame_count; ++k) {
    if (!frames[k].rendered || frames[k].has_errors()) {
      *error = frames[k].id + ": Godot drew no frame, or with errors";
      return false;
    }
  }
  const GodotFrame &lines = frames[0], &plain = frames[1], &screen = frames[2], &depth = frames[3];
  const render::Scene& scene = overlay.job.scene;
  render::RenderInput passes;
  if (!render::make_render_input(*overlay.compared, Target::Glsl, &passes, error)) return false;
  render::GBuffer lavapipe;
  render::RenderError rerr;
  if (!render::render_gbuffer(renderer, scene, passes, &lavapipe, &rerr)) {
    *error = rerr.message;
    return false;
  }
  out->lavapipe.gbuffer = gbuffer_from_godot(scene, screen.image, depth.image, lavapipe);
  if (!compare::check_edges_on(renderer, *overlay.compared, Target::Glsl, scene, &out->lavapipe, &rerr)) {
    *error = rerr.message;
    return false;
  }
  compare::EdgesCheck own;  // lavapipe's edge pass on its own G-buffer, for the measurement
  own.gbuffer = lavapipe;
  if (!compare::check_edges_on(renderer, *overlay.compared, Target::Glsl, scene, &own, &rerr)) {
    *error = rerr.message;
    return false;
  }
  out->depth_differs = depth_differs(scene, own.gbuffer, out->lavapipe.gbuffer);
  out->mask_differs = masks_differ(own.gpu.final_rgba, out->lavapipe.gpu.final_rgba);
  out->expected = lines_over(plain.image, out->lavapipe.gpu.final_rgba, overlay.compared->style.edges);
  out->report = compare::compare_images(lines.image, out->expected, {});
  out->screen = compare::compare_images(screen.image, plain.image, {});
  if (overlay.supersampling > 1) compare_resolved(overlay, frames, out);
  return true;
}

}  // namespace toonc::godot_render
