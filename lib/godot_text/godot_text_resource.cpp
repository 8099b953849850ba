#include "godot_text/godot_text_resource.h"

#include <cctype>
#include <filesystem>
#include <map>
#include <regex>
#include <set>

namespace toonc::godot_engine {
namespace {

struct Cursor {
  const std::string& s;
  size_t i = 0;
  int line = 1;
  size_t line_start = 0;

  bool end() const { return i >= s.size(); }
  char peek() const { return i < s.size() ? s[i] : '\0'; }
  void advance() {
    if (s[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
    ++i;
  }
  int col() const { return static_cast<int>(i - line_start) + 1; }
};

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return {};
  size_t b = s.find_last_not_of(" \t\r\n");
  return s.substr(a, b - a + 1);
}

// Scans one value from c.i: strings, and (), [], {} nested to any depth, across lines. Stops at
// the end of the line at depth 0, or also at a space / ']' at depth 0 when `in_header`.
// Returns false (with a diagnostic) on an unbalanced or unterminated value.
bool scan_value(Cursor& c, bool in_header, const std::string& path, Diagnostics* diags) {
  std::vector<std::pair<char, SourcePos>> open;
  while (!c.end()) {
    char ch = c.peek();
    if (open.empty()) {
      if (ch == '\n') return true;
      if (in_header && (ch == ' ' || ch == '\t' || ch == ']')) return true;
    }
    if (ch == '"') {
      SourcePos at{c.line, c.col()};
      c.advance();
      while (!c.end() && c.peek() != '"') {
        if (c.peek() == '\\') c.advance();
        if (!c.end()) c.advance();
      }
      if (c.end()) {
        diags->error(path, at, "unterminated string");
        return false;
      }
      c.advance();
      continue;
    }
    if (ch == '(' || ch == '[' || ch == '{') {
      open.push_back({ch == '(' ? ')' : ch == '[' ? ']' : '}', {c.line, c.col()}});
    } else if (ch == ')' || ch == ']' || ch == '}') {
      if (open.empty() || open.back().first != ch) {
        diags->error(path, {c.line, c.col()},
                     std::string("unexpected `") + ch + "`" +
                         (open.empty() ? "" : std::string(", expected `") + open.back().first + "`"));
        return false;
      }
      open.pop_back();
    }
    c.advance();
  }
  if (!open.empty()) {
    diags->error(path, open.back().second, std::string("`") + open.back().first + "` never closes this bracket");
    return false;
  }
  return true;
}

bool is_key_char(char ch) {
  return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '/' || ch == '.' || ch == '-' ||
         ch == ':' || ch == '@';
}

std::string unquote(const std::string& v) {
  if (v.size() >= 2 && v.front() == '"' && v.back() == '"') return v.substr(1, v.size() - 2);
  return v;
}

}  // namespace

const TextProperty* TextSection::attribute(const std::string& key) const {
  for (const auto& a : attributes)
    if (a.key == key) return &a;
  return nullptr;
}

const TextProperty* TextSection::property(const std::string& key) const {
  for (const auto& p : properties)
    if (p.key == key) return &p;
  return nullptr;
}

bool parse_text_resource(const std::string& text, const std::string& path, TextResource* out, Diagnostics* diags) {
  int before = diags->error_count();
  Cursor c{text};
  TextSection* current = nullptr;
  while (!c.end()) {
    // one logical line
    while (!c.end() && (c.peek() == ' ' || c.peek() == '\t' || c.peek() == '\r')) c.advance();
    if (c.end()) break;
    char ch = c.peek();
    if (ch == '\n') {
      c.advance();
      continue;
    }
    if (ch == ';' || ch == '#') {  // comment
      while (!c.end() && c.peek() != '\n') c.advance();
      continue;
    }
    if (ch == '[') {
      TextSection sec;
      sec.line = c.line;
      c.advance();
      size_t t0 = c.i;
      while (!c.end() && (std::isalnum(static_cast<unsigned char>(c.peek())) || c.peek() == '_')) c.advance();
      sec.tag = text.substr(t0, c.i - t0);
      if (sec.tag.empty()) {
        diags->error(path, {c.line, c.col()}, "a section header needs a name after `[`");
        while (!c.end() && c.peek() != '\n') c.advance();
        continue;
      }
      bool ok = true;
      for (;;) {
        while (!c.end() && (c.peek() == ' ' || c.peek() == '\t')) c.advance();
        if (c.end() || c.peek() == '\n') {
          diags->error(path, {sec.line, 1}, "section header `[" + sec.tag + "` has no closing `]`");
          ok = false;
          break;
        }
        if (c.peek() == ']') {
          c.advance();
          break;
        }
        int aline = c.line, acol = c.col();
        size_t k0 = c.i;
        while (!c.end() && is_key_char(c.peek())) c.advance();
        std::string key = text.substr(k0, c.i - k0);
        if (key.empty() || c.peek() != '=') {
          diags->error(path, {aline, acol}, "expected `key=value` in section header `[" + sec.tag + "`");
          ok = false;
          break;
        }
        c.advance();
        size_t v0 = c.i;
        if (!scan_value(c, true, path, diags)) {
          ok = false;
          break;
        }
        std::string value = trim(text.substr(v0, c.i - v0));
        if (value.empty()) {
          diags->error(path, {aline, acol}, "attribute `" + key + "` has no value");
          ok = false;
          break;
        }
        sec.attributes.push_back({key, unquote(value), aline});
      }
      // nothing but a comment may follow on the line
      while (!c.end() && (c.peek() == ' ' || c.peek() == '\t' || c.peek() == '\r')) c.advance();
      if (ok && !c.end() && c.peek() != '\n' && c.peek() != ';') {
        diags->error(path, {c.line, c.col()}, "unexpected text after the section header");
      }
      while (!c.end() && c.peek() != '\n') c.advance();
      out->sections.push_back(std::move(sec));
      current = &out->sections.back();
      continue;
    }
    // key = value
    int pline = c.line, pcol = c.col();
    std::string key;
    if (ch == '"') {
      size_t k0 = c.i;
      if (!scan_value(c, true, path, diags)) break;
      key = unquote(text.substr(k0, c.i - k0));
    } else {
      size_t k0 = c.i;
      while (!c.end() && is_key_char(c.peek())) c.advance();
      key = text.substr(k0, c.i - k0);
    }
    while (!c.end() && (c.peek() == ' ' || c.peek() == '\t')) c.advance();
    if (key.empty() || c.peek() != '=') {
      diags->error(path, {pline, pcol}, "expected a `[section]`, a `key = value` line or a `;` comment");
      while (!c.end() && c.peek() != '\n') c.advance();
      continue;
    }
    c.advance();
    size_t v0 = c.i;
    if (!scan_value(c, false, path, diags)) break;
    std::string value = trim(text.substr(v0, c.i - v0));
    if (value.empty()) diags->error(path, {pline, pcol}, "property `" + key + "` has no value");
    TextProperty prop{key, value, pline};
    if (current) current->properties.push_back(std::move(prop));
    else out->top.push_back(std::move(prop));
  }
  return diags->error_count() == before;
}

std::vector<std::string> resource_references(const std::string& value, const std::string& kind) {
  std::vector<std::string> ids;
  std::regex re("\\b" + kind + "\\(\\s*\"([^\"]*)\"\\s*\\)");
  for (auto it = std::sregex_iterator(value.begin(), value.end(), re); it != std::sregex_iterator(); ++it)
    ids.push_back((*it)[1]);
  return ids;
}

bool check_scene_or_resource(const TextResource& res, const std::string& path, Diagnostics* diags) {
  int before = diags->error_count();
  if (res.sections.empty() || (res.sections[0].tag != "gd_scene" && res.sections[0].tag != "gd_resource")) {
    diags->error(path, {1, 1}, "the first section must be [gd_scene ...] or [gd_resource ...]");
    return false;
  }
  const TextSection& head = res.sections[0];
  const bool scene = head.tag == "gd_scene";
  const TextProperty* format = head.attribute("format");
  if (!format || format->value != "3") diags->error(path, {head.line, 1}, "Godot 4 text resources have format=3");
  if (!scene && !head.attribute("type")) diags->error(path, {head.line, 1}, "[gd_resource] needs a type");
  std::set<std::string> ext_ids, sub_ids;
  int ext = 0, sub = 0, resources = 0;
  std::map<std::string, std::set<std::string>> children;  // parent path -> names
  std::set<std::string> node_paths;
  bool have_root = false;
  for (size_t i = 1; i < res.sections.size(); ++i) {
    const TextSection& s = res.sections[i];
    SourcePos at{s.line, 1};
    auto need = [&](const char* key) {
      const TextProperty* a = s.attribute(key);
      if (!a || a->value.empty()) diags->error(path, at, "[" + s.tag + "] needs " + key);
      return a;
    };
    if (s.tag == "gd_scene" || s.tag == "gd_resource") {
      diags->error(path, at, "a second [" + s.tag + "] header");
    } else if (s.tag == "ext_resource") {
      ++ext;
      need("type");
      need("path");
      if (const TextProperty* id = need("id"); id && !ext_ids.insert(id->value).second)
        diags->error(path, at, "ext_resource id \"" + id->value + "\" is used twice");
    } else if (s.tag == "sub_resource") {
      ++sub;
      need("type");
      if (const TextProperty* id = need("id"); id && !sub_ids.insert(id->value).second)
        diags->error(path, at, "sub_resource id \"" + id->value + "\" is used twice");
    } else if (s.tag == "resource") {
      ++resources;
      if (scene) diags->error(path, at, "a scene has no [resource] section");
    } else if (s.tag == "node") {
      if (!scene) diags->error(path, at, "a .tres has no [node] sections");
      const TextProperty* name = need("name");
      const TextProperty* parent = s.attribute("parent");
      if (!parent) {
        if (have_root) diags->error(path, at, "a second root node (every node after the first needs a parent)");
        if (!s.attribute("type") && !s.attribute("instance")) diags->error(path, at, "the root node needs a type");
        have_root = true;
        if (name) node_paths.insert(".");
      } else {
        if (!s.attribute("type") && !s.attribute("instance") && !s.attribute("instance_placeholder"))
          diags->error(path, at, "node needs a type (or an instance)");
        if (!node_paths.count(parent->value))
          diags->error(path, at, "parent \"" + parent->value + "\" is not a node declared above");
        if (name) {
          if (!children[parent->value].insert(name->value).second)
            diags->error(path, at, "two children of \"" + parent->value + "\" are named \"" + name->value + "\"");
          node_paths.insert(parent->value == "." ? name->value : parent->value + "/" + name->value);
        }
      }
    } else if (s.tag != "connection" && s.tag != "editable") {
      diags->error(path, at, "unknown section [" + s.tag + "] in a " + (scene ? ".tscn" : ".tres"));
    }
    // references, in attributes and properties alike
    std::vector<const TextProperty*> values;
    for (const auto& a : s.attributes) values.push_back(&a);
    for (const auto& p : s.properties) values.push_back(&p);
    for (const TextProperty* v : values) {
      for (const auto& id : resource_references(v->value, "ExtResource"))
        if (!ext_ids.count(id)) diags->error(path, {v->line, 1}, "ExtResource(\"" + id + "\") is not declared above");
      for (const auto& id : resource_references(v->value, "SubResource"))
        if (!sub_ids.count(id)) diags->error(path, {v->line, 1}, "SubResource(\"" + id + "\") is not declared above");
    }
  }
  if (!scene && resources != 1) diags->error(path, {head.line, 1}, "a .tres has exactly one [resource] section");
  if (scene && !have_root) diags->error(path, {head.line, 1}, "the scene has no root node");
  if (const TextProperty* steps = head.attribute("load_steps")) {
    if (steps->value != std::to_string(ext + sub + 1))
      diags->error(path, {head.line, 1},
                   "load_steps=" + steps->value + " but the file has " + std::to_string(ext) + " ext_resource and " +
                       std::to_string(sub) + " sub_resource sections (load_steps is their sum + 1)");
  }
  return diags->error_count() == before;
}

bool check_project_file(const TextResource& res, const std::string& path, Diagnostics* diags) {
  int before = diags->error_count();
  bool version = false;
  for (const auto& p : res.top)
    if (p.key == "config_version") version = p.value == "5";
  if (!version) diags->error(path, {1, 1}, "a Godot 4 project.godot starts with config_version=5");
  const TextSection* app = nullptr;
  for (const auto& s : res.sections) {
    if (!s.attributes.empty()) diags->error(path, {s.line, 1}, "project.godot sections have no attributes");
    if (s.tag == "application") app = &s;
  }
  if (!app) {
    diags->error(path, {1, 1}, "project.godot has no [application] section");
  } else if (const TextProperty* main = app->property("run/main_scene")) {
    std::string v = unquote(main->value);
    if (v.rfind("res://", 0) != 0 && v.rfind("uid://", 0) != 0)
      diags->error(path, {main->line, 1}, "run/main_scene must be a res:// path");
  }
  return diags->error_count() == before;
}

std::string resolve_resource_path(const std::string& res_path, const std::string& project_root,
                                  const std::string& referring_file) {
  namespace fs = std::filesystem;
  if (res_path.rfind("res://", 0) == 0) return (fs::path(project_root) / res_path.substr(6)).lexically_normal().string();
  if (res_path.find("://") != std::string::npos) return {};
  return (fs::path(referring_file).parent_path() / res_path).lexically_normal().string();
}

}  // namespace toonc::godot_engine
