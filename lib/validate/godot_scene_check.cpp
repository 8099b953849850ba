#include "validate/godot_scene_check.h"

#include <regex>
#include <set>
#include <sstream>

namespace toonc {

std::vector<std::string> check_godot_scene(const EmittedFile& scene, const std::vector<EmittedFile>& files,
                                           const std::string& display) {
  std::vector<std::string> out;
  auto error = [&](int line, const std::string& message) {
    out.push_back(display + ":" + std::to_string(line) + ":1: error: " + message);
  };
  static const std::regex header(R"(^\[(gd_scene|ext_resource|sub_resource|node|connection)( [^\]]*)?\]$)");
  static const std::regex attr_id(R"re( id="([^"]+)")re");
  static const std::regex attr_path(R"re( path="([^"]+)")re");
  static const std::regex load_steps(R"(load_steps=(\d+))");
  static const std::regex reference(R"re((ExtResource|SubResource)\("([^"]+)"\))re");
  std::set<std::string> ext_ids, sub_ids;
  int resources = 0, roots = 0, declared_steps = -1, first_header_line = 0;
  std::istringstream in(scene.text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    std::smatch m;
    if (!line.empty() && line[0] == '[') {
      if (!std::regex_match(line, m, header)) {
        error(n, "malformed section header");
        continue;
      }
      std::string kind = m[1];
      if (!first_header_line) {
        first_header_line = n;
        if (kind != "gd_scene") error(n, "a scene must start with [gd_scene ...]");
        if (std::regex_search(line, m, load_steps)) declared_steps = std::stoi(m[1]);
        continue;
      }
      if (kind == "ext_resource" || kind == "sub_resource") {
        ++resources;
        if (!std::regex_search(line, m, attr_id)) {
          error(n, kind + " without an id");
          continue;
        }
        (kind == "ext_resource" ? ext_ids : sub_ids).insert(m[1]);
        std::smatch pm;
        if (kind == "ext_resource") {
          if (!std::regex_search(line, pm, attr_path)) {
            error(n, "ext_resource without a path");
            continue;
          }
          bool emitted = false;
          for (const auto& f : files) emitted = emitted || f.path == "godot/" + pm[1].str();
          if (!emitted) error(n, "ext_resource `" + pm[1].str() + "` is not emitted");
        }
      }
      if (kind == "node" && line.find(" parent=") == std::string::npos) ++roots;
      continue;
    }
    // A property line: every resource it names must be declared above.
    for (auto it = std::sregex_iterator(line.begin(), line.end(), reference); it != std::sregex_iterator(); ++it) {
      const std::set<std::string>& ids = (*it)[1] == "ExtResource" ? ext_ids : sub_ids;
      if (!ids.count((*it)[2])) error(n, (*it)[1].str() + " `" + (*it)[2].str() + "` is not declared above");
    }
  }
  if (!first_header_line) out.push_back(display + ": error: the scene is empty");
  if (roots != 1) error(first_header_line, "a scene needs exactly one root node (a [node] without parent), found " +
                                               std::to_string(roots));
  if (declared_steps >= 0 && declared_steps != resources + 1)
    error(first_header_line, "load_steps is " + std::to_string(declared_steps) + " but the scene has " +
                                 std::to_string(resources) + " resources (load_steps = resources + 1)");
  return out;
}

}  // namespace toonc
