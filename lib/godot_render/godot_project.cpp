#include "godot_render/godot_project.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "image/image.h"
#include "render/mesh.h"
#include "texture/hatch_texture.h"

namespace toonc::godot_render {
namespace {

using nlohmann::json;

const char* const kProjectGodot = R"(; toonc's render project (lib/godot_render/godot_project.cpp): Godot 4.6, Compatibility renderer.
config_version=5

[application]

config/name="toonc render"
run/main_scene="res://toonc/main.tscn"

[rendering]

renderer/rendering_method="gl_compatibility"
renderer/rendering_method.mobile="gl_compatibility"
renderer/rendering_method.web="gl_compatibility"
)";

const char* const kMainScene = R"([gd_scene load_steps=2 format=3]

[ext_resource type="Script" path="res://toonc/runner.gd" id="1_runner"]

[node name="TooncRunner" type="Node"]
script = ExtResource("1_runner")
)";

json vec3_json(const render::Vec3& v) { return json::array({v.x, v.y, v.z}); }

void append_floats(std::string& out, const float* f, size_t n) { out.append(reinterpret_cast<const char*>(f), n * 4); }

// Positions, normals, uvs, tangents and colors (float32), then indices (uint32), little-endian
// (x86 and wasm both are): the vertex inputs of docs/shader-interface.md, so the maps sample the
// same texels in Godot. Godot's front faces wind clockwise, toonc's counter-clockwise: each
// triangle is reversed.
std::string mesh_bytes(const render::Mesh& mesh) {
  std::string out;
  for (const auto& v : mesh.vertices) append_floats(out, v.position, 3);
  for (const auto& v : mesh.vertices) append_floats(out, v.normal, 3);
  for (const auto& v : mesh.vertices) append_floats(out, v.uv, 2);
  for (const auto& v : mesh.vertices) append_floats(out, v.tangent, 4);
  for (const auto& v : mesh.vertices) append_floats(out, v.color, 4);
  for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    uint32_t tri[3] = {mesh.indices[i], mesh.indices[i + 2], mesh.indices[i + 1]};
    out.append(reinterpret_cast<const char*>(tri), sizeof tri);
  }
  return out;
}

void put32(std::string& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
void put16(std::string& out, uint16_t v) {
  out.push_back(static_cast<char>(v & 0xff));
  out.push_back(static_cast<char>(v >> 8));
}

// A texture the way an exported Godot project holds it: CompressedTexture2D's .ctex, as Godot's
// importer writes it for "VRAM Uncompressed" (ResourceImporterTexture::_save_ctex and
// save_to_ctex_format; read by CompressedTexture2D::_load_data / load_image_from_file):
//   "GST2", format version 1, width, height (u32), flags 0, mipmap limit -1, 3 reserved u32;
//   data format 0 (DATA_FORMAT_IMAGE), width, height (u16), mip count, Image::FORMAT_RGBA8 (5),
//   then every level's RGBA8 bytes, level 0 first.
// The mip levels are toonc's own box chain (texture/hatch_texture.h), the ones the lavapipe
// renderer uploads, so the trilinear lookups agree; a chain that stops above 1x1 (odd sides) is
// not a Godot mip chain, and the texture then has level 0 only.
std::string ctex_bytes(const ImageRGBA8& image) {
  std::vector<ImageRGBA8> chain = box_mip_chain(image);
  if (chain.empty() || chain.back().width != 1 || chain.back().height != 1) chain.resize(1);
  std::string out = "GST2";
  put32(out, 1);
  put32(out, image.width);
  put32(out, image.height);
  put32(out, 0);
  put32(out, 0xffffffffu);
  for (int i = 0; i < 3; ++i) put32(out, 0);
  put32(out, 0);
  put16(out, static_cast<uint16_t>(image.width));
  put16(out, static_cast<uint16_t>(image.height));
  put32(out, static_cast<uint32_t>(chain.size() - 1));
  put32(out, 5);
  for (const auto& level : chain) out.append(reinterpret_cast<const char*>(level.pixels.data()), level.pixels.size());
  return out;
}

// The .import remap Godot's loader follows from the .tres's `res://.../x.png` to the .ctex.
std::string import_remap(const std::string& ctex_path) {
  return "[remap]\n\nimporter=\"texture\"\ntype=\"CompressedTexture2D\"\npath=\"res://" + ctex_path + "\"\n";
}

bool valid_id(const std::string& id) {
  return !id.empty() && std::all_of(id.begin(), id.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
}

}  // namespace

std::string pack_path(const BuildResult& build, const std::string& path) { return build.style.name + "/" + path; }

bool make_godot_project(const std::vector<GodotRenderJob>& jobs, const ProjectOptions& options,
                        std::vector<PackFile>* files, std::string* error) {
  std::map<std::string, std::string> by_path;  // ordered: the pack's bytes do not depend on job order
  by_path["project.godot"] = kProjectGodot;
  // An exported project has this cache; without it Godot prints "Could not load global script cache".
  by_path[".godot/global_script_class_cache.cfg"] = "list=[]\n";
  by_path["toonc/main.tscn"] = kMainScene;
  by_path["toonc/runner.gd"] = kRunnerScript;
  std::set<const BuildResult*> packed;
  json list = json::array();
  std::set<std::string> ids;
  for (const auto& job : jobs) {
    if (!valid_id(job.id) || !ids.insert(job.id).second) {
      *error = "bad or repeated Godot render job id `" + job.id + "`";
      return false;
    }
    const render::Scene& s = job.scene;
    if (!job.instance.empty()) {
      list.push_back({{"id", job.id}, {"width", s.width}, {"height", s.height}, {"msaa", job.samples},
                      {"frames", kFramesBeforeReadback}, {"instance", job.instance}});
      continue;
    }
    if (!job.build) {
      *error = "Godot render job `" + job.id + "` has no preset";
      return false;
    }
    json lights = json::array();
    for (const auto& l : s.lights) {
      if (!l.directional) {
        *error = "scene `" + s.name +
                 "` has a point light: Godot's omni light falls off as (1 - (d/r)^4)^2, toonc's host as "
                 "(1 - (d/r)^2)^2, so the Godot render cannot mirror it (docs/godot.md)";
        return false;
      }
      // Godot's light color is at most 1 per channel in practice; the rest goes to the energy.
      double energy = std::max({1.0, l.color.x, l.color.y, l.color.z});
      lights.push_back({{"direction", vec3_json(l.direction)},
                        {"color", vec3_json({l.color.x / energy, l.color.y / energy, l.color.z / energy})},
                        {"energy", energy}});
    }
    json objects = json::array();
    for (const auto& o : s.objects) {
      // A model's mesh is named by its path's FNV-1a hash (deterministic, one file per model).
      uint64_t hash = 1469598103934665603ull;
      for (char ch : o.model_path) hash = (hash ^ uint8_t(ch)) * 1099511628211ull;
      std::string mesh_path = std::string("toonc/meshes/") +
                              (o.model ? "model_" + std::to_string(hash)
                                       : render::mesh_kind_name(o.mesh) + std::string("_") + std::to_string(o.tess)) +
                              ".bin";
      render::Mesh mesh = render::object_mesh(o);
      if (!by_path.count(mesh_path)) by_path[mesh_path] = mesh_bytes(mesh);
      objects.push_back({{"mesh", "res://" + mesh_path},
                         {"vertex_count", mesh.vertices.size()},
                         {"index_count", mesh.indices.size()},
                         {"translate", vec3_json(o.translate)},
                         {"scale", o.scale},
                         {"rotate_y", o.rotate_y_degrees},
                         {"outline", o.outline}});
    }
    const render::Camera& c = s.camera;
    json j = {{"id", job.id},
              {"width", s.width},
              {"height", s.height},
              {"msaa", job.samples},
              {"frames", kFramesBeforeReadback},
              {"background", vec3_json(s.background)},
              {"camera",
               {{"eye", vec3_json(c.eye)},
                {"target", vec3_json(c.target)},
                {"up", vec3_json(c.up)},
                {"fov", c.fov_y_degrees},
                {"near", c.near_z},
                {"far", c.far_z}}},
              {"lights", lights},
              {"objects", objects}};
    if (job.scaling_3d_scale != 1) j["scaling_3d_scale"] = job.scaling_3d_scale;
    if (!job.resolve_shader.empty())
      j["resolve"] = {{"shader", "res://" + pack_path(*job.build, job.resolve_shader)}, {"factor", job.resolve_factor}};
    if (!job.material.empty()) j["material"] = "res://" + pack_path(*job.build, job.material);
    if (!job.overlay.empty())
      j["overlay"] = job.overlay.rfind("res://", 0) == 0 ? job.overlay : "res://" + pack_path(*job.build, job.overlay);
    list.push_back(j);
    if (packed.insert(job.build).second) {
      for (const auto& f : job.build->files) {
        if (f.language == Target::Godot) by_path[pack_path(*job.build, f.path)] = f.text;
      }
      for (const auto& b : job.build->binaries) {
        const std::string path = pack_path(*job.build, b.path);
        ImageRGBA8 image;
        std::string why;
        if (path.size() < 4 || path.substr(path.size() - 4) != ".png" || !decode_png(b.bytes, &image, &why)) {
          by_path[path] = std::string(b.bytes.begin(), b.bytes.end());
          continue;
        }
        std::string ctex = ".godot/imported/" + job.build->style.name + "_" +
                           b.path.substr(b.path.rfind('/') + 1) + ".ctex";
        by_path[ctex] = ctex_bytes(image);
        by_path[path + ".import"] = import_remap(ctex);
      }
    }
  }
  for (const auto& [path, text] : options.replacements) by_path[path] = text;
  by_path["toonc/jobs.json"] = list.dump(1);
  files->clear();
  for (auto& [path, data] : by_path) files->push_back({path, data});
  return true;
}

}  // namespace toonc::godot_render
