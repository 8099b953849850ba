#include "render/scene.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace toonc::render {

constexpr double kPi = 3.14159265358979323846;

Mat4 Scene::projection() const {
  Mat4 p = perspective_vulkan(camera.fov_y_degrees * kPi / 180, double(width) / double(height), camera.near_z,
                              camera.far_z);
  if (camera.reversed_z) {  // z_view = -n -> 1, z_view = -f -> 0
    double n = camera.near_z, f = camera.far_z;
    p.at(2, 2) = n / (f - n);
    p.at(2, 3) = n * f / (f - n);
  }
  return p;
}

Mat4 Scene::model(const SceneObject& o) const {
  return translation(o.translate) * rotation_y(o.rotate_y_degrees * kPi / 180) *
         scaling({o.scale, o.scale, o.scale});
}

Scene make_sphere_scene(int size) {
  Scene s;
  s.name = "sphere";
  s.width = s.height = size;
  return s;
}

Scene make_objects_scene(int size) {
  Scene s;
  s.name = "objects";
  s.width = s.height = size;
  s.camera.eye = {0, 2.6, 5.6};
  s.camera.target = {0, 0.3, 0};
  s.camera.fov_y_degrees = 45;
  s.objects.clear();
  s.objects.push_back({MeshKind::Plane, 8, {0, -0.6, 0}, 3.0, 0, false, false});
  s.objects.push_back({MeshKind::UvSphere, 48, {-1.1, 0.1, 0.2}, 0.7, 0, true, false});
  s.objects.push_back({MeshKind::Cube, 1, {0.2, 0.1, -0.5}, 1.0, 30, true, false});
  s.objects.push_back({MeshKind::Torus, 48, {1.2, 0.0, 0.6}, 0.8, 0, true, false});
  return s;
}

Scene make_edges_scene(int size) {
  Scene s;
  s.name = "edges";
  s.width = s.height = size;
  s.camera.eye = {0, 1.6, 5.2};
  s.camera.target = {0, 0.1, 0};
  s.camera.fov_y_degrees = 42;
  s.objects.clear();
  s.objects.push_back({MeshKind::Plane, 8, {0, -0.6, 0}, 4.0, 0, false, false});
  s.objects.push_back({MeshKind::UvSphere, 48, {-1.0, 0.15, 0.0}, 0.65, 0, true, false});
  s.objects.push_back({MeshKind::UvSphere, 48, {-0.35, 0.0, 0.45}, 0.5, 0, true, false});  // overlaps the first
  s.objects.push_back({MeshKind::Cube, 1, {1.05, 0.05, -0.3}, 0.9, 35, true, false});
  // The boots: two small spheres whose surfaces are 0.02 apart.
  s.objects.push_back({MeshKind::UvSphere, 32, {0.26, -0.38, 1.1}, 0.22, 0, true, false});
  s.objects.push_back({MeshKind::UvSphere, 32, {0.72, -0.38, 1.1}, 0.22, 0, true, false});
  return s;
}

namespace {

using nlohmann::json;

bool read_vec3(const json& j, const char* key, Vec3* v, std::string* error) {
  if (!j.contains(key)) return true;
  const json& a = j[key];
  if (!a.is_array() || a.size() != 3 || !a[0].is_number() || !a[1].is_number() || !a[2].is_number()) {
    *error = std::string("`") + key + "` must be an array of 3 numbers";
    return false;
  }
  *v = {a[0].get<double>(), a[1].get<double>(), a[2].get<double>()};
  return true;
}

template <typename T>
bool read_number(const json& j, const char* key, T* v, std::string* error) {
  if (!j.contains(key)) return true;
  if (!j[key].is_number()) {
    *error = std::string("`") + key + "` must be a number";
    return false;
  }
  *v = j[key].get<T>();
  return true;
}

}  // namespace

bool parse_scene_json(const std::string& text, const Scene& base, Scene* scene, std::string* error) {
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    *error = "scene file is not a JSON object";
    return false;
  }
  Scene s = base;
  if (j.contains("name") && j["name"].is_string()) s.name = j["name"].get<std::string>();
  if (!read_number(j, "width", &s.width, error) || !read_number(j, "height", &s.height, error))
    return false;
  if (j.contains("size")) {
    if (!read_number(j, "size", &s.width, error)) return false;
    s.height = s.width;
  }
  if (!read_vec3(j, "background", &s.background, error)) return false;
  if (j.contains("camera")) {
    const json& c = j["camera"];
    if (!read_vec3(c, "eye", &s.camera.eye, error) || !read_vec3(c, "target", &s.camera.target, error) ||
        !read_vec3(c, "up", &s.camera.up, error) || !read_number(c, "fov_y", &s.camera.fov_y_degrees, error) ||
        !read_number(c, "near", &s.camera.near_z, error) || !read_number(c, "far", &s.camera.far_z, error))
      return false;
    if (c.contains("reversed_z")) {
      if (!c["reversed_z"].is_boolean()) {
        *error = "`reversed_z` must be true or false";
        return false;
      }
      s.camera.reversed_z = c["reversed_z"].get<bool>();
    }
  }
  if (j.contains("lights")) {
    if (!j["lights"].is_array()) {
      *error = "`lights` must be an array";
      return false;
    }
    s.lights.clear();
    for (const json& l : j["lights"]) {
      Light light;
      std::string type = l.value("type", "directional");
      if (type != "directional" && type != "point") {
        *error = "light `type` must be \"directional\" or \"point\"";
        return false;
      }
      light.directional = type == "directional";
      if (!read_vec3(l, "direction", &light.direction, error) || !read_vec3(l, "position", &light.position, error) ||
          !read_vec3(l, "color", &light.color, error) || !read_number(l, "range", &light.range, error))
        return false;
      s.lights.push_back(light);
    }
  }
  if (j.contains("objects")) {
    if (!j["objects"].is_array()) {
      *error = "`objects` must be an array";
      return false;
    }
    s.objects.clear();
    for (const json& o : j["objects"]) {
      SceneObject obj;
      std::string mesh = o.value("mesh", "uvsphere");
      if (!parse_mesh_kind(mesh, &obj.mesh)) {
        *error = "unknown mesh `" + mesh + "`";
        return false;
      }
      if (!read_number(o, "tess", &obj.tess, error) || !read_vec3(o, "translate", &obj.translate, error) ||
          !read_number(o, "scale", &obj.scale, error) || !read_number(o, "rotate_y", &obj.rotate_y_degrees, error))
        return false;
      obj.outline = o.value("outline", obj.mesh != MeshKind::Plane);
      obj.smooth_hull = o.value("smooth_hull", false);
      s.objects.push_back(obj);
    }
  }
  if (s.width < 1 || s.height < 1 || s.width > 8192 || s.height > 8192) {
    *error = "image size must be between 1 and 8192 pixels";
    return false;
  }
  if (s.lights.size() > 4) {
    *error = "at most 4 lights (the Frame block has 4 slots)";
    return false;
  }
  *scene = s;
  return true;
}

bool load_scene_json(const std::string& path, const Scene& base, Scene* scene, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = "cannot read scene file " + path;
    return false;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  if (!parse_scene_json(ss.str(), base, scene, error)) {
    *error = path + ": " + *error;
    return false;
  }
  return true;
}

}  // namespace toonc::render
