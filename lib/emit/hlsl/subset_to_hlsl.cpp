#include "emit/hlsl/subset_to_hlsl.h"

#include <cctype>
#include <map>
#include <set>
#include <stdexcept>

namespace toonc {
namespace {

const std::map<std::string, std::string>& renames() {
  static const std::map<std::string, std::string> m = {
      {"vec2", "float2"}, {"vec3", "float3"}, {"vec4", "float4"}, {"ivec2", "int2"},   {"ivec3", "int3"},
      {"ivec4", "int4"},  {"bvec2", "bool2"}, {"bvec3", "bool3"}, {"bvec4", "bool4"},  {"mix", "lerp"},
      {"fract", "frac"},  {"inversesqrt", "rsqrt"}, {"dFdx", "ddx"}, {"dFdy", "ddy"}};
  return m;
}

// Tokens whose meaning differs between the languages in ways a rename cannot fix.
const std::set<std::string>& refused() {
  static const std::set<std::string> s = {"mat2",    "mat3",  "mat4",   "mod",     "atan",  "texture",
                                          "textureLod", "uniform", "layout", "sampler2D", "lessThan",
                                          "greaterThan", "equal", "notEqual", "gl_FragCoord"};
  return s;
}

bool is_ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Index just past the ')' that closes the '(' at `open`, and whether a comma occurs at depth 1.
size_t matching_paren(const std::string& s, size_t open, bool& top_level_comma) {
  int depth = 0;
  top_level_comma = false;
  for (size_t i = open; i < s.size(); ++i) {
    if (s[i] == '(') ++depth;
    else if (s[i] == ')' && --depth == 0) return i + 1;
    else if (s[i] == ',' && depth == 1) top_level_comma = true;
  }
  return std::string::npos;
}

}  // namespace

std::string subset_to_hlsl(const std::string& glsl, const std::string& source_name) {
  std::string out;
  out.reserve(glsl.size() + glsl.size() / 8);
  int brace_depth = 0;
  int line = 1;
  size_t i = 0;
  while (i < glsl.size()) {
    char c = glsl[i];
    if (c == '/' && i + 1 < glsl.size() && glsl[i + 1] == '/') {  // comments pass through
      size_t end = glsl.find('\n', i);
      if (end == std::string::npos) end = glsl.size();
      out.append(glsl, i, end - i);
      i = end;
      continue;
    }
    if (c == '\n') ++line;
    if (c == '{') ++brace_depth;
    if (c == '}') --brace_depth;
    if (!is_ident_start(c) || (i > 0 && is_ident_char(glsl[i - 1]))) {
      out += c;
      ++i;
      continue;
    }
    size_t end = i;
    while (end < glsl.size() && is_ident_char(glsl[end])) ++end;
    std::string word = glsl.substr(i, end - i);
    if (refused().count(word)) {
      throw std::runtime_error(source_name + ":" + std::to_string(line) + ": `" + word +
                               "` is outside the GLSL subset that translates to HLSL");
    }
    if (word == "const" && brace_depth == 0) {
      out += "static const";
      i = end;
      continue;
    }
    auto renamed = renames().find(word);
    std::string hlsl_word = renamed == renames().end() ? word : renamed->second;
    bool vector_type = word.size() == 4 && (word.rfind("vec", 0) == 0) && std::isdigit(static_cast<unsigned char>(word[3]));
    if (vector_type && end < glsl.size() && glsl[end] == '(') {
      bool comma = false;
      size_t close = matching_paren(glsl, end, comma);
      if (close == std::string::npos)
        throw std::runtime_error(source_name + ":" + std::to_string(line) + ": unbalanced parentheses after `" + word + "`");
      if (!comma) {
        // vec3(x) splats x; HLSL spells that as a cast.
        std::string inner = subset_to_hlsl(glsl.substr(end + 1, close - end - 2), source_name);
        out += "((" + hlsl_word + ")(" + inner + "))";
        i = close;
        continue;
      }
    }
    out += hlsl_word;
    i = end;
  }
  return out;
}

}  // namespace toonc
