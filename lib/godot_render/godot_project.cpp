#include "godot_render/godot_project.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "render/mesh.h"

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

// Positions, then normals (float32), then indices (uint32), little-endian (x86 and wasm both are).
// Godot's front faces wind clockwise, toonc's counter-clockwise: each triangle is reversed.
std::string mesh_bytes(const render::Mesh& mesh) {
  std::string out;
  for (const auto& v : mesh.vertices) append_floats(out, v.position, 3);
  for (const auto& v : mesh.vertices) append_floats(out, v.normal, 3);
  for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    uint32_t tri[3] = {mesh.indices[i], mesh.indices[i + 2], mesh.indices[i + 1]};
    out.append(reinterpret_cast<const char*>(tri), sizeof tri);
  }
  return out;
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
      std::string mesh_path = std::string("toonc/meshes/") + render::mesh_kind_name(o.mesh) + "_" +
                              std::to_string(o.tess) + ".bin";
      render::Mesh mesh = render::make_mesh(o.mesh, o.tess);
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
    if (!job.material.empty()) j["material"] = "res://" + pack_path(*job.build, job.material);
    if (!job.overlay.empty()) j["overlay"] = "res://" + pack_path(*job.build, job.overlay);
    list.push_back(j);
    if (packed.insert(job.build).second) {
      for (const auto& f : job.build->files) {
        if (f.language == Target::Godot) by_path[pack_path(*job.build, f.path)] = f.text;
      }
      for (const auto& b : job.build->binaries) {
        by_path[pack_path(*job.build, b.path)] = std::string(b.bytes.begin(), b.bytes.end());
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
