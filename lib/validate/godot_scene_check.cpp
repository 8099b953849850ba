#include "validate/godot_scene_check.h"

#include <filesystem>
#include <regex>
#include <sstream>

#include "godot_text/godot_text_resource.h"

namespace toonc {

std::vector<std::string> check_godot_material(const EmittedFile& tres, const std::vector<EmittedFile>& files,
                                              const std::vector<BinaryFile>& binaries, const std::string& display) {
  std::vector<std::string> out;
  static const std::regex header(R"(^\[(gd_resource|ext_resource|sub_resource|resource)( [^\]]*)?\]$)");
  static const std::regex ext_path(R"re(path="([^"]+)")re");
  std::istringstream in(tres.text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] != '[') continue;
    if (!std::regex_match(line, header)) {
      out.push_back(display + ":" + std::to_string(n) + ":1: error: malformed resource header");
      continue;
    }
    std::smatch m;
    if (line.rfind("[ext_resource", 0) == 0 && std::regex_search(line, m, ext_path)) {
      std::string target = std::filesystem::path("godot/" + m[1].str()).lexically_normal().generic_string();
      bool found = false;
      for (const auto& f : files) found = found || f.path == target;
      for (const auto& b : binaries) found = found || b.path == target;  // textures/, beside godot/
      if (!found) out.push_back(display + ":" + std::to_string(n) + ":1: error: ext_resource `" + m[1].str() + "` is not emitted");
    }
  }
  return out;
}

std::vector<std::string> check_godot_scene(const EmittedFile& scene, const std::vector<EmittedFile>& files,
                                           const std::string& display) {
  namespace ge = godot_engine;
  Diagnostics diags;
  ge::TextResource res;
  // Godot's text format, read by toonc's own reader: syntax, then the scene's structure (format 3,
  // load_steps, declared ids, one root node, ...).
  if (ge::parse_text_resource(scene.text, display, &res, &diags)) {
    ge::check_scene_or_resource(res, display, &diags);
    if (res.sections.empty() || res.sections[0].tag != "gd_scene")
      diags.error(display, {1, 1}, "a scene must start with [gd_scene ...]");
    for (const auto& s : res.sections) {
      if (s.tag != "ext_resource") continue;
      const ge::TextProperty* path = s.attribute("path");
      bool emitted = false;
      for (const auto& f : files) emitted = emitted || (path && f.path == "godot/" + path->value);
      if (!emitted) diags.error(display, {s.line, 1}, "ext_resource `" + (path ? path->value : "?") + "` is not emitted");
    }
  }
  std::vector<std::string> out;
  for (const auto& d : diags.all()) {
    std::string where = d.pos.line > 0 ? ":" + std::to_string(d.pos.line) + ":" + std::to_string(std::max(d.pos.col, 1)) : "";
    out.push_back(d.file + where + ": error: " + d.message);
  }
  return out;
}

}  // namespace toonc
