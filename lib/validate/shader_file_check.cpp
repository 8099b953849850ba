#include "validate/shader_file_check.h"

#include <algorithm>
#include <cctype>
#include <regex>

#include "validate/godot_lint.h"
#include "validate/reflection.h"
#include "validate/spirv_validator.h"

namespace toonc {
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// The stage a function's name says, if it says one.
bool stage_from_function_name(const std::string& name, ShaderStage* stage) {
  std::string n = lower(name);
  auto says = [&](const char* short_name) {
    std::string s = short_name;
    return ends_with(n, "_" + s) || n.rfind(s + "_", 0) == 0 || n == s + "main" || n == "main" + s || n == s;
  };
  if (says("vs") || says("vert") || says("vertex")) {
    *stage = ShaderStage::Vertex;
    return true;
  }
  if (says("ps") || says("fs") || says("frag") || says("pixel") || says("fragment")) {
    *stage = ShaderStage::Fragment;
    return true;
  }
  return false;
}

void add_messages(const std::vector<std::string>& messages, const char* rule, Diagnostics* diags) {
  for (const auto& m : messages) {
    Diagnostic d = parse_diagnostic(m);
    d.rule = rule;
    diags->add(d);
  }
}

// glslang, then spirv-val, then a SPIRV-Cross reflection: what `build` runs on each stage.
void validate_stage(const std::string& text, SourceLanguage language, const EntryPoint& entry,
                    const std::string& display_path, Diagnostics* diags) {
  CompileOutput out = compile_to_spirv(text, language, entry.stage, entry.name, display_path);
  add_messages(out.messages, "shader", diags);
  if (!out.ok) return;
  add_messages(validate_spirv(out.spirv, display_path + " (" + entry.name + ")"), "shader", diags);
  try {
    reflect_spirv(out.spirv);  // what `build` reads bindings with; throws on a module it cannot read
  } catch (const std::exception& e) {
    diags->error(display_path, {}, entry.name + ": SPIRV-Cross cannot reflect the module: " + e.what());
    diags->set_missing_rules("shader");
  }
}

}  // namespace

ShaderFileKind shader_file_kind(const std::string& path) {
  if (ends_with(path, ".gdshader")) return ShaderFileKind::Godot;
  if (ends_with(path, ".vert")) return ShaderFileKind::GlslVertex;
  if (ends_with(path, ".frag")) return ShaderFileKind::GlslFragment;
  if (ends_with(path, ".hlsl")) return ShaderFileKind::Hlsl;
  return ShaderFileKind::Unknown;
}

std::vector<EntryPoint> find_hlsl_entry_points(const std::string& text) {
  // A function definition at the start of a line: return type, name, `(`.
  static const std::regex function(R"((?:^|\n)[A-Za-z_][A-Za-z0-9_<>]*[ \t]+([A-Za-z_][A-Za-z0-9_]*)[ \t]*\()");
  std::vector<EntryPoint> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), function); it != std::sregex_iterator(); ++it) {
    EntryPoint e{(*it)[1].str()};
    bool seen = std::any_of(out.begin(), out.end(), [&](const EntryPoint& o) { return o.name == e.name; });
    if (!seen && stage_from_function_name(e.name, &e.stage)) out.push_back(e);
  }
  return out;
}

bool parse_entry_point(const std::string& spec, EntryPoint* out) {
  size_t colon = spec.rfind(':');
  if (colon == std::string::npos || colon == 0) return false;
  std::string stage = lower(spec.substr(colon + 1));
  out->name = spec.substr(0, colon);
  if (stage == "vertex" || stage == "vs") out->stage = ShaderStage::Vertex;
  else if (stage == "pixel" || stage == "fragment" || stage == "ps") out->stage = ShaderStage::Fragment;
  else return false;
  return true;
}

int validate_shader_file(const std::string& text, const std::string& display_path, ShaderFileKind kind,
                         std::vector<EntryPoint> entries, Diagnostics* diags) {
  switch (kind) {
    case ShaderFileKind::Godot:
      add_messages(lint_godot_shader(text, display_path), "godot-lint", diags);
      return 1;
    case ShaderFileKind::GlslVertex:
    case ShaderFileKind::GlslFragment: {
      ShaderStage stage = kind == ShaderFileKind::GlslVertex ? ShaderStage::Vertex : ShaderStage::Fragment;
      validate_stage(text, SourceLanguage::Glsl, {"main", stage}, display_path, diags);
      return 1;
    }
    case ShaderFileKind::Hlsl:
      if (entries.empty()) entries = find_hlsl_entry_points(text);
      if (entries.empty()) {
        diags->add({Severity::Error, display_path, {},
                    "no entry point found (a function named like `toon_vs` or `PSMain`); name them with --entry "
                    "NAME:vertex|pixel",
                    "shader"});
        return 0;
      }
      for (const auto& e : entries) validate_stage(text, SourceLanguage::Hlsl, e, display_path, diags);
      return static_cast<int>(entries.size());
    case ShaderFileKind::Unknown: break;
  }
  return 0;
}

}  // namespace toonc
