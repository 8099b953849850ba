// The scene model: what the scene a shader will run in has (lights, received shadows,
// screen-space buffers, Godot renderer, platform). The plan uses it to leave out code the scene
// can never run. Without a scene file toonc assumes default_scene() (docs/scene.md).
#pragma once

#include <optional>
#include <string>

#include "diag/diagnostics.h"

namespace toonc {

enum class GodotRenderer { ForwardPlus, Mobile, Compatibility };
enum class Platform { Desktop, Mobile };

struct SceneModel {
  std::string source_file;   // empty for the default scene
  int directional_lights = 1;
  int point_lights = 3;      // omni lights
  int spot_lights = 0;       // lit like point lights by the GLSL/HLSL host (no cone yet)
  bool receives_shadows = true;
  bool depth_buffer = true;
  bool normal_buffer = true;
  GodotRenderer godot_renderer = GodotRenderer::ForwardPlus;
  Platform platform = Platform::Desktop;

  int total_lights() const { return directional_lights + point_lights + spot_lights; }
};

// The scene assumed without --scene: one directional key light, up to three point lights,
// received shadows, depth and normal buffers, Godot Forward+, desktop.
SceneModel default_scene();

std::optional<SceneModel> read_scene_text(const std::string& text, const std::string& display_path,
                                          Diagnostics& diags);
std::optional<SceneModel> read_scene_file(const std::string& path, Diagnostics& diags);

const char* godot_renderer_name(GodotRenderer r);

}  // namespace toonc
