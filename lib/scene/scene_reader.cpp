#include <fstream>
#include <sstream>

#include "io/file_io.h"
#include "preset/field_reader.h"
#include "scene/scene_model.h"

namespace toonc {
namespace {

class SceneReader : FieldReader {
 public:
  SceneReader(const JsonDocument& doc, Diagnostics& diags) : FieldReader(doc, diags) { root_name_ = "the scene"; }

  std::optional<SceneModel> read() {
    const json& root = doc_.root();
    if (!root.is_object()) {
      error("", "a scene must be a JSON object, got " + field_reader_detail::json_type_name(root));
      return std::nullopt;
    }
    SceneModel s = default_scene();
    s.source_file = doc_.file();
    check_keys(root, "", {"$schema", "description", "lights", "receives_shadows", "buffers", "godot_renderer",
                          "platform"});
    if (root.contains("$schema")) string_value(root, "", "$schema", "");
    if (root.contains("description")) string_value(root, "", "description", "");
    if (const json* l = section(root, "lights")) {
      check_keys(*l, "/lights", {"directional", "point", "spot"});
      s.directional_lights = integer(*l, "/lights", "directional", s.directional_lights, 0, 4);
      s.point_lights = integer(*l, "/lights", "point", s.point_lights, 0, 4);
      s.spot_lights = integer(*l, "/lights", "spot", s.spot_lights, 0, 4);
      if (s.total_lights() > 4) error("/lights", "the scene has " + std::to_string(s.total_lights()) +
                                                     " lights; toonc's shaders take at most 4");
      if (s.total_lights() == 0) error("/lights", "the scene has no light; a toon shader needs at least one");
    }
    s.receives_shadows = boolean(root, "", "receives_shadows", s.receives_shadows);
    if (const json* b = section(root, "buffers")) {
      check_keys(*b, "/buffers", {"depth", "normal"});
      s.depth_buffer = boolean(*b, "/buffers", "depth", s.depth_buffer);
      s.normal_buffer = boolean(*b, "/buffers", "normal", s.normal_buffer);
    }
    s.godot_renderer = static_cast<GodotRenderer>(
        choice(root, "", "godot_renderer", {"forward_plus", "mobile", "compatibility"}, 0));
    s.platform = static_cast<Platform>(choice(root, "", "platform", {"desktop", "mobile"}, 0));
    if (s.godot_renderer != GodotRenderer::ForwardPlus && s.normal_buffer && root.contains("buffers") &&
        root["buffers"].contains("normal")) {
      error("/buffers/normal", std::string("Godot's ") + godot_renderer_name(s.godot_renderer) +
                                   " renderer has no normal-roughness buffer (it is Forward+ only)");
    }
    if (s.godot_renderer != GodotRenderer::ForwardPlus) s.normal_buffer = false;
    if (diags_.has_errors()) return std::nullopt;
    return s;
  }
};

}  // namespace

const char* godot_renderer_name(GodotRenderer r) {
  switch (r) {
    case GodotRenderer::ForwardPlus: return "forward_plus";
    case GodotRenderer::Mobile: return "mobile";
    case GodotRenderer::Compatibility: return "compatibility";
  }
  return "?";
}

SceneModel default_scene() { return SceneModel{}; }

std::optional<SceneModel> read_scene_text(const std::string& text, const std::string& display_path,
                                          Diagnostics& diags) {
  JsonDocument doc;
  if (!doc.parse(text, display_path, diags)) return std::nullopt;
  SceneReader reader(doc, diags);
  return reader.read();
}

std::optional<SceneModel> read_scene_file(const std::string& path, Diagnostics& diags) {
  CheckedRead file = read_checked_file(path, {kMaxDocumentBytes, "", "the scene file"});
  if (!file.ok) {
    diags.error(path, {}, file.error);
    return std::nullopt;
  }
  return read_scene_text(file.bytes, path, diags);
}

}  // namespace toonc
