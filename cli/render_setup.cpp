#include "render_setup.h"

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "exit_codes.h"
#include "model/model.h"
#include "style/supersampling.h"

namespace toonc::cli {

void add_scene_options(CLI::App* cmd, SceneArgs& a) {
  cmd->add_option("--scene", a.scene, "Scene: sphere, objects, edges, or a scene JSON file")->capture_default_str();
  auto given = [&a](const auto&) { a.mesh_or_tess_given = true; };
  cmd->add_option("--mesh", a.mesh, "Mesh of the lone-sphere scene's object")
      ->check(CLI::IsMember({"uvsphere", "icosphere", "torus", "cube", "plane"}))
      ->capture_default_str()
      ->each(given);
  auto tess_given = [&a](const auto&) { a.tess_given = true; };
  cmd->add_option("--tess", a.tess,
                  "Tessellation (uvsphere/torus: segments 3..4096; icosphere: subdivisions 0..7; cube: 1..256; plane: "
                  "1..1024)")
      ->capture_default_str()
      ->each(given)
      ->each(tess_given);
  cmd->add_option("--size", a.size, "Image width and height in pixels")->check(CLI::Range(1, 8192))->capture_default_str();
  cmd->add_option("--eye", a.eye, "Camera position x y z (looks at the scene's target)")->expected(3);
  cmd->add_option("--fov", a.fov, "Vertical field of view in degrees")->check(CLI::Range(1.0, 170.0));
  cmd->add_option("--light-dir", a.light_dir, "Key light direction x y z (toward the light, world space)")->expected(3);
  cmd->add_option("--light-color", a.light_color, "Key light color r g b (linear; HDR allowed)")->expected(3);
  cmd->add_option("--point-light", a.point_lights, "Extra point light x,y,z,r,g,b,range (repeatable)");
  cmd->add_option("--spot-light", a.spot_lights,
                  "Extra spot light x,y,z,dx,dy,dz,r,g,b,range,angle[,angle_attenuation] (Godot's SpotLight3D cone: "
                  "d = where it points, angle = half angle in degrees; repeatable)");
  cmd->add_option("--model", a.model,
                  "Model file (glTF, OBJ, Collada, FBX, .blend, ...: what assimp reads) drawn instead of the sphere "
                  "scene's sphere, fitted into the unit sphere (docs/models.md)");
  cmd->add_flag("--preset-base-map", a.preset_base_map,
                "With --model: keep the preset's own base map (or none) instead of drawing the model's base texture "
                "as the base map");
}

bool use_model(const std::string& path, render::SceneObject* object, int* exit_code, bool quiet) {
  auto m = std::make_shared<model::Model>();
  std::string error;
  if (!model::load_model(path, m.get(), &error)) {
    std::cerr << "toonc: error: " << error << "\n";
    *exit_code = kBadPreset;
    return false;
  }
  if (!quiet) std::cerr << "model: " << model::describe(*m) << "\n";
  // The mesh and the base texture share the Model's lifetime.
  object->model = std::shared_ptr<const render::Mesh>(m, &m->mesh);
  object->model_path = path;
  object->model_base_texture =
      m->base_texture.image.empty() ? nullptr : std::shared_ptr<const ImageRGBA8>(m, &m->base_texture.image);
  return true;
}

namespace {

// Numbers separated by commas; false when one is not a number.
bool parse_numbers(const std::string& text, std::vector<double>* v) {
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      v->push_back(std::stod(item));
    } catch (...) {
      return false;
    }
  }
  return true;
}

// The flag that set the value at a scene pointer (validate_scene's problems), for usage errors.
std::string flag_for(const std::string& pointer, const render::Scene& scene) {
  if (pointer.rfind("/lights/0/direction", 0) == 0) return "--light-dir";
  if (pointer.rfind("/lights/0/color", 0) == 0) return "--light-color";
  if (pointer.rfind("/lights/", 0) == 0) {
    size_t index = std::strtoul(pointer.c_str() + 8, nullptr, 10);
    return index < scene.lights.size() && scene.lights[index].spot() ? "--spot-light" : "--point-light";
  }
  if (pointer == "/camera/fov_y") return "--fov";
  if (pointer.rfind("/camera/", 0) == 0) return "--eye";
  if (pointer.rfind("/objects/0/tess", 0) == 0) return "--tess";
  if (pointer == "/size") return "--size";
  return "--scene";
}

}  // namespace

bool make_scene(const SceneArgs& a, render::Scene* scene, std::string* error, bool* bad_file) {
  *bad_file = false;
  if (!a.model.empty() && (a.scene != "sphere" || a.mesh_or_tess_given)) {
    *error = "--model replaces the built-in sphere scene's sphere; it does not combine with --scene, --mesh or --tess";
    return false;
  }
  if (a.mesh_or_tess_given && a.scene != "sphere") {
    *error = "--mesh and --tess shape the built-in sphere scene; set `mesh` and `tess` per object in a scene file";
    return false;
  }
  render::Scene s;
  bool from_file = false;
  if (a.scene == "sphere") {
    s = render::make_sphere_scene(a.size);
  } else if (a.scene == "objects") {
    s = render::make_objects_scene(a.size);
  } else if (a.scene == "edges") {
    s = render::make_edges_scene(a.size);
  } else {
    if (!render::load_scene_json(a.scene, render::make_sphere_scene(a.size), &s, error)) {
      *bad_file = true;  // *error holds the file's positioned diagnostics
      return false;
    }
    from_file = true;
  }
  if (a.scene == "sphere") {
    render::MeshKind kind;
    render::parse_mesh_kind(a.mesh, &kind);
    s.objects[0].mesh = kind;
    // Without --tess an icosphere gets level 5 (20480 triangles, about the default uvsphere's).
    s.objects[0].tess = kind == render::MeshKind::IcoSphere && !a.tess_given ? 5 : a.tess;
  }
  if (!from_file) s.width = s.height = a.size;
  if (a.eye.size() == 3) s.camera.eye = {a.eye[0], a.eye[1], a.eye[2]};
  if (a.fov > 0) s.camera.fov_y_degrees = a.fov;
  if (s.lights.empty()) s.lights.push_back(render::Light{});
  if (a.light_dir.size() == 3) s.lights[0].direction = {a.light_dir[0], a.light_dir[1], a.light_dir[2]};
  if (a.light_color.size() == 3) s.lights[0].color = {a.light_color[0], a.light_color[1], a.light_color[2]};
  for (const std::string& text : a.point_lights) {
    std::vector<double> v;
    if (!parse_numbers(text, &v) || v.size() != 7) {
      *error = "--point-light wants 7 numbers x,y,z,r,g,b,range";
      return false;
    }
    render::Light l;
    l.directional = false;
    l.position = {v[0], v[1], v[2]};
    l.color = {v[3], v[4], v[5]};
    l.range = v[6];
    s.lights.push_back(l);
  }
  for (const std::string& text : a.spot_lights) {
    std::vector<double> v;
    if (!parse_numbers(text, &v) || (v.size() != 11 && v.size() != 12)) {
      *error = "--spot-light wants 11 or 12 numbers x,y,z,dx,dy,dz,r,g,b,range,angle[,angle_attenuation]";
      return false;
    }
    render::Light l;
    l.directional = false;
    l.position = {v[0], v[1], v[2]};
    l.spot_direction = {v[3], v[4], v[5]};
    l.color = {v[6], v[7], v[8]};
    l.range = v[9];
    l.spot_angle_degrees = v[10];
    if (v.size() == 12) l.spot_attenuation = v[11];
    // An angle of 0 would make a plain point light of it: refused like any other bad value.
    std::string bad = render::check_spot_angle(l.spot_angle_degrees);
    if (!bad.empty()) {
      *error = "--spot-light: " + bad;
      return false;
    }
    s.lights.push_back(l);
  }
  // The scene file's values were checked where they stand; what is wrong now came from a flag.
  std::vector<render::SceneProblem> problems = render::validate_scene(s);
  if (!problems.empty()) {
    *error = flag_for(problems[0].pointer, s) + ": " + problems[0].message;
    return false;
  }
  *scene = s;
  return true;
}

PlanOptions plan_for_render_scene(const render::Scene& scene) {
  PlanOptions plan;
  int spots = 0;
  for (const render::Light& l : scene.lights) spots += l.spot() ? 1 : 0;
  if (spots == 0) return plan;
  plan.scene.spot_lights = std::min(spots, 3);
  plan.scene.point_lights = std::max(0, plan.scene.point_lights - plan.scene.spot_lights);  // 4 lights in all
  return plan;
}

std::unique_ptr<render::Renderer> open_renderer(const std::string& device, int* exit_code) {
  render::RenderError error;
  auto renderer = render::Renderer::create(device, &error);
  if (!renderer) {
    std::cerr << "toonc: error: " << error.message << "\n";
    *exit_code = error.kind == render::RenderErrorKind::EnvironmentMissing ? kEnvironmentMissing : kInternalError;
  }
  return renderer;
}

namespace {

// Prints a compile's diagnostics; false with *exit_code set unless it read and validated cleanly.
bool report_compile(const std::string& preset, const BuildResult& result, int* exit_code) {
  if (!result.diagnostics.all().empty()) std::cerr << result.diagnostics.format();
  if (!result.preset_ok) {
    *exit_code = kBadPreset;
    return false;
  }
  if (!result.shaders_ok) {
    std::cerr << "toonc: error: " << preset << ": emitted shaders did not validate\n";
    *exit_code = kValidationFailed;
    return false;
  }
  return true;
}

// `image` as the style's base map, in place of any the preset names: a whole map of the defaults
// (linear, mipmaps, repeat, no uv transform), since the preset's settings were for its own texture.
bool use_as_base_map(const ImageRGBA8& image, const std::string& name, StyleModel* style, std::string* error) {
  TextureMap map;
  if (!encode_png(image, &map.png, error)) return false;
  map.present = true;
  map.texture_path = map.resolved_path = name;
  map.width = image.width;
  map.height = image.height;
  style->maps.base = std::move(map);
  return true;
}

}  // namespace

bool compile_validated(const std::string& preset, const BuildOptions& options, BuildResult* result, int* exit_code) {
  *result = compile_preset_file(preset, options);
  return report_compile(preset, *result, exit_code);
}

bool compile_for_render(const std::string& preset, BuildResult* result, int* exit_code, const PlanOptions& plan,
                        bool measure_cost, const render::SceneObject* model_object, int edge_supersampling) {
  BuildOptions options;
  // WGSL too: `--target wgsl` draws it (text only here; Tint compiles it in the browser).
  options.targets = {Target::Glsl, Target::Hlsl, Target::Wgsl};
  options.plan = plan;
  options.measure_cost = measure_cost;
  const bool textured_model = model_object && model_object->model_base_texture;
  if (!textured_model && edge_supersampling == 1) return compile_validated(preset, options, result, exit_code);
  BuildResult read = read_preset_only(preset, options);
  if (!read.preset_ok) return report_compile(preset, read, exit_code);
  std::string error;
  if (textured_model && !use_as_base_map(*model_object->model_base_texture, model_object->model_path, &read.style, &error)) {
    std::cerr << "toonc: error: " << model_object->model_path << ": its base texture: " << error << "\n";
    *exit_code = kInternalError;
    return false;
  }
  if (read.style.edges.has_pass()) scale_for_supersampling(&read.style, edge_supersampling);
  *result = compile_style(read.style, preset, options);
  return report_compile(preset, *result, exit_code);
}

int render_error_exit_code(const render::RenderError& error) {
  switch (error.kind) {
    case render::RenderErrorKind::EnvironmentMissing: return kEnvironmentMissing;
    case render::RenderErrorKind::Unsupported: return kUsageError;
    case render::RenderErrorKind::BadInput: return kValidationFailed;
    default: return kInternalError;
  }
}

Target parse_render_target(const std::string& name) { return name == "hlsl" ? Target::Hlsl : Target::Glsl; }

}  // namespace toonc::cli
