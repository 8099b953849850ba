// A reader for Godot 4's text formats (.tscn scenes, .tres resources, project.godot), enough to
// prove a file well formed and its references sound without a Godot editor: sections
// `[tag key=value ...]`, `key = value` properties (values may span lines: arrays, dictionaries,
// strings), `;` comments, and the ExtResource("id") / SubResource("id") references inside values.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "diag/diagnostics.h"

namespace toonc::godot_engine {

struct TextProperty {
  std::string key;
  std::string value;  // the value's text as written (trimmed), e.g. `Color(1, 0, 0, 1)`
  int line = 0;
};

struct TextSection {
  std::string tag;                      // "gd_scene", "ext_resource", "node", "application", ...
  std::vector<TextProperty> attributes; // inside the brackets; string values unquoted
  std::vector<TextProperty> properties; // the lines below it
  int line = 0;

  const TextProperty* attribute(const std::string& key) const;
  const TextProperty* property(const std::string& key) const;
};

struct TextResource {
  std::vector<TextProperty> top;        // properties before the first section (project.godot)
  std::vector<TextSection> sections;
};

// Syntax only: unbalanced brackets or quotes, a line that is neither a section, a property nor a
// comment, a malformed section header. Errors go to `diags` at `path:line:col`.
bool parse_text_resource(const std::string& text, const std::string& path, TextResource* out, Diagnostics* diags);

// The ids named by ExtResource("…") / SubResource("…") in a value.
std::vector<std::string> resource_references(const std::string& value, const std::string& kind);

// Structure of a .tscn (`gd_scene`) or .tres (`gd_resource`): format=3, load_steps matching the
// resources, ext_resource/sub_resource with type and unique id, every reference declared, nodes
// with a name and type, one root, parents that exist, unique sibling names; a .tres has exactly
// one [resource]. Returns false when it found an error.
bool check_scene_or_resource(const TextResource& res, const std::string& path, Diagnostics* diags);

// project.godot: config_version=5 and an [application] section; a run/main_scene, when set, is
// a res:// path.
bool check_project_file(const TextResource& res, const std::string& path, Diagnostics* diags);

// A res:// (or relative, Godot 4 resolves those against the referring file's folder) path as a
// file on disk, or an empty string for a path of another scheme (uid://, user://).
std::string resolve_resource_path(const std::string& res_path, const std::string& project_root,
                                  const std::string& referring_file);

}  // namespace toonc::godot_engine
