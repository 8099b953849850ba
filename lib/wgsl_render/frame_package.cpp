#include "wgsl_render/frame_package.h"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>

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

}  // namespace

bool make_frame_package(const render::Scene& scene, const render::RenderInput& input, const WgslModules& modules,
                        const render::RenderOptions& options, FramePackage* out, RenderError* error) {
  *error = {};
  const render::PassInput* surface = input.find(render::PassRole::Surface);
  if (!surface) {
    *error = {RenderErrorKind::BadInput, "nothing to render: the toon pass is missing"};
    return false;
  }
  if (options.samples != 1 && options.samples != 4) {
    *error = {RenderErrorKind::Unsupported, "WebGPU renders 1 or 4 samples per pixel, not " +
                                                std::to_string(options.samples)};
    return false;
  }
  if (options.float_target) {
    *error = {RenderErrorKind::Unsupported, "the WebGPU render has the rgba8unorm-srgb target only"};
    return false;
  }
  out->blob.clear();
  Blob blob{out->blob};
  ordered_json j;
  j["width"] = scene.width;
  j["height"] = scene.height;
  j["samples"] = options.samples;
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
  ordered_json meshes = ordered_json::array();
  for (const render::SceneObject& obj : scene.objects) {
    render::Mesh mesh = render::object_mesh(obj);
    if (!render::check_vertex_colors(*surface, mesh, error)) return false;
    render::Mesh hull = obj.smooth_hull ? render::smooth_normals_for_hull(mesh) : mesh;
    size_t vbytes = mesh.vertices.size() * sizeof(render::Vertex);
    meshes.push_back({{"vertices", blob.add(mesh.vertices.data(), vbytes)},
                      {"hull", blob.add(hull.vertices.data(), vbytes)},
                      {"indices", blob.add(mesh.indices.data(), mesh.indices.size() * 4)},
                      {"index_count", mesh.indices.size()}});
  }
  j["meshes"] = meshes;

  // Light 0's depth map as the renderer draws it (render/shadow_pass.h): fitted once, drawn by
  // the page from every object's caster matrix; the Shadow block comes from the same fit.
  render::ShadowMap shadow_map;  // projection and size only: the page owns the texture
  bool shadow_fitted = false;
  auto fit_shadow = [&]() -> bool {
    if (shadow_fitted) return true;
    std::string why;
    if (!render::fit_shadow_projection(scene, &shadow_map.projection, &why)) {
      *error = {RenderErrorKind::Unsupported, why};
      return false;
    }
    shadow_map.size = uint32_t(options.shadow.map_size);
    return shadow_fitted = true;
  };

  // Shared textures, each once, keyed by what the draws name.
  ordered_json textures = ordered_json::object(), samplers = ordered_json::object();
  auto need_texture = [&](const ResourceSpec& spec) -> bool {
    const std::string& key = spec.name;
    if (textures.contains(key)) return true;
    if (spec.id == ResourceId::BandCurve) {
      if (input.band_lut.size() < 2) {
        *error = {RenderErrorKind::BadInput, "the shader samples `band_curve` but no band LUT was given"};
        return false;
      }
      textures[key] = {{"format", "r32float"}, {"width", input.band_lut.size()}, {"height", 1},
                       {"bytes_per_texel", 4},
                       {"levels", ordered_json::array({blob.add(input.band_lut.data(), input.band_lut.size() * 4)})}};
      samplers[key] = sampler_json(false, false, 1);
    } else if (spec.id == ResourceId::ShadowMap) {
      if (!fit_shadow()) return false;
      ordered_json casters = ordered_json::array();
      for (size_t oi = 0; oi < scene.objects.size(); ++oi) {
        auto m = render::mat_floats(shadow_map.projection.world_to_clip * scene.model(scene.objects[oi]));
        casters.push_back({{"mesh", oi}, {"object_to_light_clip", blob.add(m.data(), 64)}});
      }
      // Cleared to the far plane, then every caster, back faces culled, with the renderer's
      // slope-scaled bias (grown by the PCF radius, as make_shadow_map does).
      textures[key] = {{"format", "depth32float"},
                       {"width", shadow_map.size},
                       {"height", shadow_map.size},
                       {"depth_clear", 1.0},
                       {"casters", casters},
                       {"depth_bias_slope", options.shadow.slope_bias + options.shadow.pcf_radius}};
      samplers[key] = sampler_json(true, false, 1);
    } else if (spec.id == ResourceId::HatchPattern) {
      if (input.hatch_pattern.empty()) {
        *error = {RenderErrorKind::BadInput, "the shader samples `hatch_pattern` but no hatch texture was given"};
        return false;
      }
      // UNORM: thresholds and stroke masks are data (render/hatch_pass.cpp).
      add_sampled(key, input.hatch_pattern, false, TextureFilter::LinearMipmaps, TextureAddress::Repeat, blob, textures,
                  samplers);
    } else if (is_map(spec.id)) {
      auto t = std::find_if(input.maps.begin(), input.maps.end(),
                            [&](const render::TextureInput& m) { return m.id == spec.id; });
      if (t == input.maps.end() || t->image.empty()) {
        *error = {RenderErrorKind::BadInput, "the shader samples `" + spec.name + "` but no image was given"};
        return false;
      }
      add_sampled(key, t->image, t->srgb, t->filter, t->address, blob, textures, samplers);
    } else {
      *error = {RenderErrorKind::BadInput, "the WebGPU render does not know the texture `" + spec.name + "`"};
      return false;
    }
    return true;
  };

  // Passes in the renderer's order (RenderInput::passes: toon, hatch blended over it, outline).
  ordered_json passes = ordered_json::array();
  for (const render::PassInput& pass_input : input.passes) {
    const render::PassInput* pass = &pass_input;
    const PassKind kind = pass->role == render::PassRole::Surface ? PassKind::Toon
                          : pass->role == render::PassRole::Overlay ? PassKind::Hatch
                                                                     : PassKind::Outline;
    const std::string& code = module_of(modules, kind);
    const std::string name = pass_name(kind);
    if (code.empty()) {
      *error = {RenderErrorKind::BadInput, "the " + name + " pass has no WGSL module"};
      return false;
    }
    std::map<uint32_t, PassBinding> bindings;
    if (!pass_bindings(*pass, &bindings, error)) return false;
    // The material block's bytes, once per pass (renderer.cpp: fill_material).
    std::vector<uint8_t> material;
    for (auto& [b, use] : bindings)
      if (use.spec.id == ResourceId::Material) {
        material.assign(use.resource.size, 0);
        if (!render::fill_material(material.data(), use.resource, *pass, error)) return false;
      }
    ordered_json draws = ordered_json::array();
    for (size_t oi = 0; oi < scene.objects.size(); ++oi) {
      const bool outline = kind == PassKind::Outline;
      if (outline && !scene.objects[oi].outline) continue;
      ordered_json entries = ordered_json::array();
      for (auto& [b, use] : bindings) {
        const ResourceBinding& res = use.resource;
        if (res.kind == "uniform_buffer") {
          std::vector<uint8_t> bytes(res.size, 0);
          if (use.spec.id == ResourceId::Frame) {
            if (!render::fill_frame(bytes.data(), res, scene, scene.objects[oi], error)) return false;
          } else if (use.spec.id == ResourceId::Material) {
            bytes = material;
          } else if (use.spec.id == ResourceId::ShadowMap) {
            if (!fit_shadow() ||
                !render::fill_shadow_block(bytes.data(), res, scene, shadow_map, options.shadow, error))
              return false;
          } else {
            *error = {RenderErrorKind::BadInput, "unknown uniform block `" + res.name + "` at binding " +
                                                     std::to_string(b)};
            return false;
          }
          entries.push_back({{"binding", b}, {"buffer", blob.add(bytes.data(), bytes.size())}});
        } else if (res.kind == "texture" || res.kind == "sampler") {
          if (!need_texture(use.spec)) return false;
          entries.push_back({{"binding", b}, {res.kind, use.spec.name}});
        } else {
          *error = {RenderErrorKind::BadInput, "binding " + std::to_string(b) + " `" + res.name + "` is a " + res.kind +
                                                   "; WebGPU binds separate textures and samplers"};
          return false;
        }
      }
      draws.push_back({{"mesh", oi}, {"hull", outline}, {"entries", entries}});
    }
    passes.push_back({{"name", name},
                      {"code", code},
                      {"vertex_entry", name + "_vs"},
                      {"fragment_entry", name + "_fs"},
                      {"cull", kind == PassKind::Outline ? "front" : "back"},
                      {"blend_over", kind == PassKind::Hatch},
                      {"draws", draws}});
  }
  j["textures"] = textures;
  j["samplers"] = samplers;
  j["passes"] = passes;
  out->json = j.dump();
  return true;
}

bool make_preset_frame_package(const BuildResult& build, const render::Scene& scene,
                               const render::RenderOptions& options, FramePackage* out, RenderError* error) {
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
  return make_frame_package(scene, input, modules, options, out, error);
}

}  // namespace toonc::wgsl_render
