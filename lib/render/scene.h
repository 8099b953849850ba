// What a test render shows: camera, lights, objects and image size. The GPU renderer and the CPU
// reference read the same Scene, so a comparison differs only in how the picture is computed.
// Scenes come from code (the two built-in scenes) or from a small JSON file (--scene).
#pragma once

#include <memory>

#include <string>
#include <vector>

#include "image/image.h"
#include "render/mesh.h"
#include "render/vecmath.h"

namespace toonc::render {

struct Camera {
  Vec3 eye{0, 0, 4};
  Vec3 target{0, 0, 0};
  Vec3 up{0, 1, 0};
  double fov_y_degrees = 40;
  double near_z = 0.1;
  double far_z = 100;
  // Depth 1 at the near plane and 0 at the far one, as Godot 4.3+ does: with a float depth
  // buffer this keeps precision at any distance (depth test greater-or-equal, cleared to 0).
  bool reversed_z = false;
};

struct Light {
  bool directional = true;
  Vec3 direction{0.5, 0.6, 0.8};  // world space, TOWARD the light (directional); normalized on use
  Vec3 position{0, 0, 0};         // world space (point and spot lights)
  Vec3 color{1, 1, 1};            // linear RGB radiance; may exceed 1 (HDR)
  double range = 5;               // point and spot lights: attenuation reaches 0 here
  // A spot light is a point light with Godot's SpotLight3D cone (docs/rendering.md, "Spot
  // lights"): spot_angle_degrees > 0 makes it one.
  double spot_angle_degrees = 0;    // the cone's half angle, (0, 90]; 0: not a spot
  double spot_attenuation = 1;      // Godot's spot_angle_attenuation: the cone edge's falloff exponent
  Vec3 spot_direction{0, -1, 0};    // world space, where the cone points (away from the light)
  bool spot() const { return !directional && spot_angle_degrees > 0; }
};

struct SceneObject {
  MeshKind mesh = MeshKind::UvSphere;
  int tess = 64;
  Vec3 translate{0, 0, 0};
  double scale = 1;       // uniform, so normal_matrix stays a rotation and outlines stay even
  double rotate_y_degrees = 0;
  bool outline = true;    // draw the outline pass for this object (a ground plane has none)
  bool smooth_hull = false;  // outline hull with averaged normals (closes hard-edge gaps)
  // A mesh loaded from a model file (lib/model, `--model`): drawn instead of `mesh` / `tess`.
  std::shared_ptr<const Mesh> model;
  std::string model_path;    // for messages
  // The model's own base texture, decoded (empty when its material names none or it does not
  // read): `render` and `sheet` draw it as the preset's base map (cli/render_setup.h).
  std::shared_ptr<const ImageRGBA8> model_base_texture;
};

// The triangles an object draws: its model's, or the procedural mesh of `mesh` and `tess`.
Mesh object_mesh(const SceneObject& object);
// The radius of a sphere about the object's origin that holds its mesh (object space, unscaled).
double object_bound(const SceneObject& object);

struct Scene {
  std::string name = "sphere";
  Camera camera;
  std::vector<Light> lights{Light{}};   // at most 4 reach the shader (Frame has 4 slots)
  std::vector<SceneObject> objects{SceneObject{}};
  int width = 128;
  int height = 128;
  Vec3 background{0.18, 0.18, 0.2};     // linear clear color

  Mat4 view() const { return look_at(camera.eye, camera.target, camera.up); }
  Mat4 projection() const;
  Mat4 model(const SceneObject& o) const;
};

// The lone unit sphere at the origin, seen from +Z, key light from the upper right.
Scene make_sphere_scene(int size);
// A sphere, a cube and a torus on a ground plane.
Scene make_objects_scene(int size);
// For the edge pass: two overlapping spheres, a cube, a ground plane seen at a low angle and a
// "boots touching" pair, two small spheres 0.02 apart (the study's week 3).
Scene make_edges_scene(int size);

// The value rules every scene obeys (docs/rendering.md, "Scene values"), however it was made:
// a scene file reports each at the value's position, the CLI as a usage error naming the flag.
struct SceneProblem {
  std::string pointer;  // JSON pointer of the value in a scene file, e.g. "/lights/1/range"
  std::string message;
};
std::vector<SceneProblem> validate_scene(const Scene& scene);

// The rules for one value each (an empty string when it is fine), shared by validate_scene and
// the CLI's flags.
std::string check_color(const Vec3& color);        // each component in [0, 65504], finite
std::string check_direction(const Vec3& direction); // finite, non-zero
std::string check_position(const Vec3& position);   // finite
std::string check_range(double range);              // point lights: finite, > 0
std::string check_spot_angle(double degrees);       // (0, 90]
std::string check_spot_attenuation(double exponent); // [0.01, 128]
std::string check_fov(double fov_y_degrees);        // [1, 170], as --fov
std::string check_scale(double scale);              // finite, > 0
std::string check_tess(MeshKind kind, int tess);    // within tess_range(kind)

// Reads a scene JSON (see docs/rendering.md for the fields); missing fields keep the defaults of
// `base`. Returns false on a bad file with *error set to its diagnostics, one
// `file:line:col: error: message` per line (positions in `display_path`).
bool load_scene_json(const std::string& path, const Scene& base, Scene* scene, std::string* error);
bool parse_scene_json(const std::string& text, const std::string& display_path, const Scene& base, Scene* scene,
                      std::string* error);
bool parse_scene_json(const std::string& text, const Scene& base, Scene* scene, std::string* error);  // "scene.json"

}  // namespace toonc::render
