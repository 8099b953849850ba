#include "validate/godot_lint.h"

#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "validate/glslang_compiler.h"

namespace toonc {
namespace {

enum class Scope { Helper, Vertex, Fragment, Light };

// Godot 4 spatial built-ins that exist only in some stage functions.
const std::map<std::string, std::set<Scope>>& stage_builtins() {
  static const std::map<std::string, std::set<Scope>> m = {
      {"POSITION", {Scope::Vertex}},
      {"MODELVIEW_MATRIX", {Scope::Vertex}},
      {"MODELVIEW_NORMAL_MATRIX", {Scope::Vertex}},
      {"VERTEX_ID", {Scope::Vertex}},
      {"INSTANCE_ID", {Scope::Vertex}},
      {"INSTANCE_CUSTOM", {Scope::Vertex}},
      {"CUSTOM0", {Scope::Vertex}},
      {"POINT_SIZE", {Scope::Vertex}},
      {"EMISSION", {Scope::Fragment}},
      {"NORMAL_MAP", {Scope::Fragment}},
      {"NORMAL_MAP_DEPTH", {Scope::Fragment}},
      {"DEPTH", {Scope::Fragment}},
      {"FRONT_FACING", {Scope::Fragment}},
      {"LIGHT", {Scope::Light}},
      {"LIGHT_COLOR", {Scope::Light}},
      {"LIGHT_IS_DIRECTIONAL", {Scope::Light}},
      {"ATTENUATION", {Scope::Light}},
      {"DIFFUSE_LIGHT", {Scope::Light}},
      {"SPECULAR_LIGHT", {Scope::Light}},
      {"SPECULAR_AMOUNT", {Scope::Light}},
      {"VERTEX", {Scope::Vertex, Scope::Fragment, Scope::Light}},
      {"NORMAL", {Scope::Vertex, Scope::Fragment, Scope::Light}},
      {"VIEW", {Scope::Fragment, Scope::Light}},
      {"ALBEDO", {Scope::Fragment, Scope::Light}},
      {"ALPHA", {Scope::Fragment, Scope::Light}},
      {"FRAGCOORD", {Scope::Fragment, Scope::Light}},
      {"SCREEN_UV", {Scope::Fragment, Scope::Light}},
      {"UV", {Scope::Vertex, Scope::Fragment, Scope::Light}},
      {"PROJECTION_MATRIX", {Scope::Vertex, Scope::Fragment, Scope::Light}},
      {"INV_PROJECTION_MATRIX", {Scope::Vertex, Scope::Fragment, Scope::Light}},
      {"VIEW_MATRIX", {Scope::Vertex, Scope::Fragment, Scope::Light}},
      {"VIEWPORT_SIZE", {Scope::Vertex, Scope::Fragment, Scope::Light}},
      {"TIME", {Scope::Vertex, Scope::Fragment, Scope::Light}},
      {"PI", {Scope::Vertex, Scope::Fragment, Scope::Light}},
  };
  return m;
}

const char* scope_name(Scope s) {
  switch (s) {
    case Scope::Vertex: return "vertex()";
    case Scope::Fragment: return "fragment()";
    case Scope::Light: return "light()";
    case Scope::Helper: return "a helper function";
  }
  return "?";
}

const std::set<std::string>& known_render_modes() {
  static const std::set<std::string> s = {
      "blend_mix", "blend_add", "blend_sub", "blend_mul", "depth_draw_opaque", "depth_draw_always",
      "depth_draw_never", "depth_prepass_alpha", "depth_test_disabled", "cull_back", "cull_front",
      "cull_disabled", "unshaded", "wireframe", "diffuse_burley", "diffuse_lambert", "diffuse_lambert_wrap",
      "diffuse_toon", "specular_schlick_ggx", "specular_toon", "specular_disabled", "skip_vertex_transform",
      "world_vertex_coords", "ensure_correct_normals", "shadows_disabled", "ambient_light_disabled",
      "shadow_to_opacity", "vertex_lighting", "particle_trails", "alpha_to_coverage", "fog_disabled"};
  return s;
}

struct Function {
  Scope scope;
  int first_line, last_line;  // 1-based, inclusive: the signature line to the closing brace
};

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string l;
  while (std::getline(in, l)) lines.push_back(l);
  return lines;
}

std::string strip_comment(const std::string& line) {
  auto c = line.find("//");
  return c == std::string::npos ? line : line.substr(0, c);
}

// Top-level functions, found by their signature at brace depth 0 and followed to the brace
// that closes them.
std::vector<Function> find_functions(const std::vector<std::string>& lines) {
  static const std::regex sig(R"(^[A-Za-z_][A-Za-z0-9_]*\s+([A-Za-z_][A-Za-z0-9_]*)\s*\()");
  std::vector<Function> out;
  int depth = 0;
  bool open = false;
  for (size_t i = 0; i < lines.size(); ++i) {
    std::string code = strip_comment(lines[i]);
    std::smatch m;
    if (depth == 0 && !open && std::regex_search(code, m, sig) && code.find('{') != std::string::npos) {
      std::string name = m[1];
      Scope scope = name == "vertex" ? Scope::Vertex : name == "fragment" ? Scope::Fragment
                    : name == "light"  ? Scope::Light : Scope::Helper;
      out.push_back({scope, static_cast<int>(i + 1), static_cast<int>(i + 1)});
      open = true;
    }
    for (char c : code) depth += c == '{' ? 1 : c == '}' ? -1 : 0;
    if (open && depth == 0) {
      out.back().last_line = static_cast<int>(i + 1);
      open = false;
    }
  }
  return out;
}

void check_builtins(const std::vector<std::string>& lines, const std::vector<Function>& functions,
                    const std::string& path, std::vector<std::string>& out) {
  static const std::regex word(R"([A-Z][A-Z0-9_]+)");
  for (const auto& f : functions) {
    for (int l = f.first_line; l <= f.last_line; ++l) {
      std::string code = strip_comment(lines[l - 1]);
      for (auto it = std::sregex_iterator(code.begin(), code.end(), word); it != std::sregex_iterator(); ++it) {
        auto b = stage_builtins().find(it->str());
        if (b == stage_builtins().end() || b->second.count(f.scope)) continue;
        std::string msg = f.scope == Scope::Helper
                              ? "built-in `" + it->str() + "` used in a helper function; Godot exposes built-ins only "
                                "inside vertex(), fragment() and light(): pass it as an argument"
                              : "built-in `" + it->str() + "` is not available in " + scope_name(f.scope);
        out.push_back(path + ":" + std::to_string(l) + ":" + std::to_string(it->position() + 1) + ": error: " + msg);
      }
    }
  }
}

void check_header(const std::vector<std::string>& lines, const std::string& path, std::vector<std::string>& out) {
  static const std::regex shader_type(R"(^\s*shader_type\s+(\w+)\s*;)");
  static const std::regex render_mode(R"(^\s*render_mode\s+([^;]*);)");
  bool found_type = false;
  for (size_t i = 0; i < lines.size(); ++i) {
    std::string code = strip_comment(lines[i]);
    std::smatch m;
    if (!found_type && code.find_first_not_of(" \t\r") != std::string::npos) {
      // toonc's passes are spatial; a supersampled view's resolve (edges_resolve.gdshader) is a
      // canvas_item shader.
      if (!std::regex_search(code, m, shader_type) || (m[1] != "spatial" && m[1] != "canvas_item")) {
        out.push_back(path + ":" + std::to_string(i + 1) +
                      ":1: error: the first statement must be `shader_type spatial;` or `shader_type canvas_item;`");
      }
      found_type = true;
    }
    if (std::regex_search(code, m, render_mode)) {
      std::istringstream modes(m[1].str());
      std::string mode;
      while (std::getline(modes, mode, ',')) {
        mode.erase(0, mode.find_first_not_of(" \t"));
        mode.erase(mode.find_last_not_of(" \t") + 1);
        if (!known_render_modes().count(mode))
          out.push_back(path + ":" + std::to_string(i + 1) + ":1: error: unknown render mode `" + mode + "`");
      }
    }
  }
  if (!found_type) out.push_back(path + ": error: the file is empty");
}

// The file as GLSL 450, line for line: header lines and stage-function bodies blanked,
// each uniform turned into a one-member block (samplers into bindings) on its own line.
std::string library_as_glsl(const std::vector<std::string>& lines, const std::vector<Function>& functions) {
  static const std::regex uniform_re(R"(^\s*uniform\s+(\w+)\s+(\w+)\s*(:[^=;]*)?(=[^;]*)?;)");
  static const std::regex varying_re(R"(^\s*varying\s+(\w+)\s+(\w+)\s*;)");  // a stage-to-stage value
  std::vector<bool> blank(lines.size() + 1, false);
  for (const auto& f : functions)
    if (f.scope != Scope::Helper)
      for (int l = f.first_line; l <= f.last_line; ++l) blank[l] = true;
  // Godot's built-in preprocessor macros (shader preprocessor docs), as Forward+ defines them.
  std::string out = "#version 450\n#define RENDERER_COMPATIBILITY 0\n#define RENDERER_MOBILE 1\n"
                    "#define RENDERER_FORWARD_PLUS 2\n#define CURRENT_RENDERER RENDERER_FORWARD_PLUS\n"
                    // A global built-in (true only in the Compatibility renderer).
                    "const bool OUTPUT_IS_SRGB = false;\n#line 1\n";
  int binding = 0;
  for (size_t i = 0; i < lines.size(); ++i) {
    std::string code = strip_comment(lines[i]);
    std::smatch m;
    bool godot_only = code.find("shader_type") != std::string::npos || code.find("render_mode") != std::string::npos ||
                      code.find("group_uniforms") != std::string::npos;  // inspector headings
    if (blank[i + 1] || godot_only) {
      out += "\n";
    } else if (std::regex_search(code, m, uniform_re)) {
      std::string type = m[1], name = m[2], b = std::to_string(binding++);
      if (type.rfind("sampler", 0) == 0)
        out += "layout(set = 0, binding = " + b + ") uniform " + type + " " + name + ";\n";
      else
        out += "layout(std140, set = 0, binding = " + b + ") uniform Godot_" + name + " { " + type + " " + name + "; };\n";
    } else if (std::regex_search(code, m, varying_re)) {
      out += m[1].str() + " " + m[2].str() + ";\n";  // a plain global: only stage functions write it
    } else {
      out += lines[i] + "\n";
    }
  }
  out += "void main() {}\n";
  return out;
}

const std::set<std::string>& known_hints() {
  static const std::set<std::string> s = {
      "source_color", "hint_range", "hint_default_white", "hint_default_black", "hint_default_transparent",
      "hint_normal", "hint_roughness_normal", "hint_anisotropy", "hint_enum", "instance_index", "filter_nearest",
      "filter_linear", "filter_nearest_mipmap", "filter_linear_mipmap", "filter_nearest_mipmap_anisotropic",
      "filter_linear_mipmap_anisotropic", "repeat_enable", "repeat_disable", "hint_screen_texture",
      "hint_depth_texture", "hint_normal_roughness_texture"};
  return s;
}

// Uniform hints: each one Godot knows, and the screen-reading hints only on a sampler2D (Godot
// fills those samplers itself; on any other type they are a compile error).
void check_uniform_hints(const std::vector<std::string>& lines, const std::string& path, std::vector<std::string>& out) {
  static const std::regex uniform_re(R"(^\s*uniform\s+(\w+)\s+(\w+)\s*:\s*([^=;]*))");
  static const std::regex hint_re(R"(([A-Za-z_]\w*)\s*(\([^)]*\))?)");
  for (size_t i = 0; i < lines.size(); ++i) {
    std::string code = strip_comment(lines[i]);
    std::smatch m;
    if (!std::regex_search(code, m, uniform_re)) continue;
    std::string type = m[1], hints = m[3];
    auto at = [&](const std::string& h) { return std::to_string(code.find(h) + 1); };
    for (auto it = std::sregex_iterator(hints.begin(), hints.end(), hint_re); it != std::sregex_iterator(); ++it) {
      std::string hint = (*it)[1];
      if (!known_hints().count(hint)) {
        out.push_back(path + ":" + std::to_string(i + 1) + ":" + at(hint) + ": error: unknown uniform hint `" + hint + "`");
      } else if (hint.rfind("hint_", 0) == 0 && hint.find("_texture") != std::string::npos && type != "sampler2D") {
        out.push_back(path + ":" + std::to_string(i + 1) + ":" + at(hint) + ": error: `" + hint +
                      "` needs a sampler2D uniform, not " + type);
      }
    }
  }
}

}  // namespace

std::vector<std::string> lint_godot_shader(const std::string& text, const std::string& display_path) {
  std::vector<std::string> out;
  auto lines = split_lines(text);
  check_header(lines, display_path, out);
  check_uniform_hints(lines, display_path, out);
  auto functions = find_functions(lines);
  check_builtins(lines, functions, display_path, out);
  // glslang does not know Godot's built-ins: on a line already flagged above, its
  // "undeclared identifier" would only repeat the same problem in worse words.
  std::set<std::string> flagged_lines;
  for (const auto& m : out) flagged_lines.insert(m.substr(0, m.find(':', display_path.size() + 1)));
  auto compiled = compile_to_spirv(library_as_glsl(lines, functions), SourceLanguage::Glsl, ShaderStage::Fragment,
                                   "main", display_path);
  for (const auto& m : compiled.messages) {
    if (m.find(": error: ") == std::string::npos) continue;
    if (flagged_lines.count(m.substr(0, m.find(':', display_path.size() + 1)))) continue;
    out.push_back(m);
  }
  return out;
}

}  // namespace toonc
