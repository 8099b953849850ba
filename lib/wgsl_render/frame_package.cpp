#include "wgsl_render/frame_package.h"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>

#include "render/edges_pass.h"
#include "render/frame_blocks.h"
#include "render/mesh.h"
#include "render/preset_input.h"
#include "render/shadow_pass.h"
#include "texture/hatch_texture.h"

namespace toonc::wgsl_render {
namespace {
using nlohmann::ordered_json;
using render::RenderError;
using render::RenderErrorKind;

// Appends bytes to the blob, 4-byte aligned (WebGPU's writeBuffer wants multiples of 4), and
// returns the range as {"offset", "size"}.
struct Blob {
  std::vector<uint8_t>& bytes;
  ordered_json add(const void* data, size_t size) {
    size_t offset = bytes.size();
    bytes.resize(offset + ((size + 3) & ~size_t(3)), 0);
    if (size) std::memcpy(bytes.data() + offset, data, size);
    return {{"offset", offset}, {"size", size}};
  }
};

// The union of both stages' set-0 resources by binding, each with the resource it stands for
// (as the renderer's collect_bindings + bound_resource: the larger block where the stages differ).
struct PassBinding {
  ResourceBinding resource;
  ResourceSpec spec;
};
bool pass_bindings(const render::PassInput& pass, std::map<uint32_t, PassBinding>* out, RenderError* error) {
  for (const Reflection* r : {&pass.vertex.reflection, &pass.fragment.reflection})
    for (const ResourceBinding& res : r->resources) {
      auto it = out->find(res.binding);
      if (it == out->end() || it->second.resource.members.size() < res.members.size())
        (*out)[res.binding].resource = res;
    }
  for (auto& [binding, b] : *out)
    if (!render::bound_resource(pass, b.resource, &b.spec, error)) return false;
  return true;
}

ordered_json sampler_json(bool nearest, bool repeat, int levels) {
  return {{"filter", nearest ? "nearest" : "linear"},
          {"mipmap", levels > 1 ? "linear" : "nearest"},  // one level: no mip filtering to match
          {"address", repeat ? "repeat" : "clamp-to-edge"},
          {"max_lod", std::max(levels - 1, 0)}};
}

// A texture with its mip chain (box-filtered on the CPU when the filter has mipmaps, as the
// renderer's upload does) and its sampler, under `key` in the package.
void add_sampled(const std::string& key, const ImageRGBA8& image, bool srgb, TextureFilter filter,
                 TextureAddress address, Blob& blob, ordered_json& textures, ordered_json& samplers) {
  bool mipmaps = filter == TextureFilter::LinearMipmaps || filter == TextureFilter::NearestMipmaps;
  std::vector<ImageRGBA8> chain = mipmaps ? box_mip_chain(image) : std::vector<ImageRGBA8>{image};
  ordered_json levels = ordered_json::array();
  for (const ImageRGBA8& level : chain) levels.push_back(blob.add(level.pixels.data(), level.pixels.size()));
  textures[key] = {{"format", srgb ? "rgba8unorm-srgb" : "rgba8unorm"},
                   {"width", image.width},
                   {"height", image.height},
                   {"bytes_per_texel", 4},
                   {"levels", levels}};
  bool nearest = filter == TextureFilter::Nearest || filter == TextureFilter::NearestMipmaps;
  samplers[key] = sampler_json(nearest, address == TextureAddress::Repeat, int(chain.size()));
}

const std::string& module_of(const WgslModules& m, PassKind kind) {
  return kind == PassKind::Toon ? m.toon : kind == PassKind::Hatch ? m.hatch : m.outline;
}

// The WGSL of the G-buffer prepass (render/edges_pass.cpp draws the same in GLSL): view-space
// normal * 0.5 + 0.5 into an rgba8unorm target (the 8 bits of Godot's normal_roughness buffer,
// which the Vulkan renderer rounds to on the CPU) and depth into a depth32float texture the edge
// shaders read. Its Frame struct has the GLSL prepass's std140 layout, so its bytes serve both.
const char* kPrepassCode = R"(struct Frame {
	model_view: mat4x4f,
	projection: mat4x4f,
	normal_matrix: mat4x4f,
};
@group(0) @binding(0) var<uniform> frame: Frame;
struct Varyings {
	@builtin(position) clip_position: vec4f,
	@location(0) view_normal: vec3f,
};
@vertex fn gbuffer_prepass_vs(@location(0) position: vec3f, @location(1) normal: vec3f) -> Varyings {
	var v: Varyings;
	let n = frame.normal_matrix;
	v.view_normal = mat3x3f(n[0].xyz, n[1].xyz, n[2].xyz) * normal;
	let clip = frame.projection * frame.model_view * vec4f(position, 1.0);
	v.clip_position = vec4f(clip.x, -clip.y, clip.z, clip.w);  // Vulkan's y down -> WebGPU's y up
	return v;
}
@fragment fn gbuffer_prepass_fs(v: Varyings, @builtin(front_facing) front: bool) -> @location(0) vec4f {
	let n = normalize(select(-v.view_normal, v.view_normal, front));
	return vec4f(n * 0.5 + 0.5, 1.0);
}
)";

// What one package is assembled from: the blob, the shared textures and samplers (each once,
// keyed by the name the draws use) and light 0's shadow fit, made on first use.
class PackageBuilder {
 public:
  PackageBuilder(const render::Scene& scene, const render::RenderInput& input, const render::RenderOptions& options,
                 std::vector<uint8_t>& blob)
      : scene_(scene), input_(input), options_(options), blob_{blob} {}

  Blob& blob() { return blob_; }
  ordered_json& textures() { return textures_; }
  ordered_json& samplers() { return samplers_; }

  // The passes of `passes` drawn over `scene`'s objects in order, each from `code_of(kind)`.
  bool add_scene_passes(const render::Scene& scene, const render::RenderInput& passes,
                        const std::function<const std::string&(PassKind)>& code_of, ordered_json* out,
                        RenderError* error);

 private:
  bool fit_shadow(RenderError* error);
  bool need_texture(const ResourceSpec& spec, RenderError* error);
  bool draw_entries(const render::Scene& scene, const render::SceneObject& object,
                    const std::map<uint32_t, PassBinding>& bindings, const std::vector<uint8_t>& material,
                    ordered_json* entries, RenderError* error);

  const render::Scene& scene_;
  const render::RenderInput& input_;
  const render::RenderOptions& options_;
  Blob blob_;
  ordered_json textures_ = ordered_json::object(), samplers_ = ordered_json::object();
  render::ShadowMap shadow_map_;  // projection and size only: the page owns the texture
  bool shadow_fitted_ = false;
};

// Light 0's depth map as the renderer draws it (render/shadow_pass.h): fitted once, drawn by
// the page from every object's caster matrix; the Shadow block comes from the same fit.
bool PackageBuilder::fit_shadow(RenderError* error) {
  if (shadow_fitted_) return true;
  std::string why;
  if (!render::fit_shadow_projection(scene_, &shadow_map_.projection, &why)) {
    *error = {RenderErrorKind::Unsupported, why};
    return false;
  }
  shadow_map_.size = uint32_t(options_.shadow.map_size);
  return shadow_fitted_ = true;
}

bool PackageBuilder::need_texture(const ResourceSpec& spec, RenderError* error) {
  const std::string& key = spec.name;
  if (textures_.contains(key)) return true;
  if (spec.id == ResourceId::BandCurve) {
    if (input_.band_lut.size() < 2) {
      *error = {RenderErrorKind::BadInput, "the shader samples `band_curve` but no band LUT was given"};
      return false;
    }
    textures_[key] = {{"format", "r32float"}, {"width", input_.band_lut.size()}, {"height", 1},
                      {"bytes_per_texel", 4},
                      {"levels", ordered_json::array({blob_.add(input_.band_lut.data(), input_.band_lut.size() * 4)})}};
    samplers_[key] = sampler_json(false, false, 1);
  } else if (spec.id == ResourceId::ShadowMap) {
    if (!fit_shadow(error)) return false;
    ordered_json casters = ordered_json::array();
    for (size_t oi = 0; oi < scene_.objects.size(); ++oi) {
      auto m = render::mat_floats(shadow_map_.projection.world_to_clip * scene_.model(scene_.objects[oi]));
      casters.push_back({{"mesh", oi}, {"object_to_light_clip", blob_.add(m.data(), 64)}});
    }
    // Cleared to the far plane, then every caster, back faces culled, with the renderer's
    // slope-scaled bias (grown by the PCF radius, as make_shadow_map does).
    textures_[key] = {{"format", "depth32float"},
                      {"width", shadow_map_.size},
                      {"height", shadow_map_.size},
                      {"depth_clear", 1.0},
                      {"casters", casters},
                      {"depth_bias_slope", options_.shadow.slope_bias + options_.shadow.pcf_radius}};
    samplers_[key] = sampler_json(true, false, 1);
  } else if (spec.id == ResourceId::HatchPattern) {
    if (input_.hatch_pattern.empty()) {
      *error = {RenderErrorKind::BadInput, "the shader samples `hatch_pattern` but no hatch texture was given"};
      return false;
    }
    // UNORM: thresholds and stroke masks are data (render/hatch_pass.cpp).
    add_sampled(key, input_.hatch_pattern, false, TextureFilter::LinearMipmaps, TextureAddress::Repeat, blob_, textures_,
                samplers_);
  } else if (is_map(spec.id)) {
    auto t = std::find_if(input_.maps.begin(), input_.maps.end(),
                          [&](const render::TextureInput& m) { return m.id == spec.id; });
    if (t == input_.maps.end() || t->image.empty()) {
      *error = {RenderErrorKind::BadInput, "the shader samples `" + spec.name + "` but no image was given"};
      return false;
    }
    add_sampled(key, t->image, t->srgb, t->filter, t->address, blob_, textures_, samplers_);
  } else {
    *error = {RenderErrorKind::BadInput, "the WebGPU render does not know the texture `" + spec.name + "`"};
    return false;
  }
  return true;
}

// One draw's bind-group entries: each uniform block's bytes for `object`, each texture and
// sampler by its key.
bool PackageBuilder::draw_entries(const render::Scene& scene, const render::SceneObject& object,
                                  const std::map<uint32_t, PassBinding>& bindings,
                                  const std::vector<uint8_t>& material, ordered_json* entries, RenderError* error) {
  *entries = ordered_json::array();
  for (const auto& [b, use] : bindings) {
    const ResourceBinding& res = use.resource;
    if (res.kind == "uniform_buffer") {
      std::vector<uint8_t> bytes(res.size, 0);
      if (use.spec.id == ResourceId::Frame) {
        if (!render::fill_frame(bytes.data(), res, scene, object, error)) return false;
      } else if (use.spec.id == ResourceId::Material) {
        bytes = material;
      } else if (use.spec.id == ResourceId::ShadowMap) {
        if (!fit_shadow(error) ||
            !render::fill_shadow_block(bytes.data(), res, scene, shadow_map_, options_.shadow, error))
          return false;
      } else {
        *error = {RenderErrorKind::BadInput, "unknown uniform block `" + res.name + "` at binding " +
                                                 std::to_string(b)};
        return false;
      }
      entries->push_back({{"binding", b}, {"buffer", blob_.add(bytes.data(), bytes.size())}});
    } else if (res.kind == "texture" || res.kind == "sampler") {
      if (!need_texture(use.spec, error)) return false;
      entries->push_back({{"binding", b}, {res.kind, use.spec.name}});
    } else {
      *error = {RenderErrorKind::BadInput, "binding " + std::to_string(b) + " `" + res.name + "` is a " + res.kind +
                                               "; WebGPU binds separate textures and samplers"};
      return false;
    }
  }
  return true;
}

bool PackageBuilder::add_scene_passes(const render::Scene& scene, const render::RenderInput& passes,
                                      const std::function<const std::string&(PassKind)>& code_of, ordered_json* out,
                                      RenderError* error) {
  *out = ordered_json::array();
  for (const render::PassInput& pass : passes.passes) {
    const PassKind kind = pass.role == render::PassRole::Surface ? PassKind::Toon
                          : pass.role == render::PassRole::Overlay ? PassKind::Hatch
                                                                    : PassKind::Outline;
    const std::string& code = code_of(kind);
    const std::string name = pass_name(kind);
    if (code.empty()) {
      *error = {RenderErrorKind::BadInput, "the " + name + " pass has no WGSL module"};
      return false;
    }
    std::map<uint32_t, PassBinding> bindings;
    if (!pass_bindings(pass, &bindings, error)) return false;
    // The material block's bytes, once per pass (renderer.cpp: fill_material).
    std::vector<uint8_t> material;
    for (auto& [b, use] : bindings)
      if (use.spec.id == ResourceId::Material) {
        material.assign(use.resource.size, 0);
        if (!render::fill_material(material.data(), use.resource, pass, error)) return false;
      }
    ordered_json draws = ordered_json::array();
    const bool outline = kind == PassKind::Outline;
    for (size_t oi = 0; oi < scene.objects.size(); ++oi) {
      if (outline && !scene.objects[oi].outline) continue;
      ordered_json entries;
      if (!draw_entries(scene, scene.objects[oi], bindings, material, &entries, error)) return false;
      draws.push_back({{"mesh", oi}, {"hull", outline}, {"entries", entries}});
    }
    out->push_back({{"name", name},
                    {"code", code},
                    {"vertex_entry", name + "_vs"},
                    {"fragment_entry", name + "_fs"},
                    {"cull", outline ? "front" : "back"},
                    {"blend_over", kind == PassKind::Hatch},
                    {"draws", draws}});
  }
  return true;
}

// A uniform block of the edge screen passes, filled as render_edges fills it.
bool fill_edge_block(const render::Scene& scene, const render::EdgesPassInput& edges, const ResourceBinding& res,
                     uint8_t* data, RenderError* error) {
  if (res.kind == "uniform_buffer" && res.name == "Frame") return render::fill_screen_frame(scene, res, data, error);
  if (res.kind == "uniform_buffer" && res.name == "EdgesMaterial")
    return render::fill_edges_material(edges.material, res, data, error);
  *error = {RenderErrorKind::BadInput, "the edge pass binds a " + res.kind + " `" + res.name + "` it does not know"};
  return false;
}

// The edge pass after the scene's passes (render/edges_pass.cpp): the renderer's prepass into a
// normal target and a depth texture, then the emitted edge shaders as full-screen passes over the
// scene color, those two and (for the dilation pass) the first pass's output.
bool add_edge_passes(PackageBuilder& builder, const render::Scene& scene, const EdgesModule& edges,
                     ordered_json* out, RenderError* error) {
  const render::Scene prepass_scene = render::gbuffer_prepass_scene(scene);
  const render::RenderInput prepass_input = render::gbuffer_prepass_input();
  ordered_json prepass;
  const std::string prepass_code = kPrepassCode;
  auto prepass_code_of = [&](PassKind) -> const std::string& { return prepass_code; };
  if (!builder.add_scene_passes(prepass_scene, prepass_input, prepass_code_of, &prepass, error)) return false;
  prepass[0]["name"] = "gbuffer_prepass";
  prepass[0]["vertex_entry"] = "gbuffer_prepass_vs";
  prepass[0]["fragment_entry"] = "gbuffer_prepass_fs";
  const auto& bg = prepass_scene.background;

  ordered_json screen = ordered_json::array();
  const bool dilate = !edges.input.dilate.spirv.empty();
  for (const render::ShaderModuleInput* fragment : {&edges.input.fragment, &edges.input.dilate}) {
    if (fragment->spirv.empty()) continue;
    std::map<uint32_t, ResourceBinding> bindings;  // both stages' set-0 resources
    for (const Reflection* r : {&edges.input.vertex.reflection, &fragment->reflection})
      for (const ResourceBinding& res : r->resources) bindings.emplace(res.binding, res);
    ordered_json entries = ordered_json::array();
    for (const auto& [b, res] : bindings) {
      if (res.kind == "texture") {
        entries.push_back({{"binding", b}, {"texture", res.name}});
        continue;
      }
      std::vector<uint8_t> bytes(res.size, 0);
      if (!fill_edge_block(scene, edges.input, res, bytes.data(), error)) return false;
      entries.push_back({{"binding", b}, {"buffer", builder.blob().add(bytes.data(), bytes.size())}});
    }
    const bool is_dilate = fragment == &edges.input.dilate;
    screen.push_back({{"name", is_dilate ? "edges_dilate" : "edges"},
                      {"code", edges.code},
                      {"vertex_entry", "edges_vs"},
                      {"fragment_entry", is_dilate ? "edges_dilate_fs" : "edges_fs"},
                      {"entries", entries}});
  }
  *out = {{"prepass", prepass[0]},
          {"normal_clear", {bg.x, bg.y, bg.z, 1.0}},
          {"screen_passes", screen},
          {"dilate", dilate}};
  return true;
}

}  // namespace

bool make_frame_package(const render::Scene& scene, const render::RenderInput& input, const WgslModules& modules,
                        const render::RenderOptions& options, FramePackage* out, RenderError* error,
                        const EdgesModule* edges) {
  *error = {};
  if (!input.find(render::PassRole::Surface)) {
    *error = {RenderErrorKind::BadInput, "nothing to render: the toon pass is missing"};
    return false;
  }
  if (options.samples != 1 && options.samples != 4) {
    *error = {RenderErrorKind::Unsupported, "WebGPU renders 1 or 4 samples per pixel, not " +
                                                std::to_string(options.samples)};
    return false;
  }
  if (edges && options.samples != 1) {
    *error = {RenderErrorKind::Unsupported, "the edge pass renders single-sampled (its G-buffer has one sample); it is "
                                              "anti-aliased by supersampling (render/supersample.h)"};
    return false;
  }
  if (options.float_target && options.samples != 1) {
    *error = {RenderErrorKind::Unsupported, "WebGPU has no multisampled rgba32float target: the float target has one "
                                            "sample"};
    return false;
  }
  out->blob.clear();
  PackageBuilder builder(scene, input, options, out->blob);
  ordered_json j;
  j["width"] = scene.width;
  j["height"] = scene.height;
  j["samples"] = options.samples;
  // The float target (and under the edge pass the G-buffer's color): linear floats, as the
  // Vulkan renderer's RGBA32F target; else the sRGB picture itself.
  j["color_format"] = edges || options.float_target ? "rgba32float" : "rgba8unorm-srgb";
  j["clear"] = {scene.background.x, scene.background.y, scene.background.z, options.clear_alpha};
  j["depth_clear"] = scene.camera.reversed_z ? 0.0 : 1.0;  // the far plane
  j["depth_compare"] = scene.camera.reversed_z ? "greater-equal" : "less-equal";
  // render::Vertex, one interleaved buffer: every input of docs/shader-interface.md.
  j["vertex_stride"] = sizeof(render::Vertex);
  j["attributes"] = ordered_json::array({
      {{"location", 0}, {"format", "float32x3"}, {"offset", offsetof(render::Vertex, position)}},
      {{"location", 1}, {"format", "float32x3"}, {"offset", offsetof(render::Vertex, normal)}},
      {{"location", 2}, {"format", "float32x2"}, {"offset", offsetof(render::Vertex, uv)}},
      {{"location", 3}, {"format", "float32x4"}, {"offset", offsetof(render::Vertex, tangent)}},
      {{"location", 4}, {"format", "float32x4"}, {"offset", offsetof(render::Vertex, color)}},
      {{"location", 5}, {"format", "float32x3"}, {"offset", offsetof(render::Vertex, smooth_normal)}},
  });

  // Meshes: the renderer's (render/mesh.h), with the hull variant for the outline.
  const render::PassInput* surface = input.find(render::PassRole::Surface);
  ordered_json meshes = ordered_json::array();
  for (const render::SceneObject& obj : scene.objects) {
    render::Mesh mesh = render::object_mesh(obj);
    if (!render::check_vertex_colors(*surface, mesh, error)) return false;
    render::Mesh hull = obj.smooth_hull ? render::smooth_normals_for_hull(mesh) : mesh;
    size_t vbytes = mesh.vertices.size() * sizeof(render::Vertex);
    meshes.push_back({{"vertices", builder.blob().add(mesh.vertices.data(), vbytes)},
                      {"hull", builder.blob().add(hull.vertices.data(), vbytes)},
                      {"indices", builder.blob().add(mesh.indices.data(), mesh.indices.size() * 4)},
                      {"index_count", mesh.indices.size()}});
  }
  j["meshes"] = meshes;

  // Passes in the renderer's order (RenderInput::passes: toon, hatch blended over it, outline).
  ordered_json passes;
  auto code_of = [&](PassKind kind) -> const std::string& { return module_of(modules, kind); };
  if (!builder.add_scene_passes(scene, input, code_of, &passes, error)) return false;
  j["passes"] = passes;
  if (edges) {
    ordered_json edge_passes;
    if (!add_edge_passes(builder, scene, *edges, &edge_passes, error)) return false;
    j["edges"] = edge_passes;
  }
  j["textures"] = builder.textures();
  j["samplers"] = builder.samplers();
  out->json = j.dump();
  return true;
}

bool make_preset_frame_package(const BuildResult& build, const render::Scene& scene,
                               const render::RenderOptions& options, FramePackage* out, RenderError* error,
                               bool with_edge_pass) {
  render::RenderInput input;
  std::string why;
  if (!render::make_render_input(build, Target::Glsl, &input, &why)) {
    *error = {RenderErrorKind::BadInput, why + " (the WebGPU render packs its uniforms from the GLSL reflection)"};
    return false;
  }
  WgslModules modules;
  for (PassKind kind : {PassKind::Toon, PassKind::Outline, PassKind::Hatch}) {
    const EmittedFile* f = build.find_file(Target::Wgsl, kind);
    if (!f) continue;
    (kind == PassKind::Toon ? modules.toon : kind == PassKind::Hatch ? modules.hatch : modules.outline) = f->text;
  }
  if (!with_edge_pass) return make_frame_package(scene, input, modules, options, out, error);
  // The edge pass: its values and reflection from the GLSL build, its code from the WGSL one.
  EdgesModule edges;
  const EmittedFile* f = build.find_file(Target::Wgsl, PassKind::Edges);
  if (!f || !render::make_edges_input(build, Target::Glsl, &edges.input, &why)) {
    *error = {RenderErrorKind::BadInput, f ? why : "the build has no WGSL edge module"};
    return false;
  }
  edges.code = f->text;
  return make_frame_package(scene, input, modules, options, out, error, &edges);
}

}  // namespace toonc::wgsl_render
