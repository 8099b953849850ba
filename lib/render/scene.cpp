#include "render/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <type_traits>

#include "diag/diagnostics.h"
#include "io/file_io.h"
#include "preset/json_document.h"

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

Mesh object_mesh(const SceneObject& o) { return o.model ? *o.model : make_mesh(o.mesh, o.tess); }

double object_bound(const SceneObject& o) {
  if (!o.model) return mesh_size(o.mesh).bound;
  double r = 0;
  for (const Vertex& v : o.model->vertices)
    r = std::max(r, std::sqrt(double(v.position[0]) * v.position[0] + double(v.position[1]) * v.position[1] +
                              double(v.position[2]) * v.position[2]));
  return r;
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
  s.objects.push_back({MeshKind::Plane, 8, {0, -0.6, 0}, 3.0, 0, false, false, {}, {}});
  s.objects.push_back({MeshKind::UvSphere, 48, {-1.1, 0.1, 0.2}, 0.7, 0, true, false, {}, {}});
  s.objects.push_back({MeshKind::Cube, 1, {0.2, 0.1, -0.5}, 1.0, 30, true, false, {}, {}});
  s.objects.push_back({MeshKind::Torus, 48, {1.2, 0.0, 0.6}, 0.8, 0, true, false, {}, {}});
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
  s.objects.push_back({MeshKind::Plane, 8, {0, -0.6, 0}, 4.0, 0, false, false, {}, {}});
  s.objects.push_back({MeshKind::UvSphere, 48, {-1.0, 0.15, 0.0}, 0.65, 0, true, false, {}, {}});
  s.objects.push_back({MeshKind::UvSphere, 48, {-0.35, 0.0, 0.45}, 0.5, 0, true, false, {}, {}});  // overlaps the first
  s.objects.push_back({MeshKind::Cube, 1, {1.05, 0.05, -0.3}, 0.9, 35, true, false, {}, {}});
  // The boots: two small spheres whose surfaces are 0.02 apart.
  s.objects.push_back({MeshKind::UvSphere, 32, {0.26, -0.38, 1.1}, 0.22, 0, true, false, {}, {}});
  s.objects.push_back({MeshKind::UvSphere, 32, {0.72, -0.38, 1.1}, 0.22, 0, true, false, {}, {}});
  return s;
}

namespace {

using nlohmann::json;

// A problem found while reading a scene file, at a JSON pointer into it.
struct Reader {
  std::vector<SceneProblem> problems;

  void fail(const std::string& pointer, const std::string& message) { problems.push_back({pointer, message}); }

  void vec3(const json& j, const std::string& at, const char* key, Vec3* v) {
    if (!j.contains(key)) return;
    const json& a = j[key];
    if (!a.is_array() || a.size() != 3 || !a[0].is_number() || !a[1].is_number() || !a[2].is_number()) {
      fail(at + "/" + key, std::string("`") + key + "` must be an array of 3 numbers");
      return;
    }
    *v = {a[0].get<double>(), a[1].get<double>(), a[2].get<double>()};
  }

  template <typename T>
  void number(const json& j, const std::string& at, const char* key, T* v) {
    if (!j.contains(key)) return;
    if (!j[key].is_number() || (std::is_integral_v<T> && !j[key].is_number_integer())) {
      fail(at + "/" + key, std::string("`") + key + (std::is_integral_v<T> ? "` must be an integer" : "` must be a number"));
      return;
    }
    *v = j[key].get<T>();
  }

  void boolean(const json& j, const std::string& at, const char* key, bool* v) {
    if (!j.contains(key)) return;
    if (!j[key].is_boolean()) {
      fail(at + "/" + key, std::string("`") + key + "` must be true or false");
      return;
    }
    *v = j[key].get<bool>();
  }
};

std::string show(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

// The largest light or background component accepted: half-float's largest value. Four such
// lights summed and weighted stay far below FLT_MAX (a color above FLT_MAX became inf, and in
// accumulate mode inf / inf = NaN: a black sphere).
constexpr double kMaxColor = 65504;

std::string check_color(const Vec3& c) {
  if (!finite(c) || c.x < 0 || c.y < 0 || c.z < 0 || c.x > kMaxColor || c.y > kMaxColor || c.z > kMaxColor)
    return "color components must be between 0 and 65504 (linear, HDR allowed), got [" + show(c.x) + ", " +
           show(c.y) + ", " + show(c.z) + "]";
  return "";
}

std::string check_direction(const Vec3& d) {
  if (!finite(d) || dot(d, d) < 1e-12) return "a light direction must be a finite, non-zero vector";
  return "";
}

std::string check_position(const Vec3& p) { return finite(p) ? "" : "a position must be finite"; }

std::string check_range(double range) {
  if (!std::isfinite(range) || range <= 0)
    return "a point light's `range` must be greater than 0 (its attenuation reaches 0 there), got " + show(range);
  return "";
}

std::string check_spot_angle(double degrees) {
  if (!std::isfinite(degrees) || degrees <= 0 || degrees > 90)
    return "a spot light's `angle` (the cone's half angle) must be greater than 0 and at most 90 degrees, got " +
           show(degrees);
  return "";
}

std::string check_spot_attenuation(double exponent) {
  if (!std::isfinite(exponent) || exponent < 0.01 || exponent > 128)
    return "a spot light's `angle_attenuation` must be between 0.01 and 128, got " + show(exponent);
  return "";
}

std::string check_fov(double fov) {
  if (!std::isfinite(fov) || fov < 1 || fov > 170) return "`fov_y` must be between 1 and 170 degrees, got " + show(fov);
  return "";
}

std::string check_scale(double scale) {
  if (!std::isfinite(scale) || scale <= 0) return "`scale` must be greater than 0, got " + show(scale);
  return "";
}

std::string check_tess(MeshKind kind, int tess) {
  TessRange r = tess_range(kind);
  if (tess < r.min || tess > r.max)
    return std::string("`tess` of mesh `") + mesh_kind_name(kind) + "` must be between " + std::to_string(r.min) +
           " and " + std::to_string(r.max) + ", got " + std::to_string(tess);
  return "";
}

std::vector<SceneProblem> validate_scene(const Scene& s) {
  std::vector<SceneProblem> out;
  auto add = [&](const std::string& pointer, const std::string& message) {
    if (!message.empty()) out.push_back({pointer, message});
  };
  if (s.width < 1 || s.height < 1 || s.width > 8192 || s.height > 8192)
    add("/size", "image size must be between 1 and 8192 pixels");
  add("/background", check_color(s.background));
  const Camera& c = s.camera;
  add("/camera/eye", check_position(c.eye));
  add("/camera/target", check_position(c.target));
  if (!finite(c.up) || dot(c.up, c.up) < 1e-12) add("/camera/up", "`up` must be a finite, non-zero vector");
  if (finite(c.eye) && finite(c.target) && finite(c.up)) {
    Vec3 forward = c.target - c.eye;
    if (dot(forward, forward) < 1e-12)
      add("/camera/eye", "the camera's `eye` must differ from its `target`");
    else if (length(cross(forward, c.up)) < 1e-6 * length(forward) * length(c.up))
      add("/camera/up", "the camera's `up` must not point along its view direction");
  }
  add("/camera/fov_y", check_fov(c.fov_y_degrees));
  if (!std::isfinite(c.near_z) || c.near_z <= 0) add("/camera/near", "`near` must be greater than 0, got " + show(c.near_z));
  if (!std::isfinite(c.far_z) || !(c.far_z > c.near_z))
    add("/camera/far", "`far` must be finite and greater than `near` (" + show(c.near_z) + "), got " + show(c.far_z));
  if (s.lights.size() > 4) add("/lights", "at most 4 lights (the Frame block has 4 slots)");
  for (size_t i = 0; i < s.lights.size(); ++i) {
    const Light& l = s.lights[i];
    std::string at = "/lights/" + std::to_string(i);
    add(at + "/color", check_color(l.color));
    if (l.directional) {
      add(at + "/direction", check_direction(l.direction));
    } else {
      add(at + "/position", check_position(l.position));
      add(at + "/range", check_range(l.range));
    }
    if (l.spot()) {
      add(at + "/direction", check_direction(l.spot_direction));
      add(at + "/angle", check_spot_angle(l.spot_angle_degrees));
      add(at + "/angle_attenuation", check_spot_attenuation(l.spot_attenuation));
    }
  }
  for (size_t i = 0; i < s.objects.size(); ++i) {
    const SceneObject& o = s.objects[i];
    std::string at = "/objects/" + std::to_string(i);
    add(at + "/tess", check_tess(o.mesh, o.tess));
    add(at + "/translate", check_position(o.translate));
    add(at + "/scale", check_scale(o.scale));
    if (!std::isfinite(o.rotate_y_degrees)) add(at + "/rotate_y", "`rotate_y` must be finite");
  }
  return out;
}

bool parse_scene_json(const std::string& text, const std::string& display_path, const Scene& base, Scene* scene,
                      std::string* error) {
  Diagnostics diags;
  JsonDocument doc;
  if (!doc.parse(text, display_path, diags)) {
    *error = diags.format();
    return false;
  }
  const json& j = doc.root();
  if (!j.is_object()) {
    diags.error(display_path, doc.value_pos(""), "a scene file must be a JSON object");
    *error = diags.format();
    return false;
  }
  Reader r;
  Scene s = base;
  if (j.contains("name") && j["name"].is_string()) s.name = j["name"].get<std::string>();
  r.number(j, "", "width", &s.width);
  r.number(j, "", "height", &s.height);
  if (j.contains("size")) {
    r.number(j, "", "size", &s.width);
    s.height = s.width;
  }
  r.vec3(j, "", "background", &s.background);
  if (j.contains("camera")) {
    const json& c = j["camera"];
    r.vec3(c, "/camera", "eye", &s.camera.eye);
    r.vec3(c, "/camera", "target", &s.camera.target);
    r.vec3(c, "/camera", "up", &s.camera.up);
    r.number(c, "/camera", "fov_y", &s.camera.fov_y_degrees);
    r.number(c, "/camera", "near", &s.camera.near_z);
    r.number(c, "/camera", "far", &s.camera.far_z);
    r.boolean(c, "/camera", "reversed_z", &s.camera.reversed_z);
  }
  if (j.contains("lights")) {
    if (!j["lights"].is_array()) r.fail("/lights", "`lights` must be an array");
    if (j["lights"].is_array()) s.lights.clear();
    for (size_t i = 0; j["lights"].is_array() && i < j["lights"].size(); ++i) {
      const json& l = j["lights"][i];
      std::string at = "/lights/" + std::to_string(i);
      Light light;
      std::string type = l.is_object() && l.contains("type") && l["type"].is_string() ? l["type"].get<std::string>()
                                                                                      : "directional";
      if (type != "directional" && type != "point" && type != "spot")
        r.fail(at + "/type", "light `type` must be \"directional\", \"point\" or \"spot\"");
      light.directional = type != "point" && type != "spot";
      if (type == "spot") light.spot_angle_degrees = 45;  // Godot's SpotLight3D default
      if (l.is_object()) {
        // A spot's `direction` is where its cone points; a directional light's points toward it.
        r.vec3(l, at, "direction", type == "spot" ? &light.spot_direction : &light.direction);
        if (type == "spot") {
          r.number(l, at, "angle", &light.spot_angle_degrees);
          r.number(l, at, "angle_attenuation", &light.spot_attenuation);
          // Checked here too: an angle of 0 would otherwise make a plain point light of it.
          std::string bad = check_spot_angle(light.spot_angle_degrees);
          if (!bad.empty()) r.fail(at + "/angle", bad);
        }
        r.vec3(l, at, "position", &light.position);
        r.vec3(l, at, "color", &light.color);
        r.number(l, at, "range", &light.range);
      }
      s.lights.push_back(light);
    }
  }
  if (j.contains("objects")) {
    if (!j["objects"].is_array()) r.fail("/objects", "`objects` must be an array");
    if (j["objects"].is_array()) s.objects.clear();
    for (size_t i = 0; j["objects"].is_array() && i < j["objects"].size(); ++i) {
      const json& o = j["objects"][i];
      std::string at = "/objects/" + std::to_string(i);
      SceneObject obj;
      std::string mesh = o.is_object() && o.contains("mesh") && o["mesh"].is_string() ? o["mesh"].get<std::string>()
                                                                                      : "uvsphere";
      if (!parse_mesh_kind(mesh, &obj.mesh)) r.fail(at + "/mesh", "unknown mesh `" + mesh + "`");
      if (o.is_object()) {
        r.number(o, at, "tess", &obj.tess);
        r.vec3(o, at, "translate", &obj.translate);
        r.number(o, at, "scale", &obj.scale);
        r.number(o, at, "rotate_y", &obj.rotate_y_degrees);
        obj.outline = obj.mesh != MeshKind::Plane;
        r.boolean(o, at, "outline", &obj.outline);
        r.boolean(o, at, "smooth_hull", &obj.smooth_hull);
      }
      s.objects.push_back(obj);
    }
  }
  // The value rules apply once the file's own types are right (a wrong type keeps the default).
  std::vector<SceneProblem> problems = r.problems;
  if (problems.empty()) problems = validate_scene(s);
  for (const SceneProblem& p : problems) {
    // A value the file did not give (a default) is reported at the closest parent the file has.
    std::string pointer = p.pointer == "/size" && !j.contains("size") ? (j.contains("width") ? "/width" : "") : p.pointer;
    diags.error(display_path, doc.value_pos(pointer), p.message);
  }
  if (diags.has_errors()) {
    *error = diags.format();
    while (!error->empty() && error->back() == '\n') error->pop_back();
    return false;
  }
  *scene = s;
  return true;
}

bool parse_scene_json(const std::string& text, const Scene& base, Scene* scene, std::string* error) {
  return parse_scene_json(text, "scene.json", base, scene, error);
}

bool load_scene_json(const std::string& path, const Scene& base, Scene* scene, std::string* error) {
  std::string text;
  if (!read_file_text(path, &text)) {
    *error = path + ": error: cannot read the scene file";
    return false;
  }
  return parse_scene_json(text, path, base, scene, error);
}

}  // namespace toonc::render
