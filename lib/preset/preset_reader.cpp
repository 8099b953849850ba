#include "preset/preset_reader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>

#include "io/file_io.h"
#include "preset/edges_section.h"
#include "preset/field_reader.h"
#include "preset/json_document.h"

namespace toonc {
namespace {

using nlohmann::json;
using field_reader_detail::format_number;
using field_reader_detail::json_type_name;

// More control points than a curve editor shows, and than the LUT (at most 4096 texels) can
// tell apart at any useful spacing; a million points would only make a huge .tres.
constexpr size_t kMaxCurvePoints = 256;

// Words no generated identifier may take: keywords and built-ins of the three languages that
// a preset name could plausibly collide with.
const std::set<std::string>& reserved_words() {
  static const std::set<std::string> words = {
      "void", "bool", "int", "uint", "float", "double", "vec2", "vec3", "vec4", "mat2", "mat3",
      "mat4", "float2", "float3", "float4", "float4x4", "half", "true", "false", "if", "else",
      "for", "while", "do", "return", "break", "continue", "discard", "struct", "uniform",
      "varying", "const", "in", "out", "inout", "shader_type", "render_mode", "sampler",
      "sampler2D", "texture", "Texture2D", "SamplerState", "cbuffer", "register", "static",
      "main", "fragment", "vertex", "light", "switch", "case", "default", "precision", "layout",
      "instance", "global", "group_uniforms", "namespace", "typedef", "asm"};
  return words;
}

// Reads one preset. Each accessor checks type and range and reports at the value's position;
// on a problem it reports, keeps the default and goes on, so all errors come out in one run.
class PresetReader : FieldReader {
 public:
  PresetReader(const JsonDocument& doc, Diagnostics& diags, const PresetReadOptions& options)
      : FieldReader(doc, diags), options_(options) {}

  std::optional<StyleModel> read() {
    const json& root = doc_.root();
    if (!root.is_object()) {
      error("", "a preset must be a JSON object, got " + json_type_name(root));
      return std::nullopt;
    }
    StyleModel m;
    m.source_file = doc_.file();
    check_keys(root, "", {"$schema", "name", "description", "base_color", "shade_color", "ambient_color",
                          "diffuse", "specular", "rim", "shadows", "lights", "outline", "edges",
                          "hatching"});
    if (root.contains("$schema")) string_value(root, "", "$schema", "");
    read_name(root, m);
    if (root.contains("description")) m.description = string_value(root, "", "description", "");
    color(root, "", "base_color", m.base_color);
    color(root, "", "shade_color", m.shade_color);
    color(root, "", "ambient_color", m.ambient_color);
    read_diffuse(root, m.diffuse);
    read_specular(root, m.specular);
    read_rim(root, m.rim);
    read_shadows(root, m);
    read_lights(root, m);
    read_outline(root, m.outline);
    read_edges_section(doc_, diags_, root, m.edges);
    read_hatching_section(doc_, root, options_, diags_, m.hatching);
    if (diags_.has_errors()) return std::nullopt;
    return m;
  }

 private:
  void read_name(const json& root, StyleModel& m) {
    if (!member(root, "name")) {
      error("", "the preset has no `name` (an identifier such as \"anime_cel\")");
      return;
    }
    m.name = string_value(root, "", "name", "");
    if (member(root, "name")->is_string() && !is_safe_identifier(m.name)) {
      error("/name", "`name` must be an identifier ([A-Za-z_][A-Za-z0-9_]*, at most 64 characters, no `gl_` "
                     "prefix or `__`, not a reserved word), got \"" + m.name + "\"");
    }
  }

  void read_diffuse(const json& root, DiffuseStyle& d) {
    const json* s = section(root, "diffuse");
    if (!s) return;
    const std::string p = "/diffuse";
    check_keys(*s, p, {"mode", "shape", "threshold", "bands", "curve", "feather_px"});
    d.mode = static_cast<BandMode>(choice(*s, p, "mode", {"step", "bands", "curve"}, 0));
    d.shape = static_cast<BandShape>(choice(*s, p, "shape", {"flat", "graded"}, 0));
    d.threshold = number(*s, p, "threshold", d.threshold, 0, 1);
    d.feather_px = number(*s, p, "feather_px", d.feather_px, 0, 16);
    if (d.mode == BandMode::Bands) read_bands(*s, p, d);
    if (d.mode == BandMode::Curve) read_curve(*s, p, d);
    if (d.mode == BandMode::Bands && member(*s, "shape") && d.shape == BandShape::Graded) {
      error(p + "/shape", "`shape` \"graded\" applies to the step and curve modes; bands have one color each");
    }
    auto misplaced = [&](const char* key, BandMode needs, const char* mode) {
      if (member(*s, key) && d.mode != needs)
        key_error(json_pointer_append(p, key), std::string("`") + key + "` is used only when `mode` is \"" + mode + "\"");
    };
    misplaced("threshold", BandMode::Step, "step");
    misplaced("bands", BandMode::Bands, "bands");
    misplaced("curve", BandMode::Curve, "curve");
    if (member(*s, "feather_px") && d.mode == BandMode::Curve)
      key_error(p + "/feather_px", "`feather_px` applies to the step and bands modes; a curve sets its own softness");
  }

  void read_bands(const json& s, const std::string& p, DiffuseStyle& d) {
    const json* bands = member(s, "bands");
    std::string bp = p + "/bands";
    if (!bands || !bands->is_array() || bands->empty() || bands->size() > 8) {
      error(bands ? bp : p, "`bands` mode needs `bands`: an array of 1 to 8 {\"threshold\", \"color\"} objects");
      return;
    }
    double previous = -1;
    for (size_t i = 0; i < bands->size(); ++i) {
      const json& b = (*bands)[i];
      std::string ip = json_pointer_append(bp, std::to_string(i));
      if (!b.is_object()) {
        error(ip, "each band must be an object with `threshold` and `color`");
        continue;
      }
      check_keys(b, ip, {"threshold", "color"});
      Band band;
      if (!member(b, "threshold")) error(ip, "band " + std::to_string(i) + " has no `threshold`");
      if (!member(b, "color")) error(ip, "band " + std::to_string(i) + " has no `color`");
      band.threshold = number(b, ip, "threshold", 0.5, 0, 1);
      color(b, ip, "color", band.color);
      if (member(b, "threshold") && band.threshold <= previous) {
        error(ip + "/threshold", "band thresholds must increase: " + format_number(band.threshold) +
                                     " does not exceed the previous band's " + format_number(previous));
      }
      previous = band.threshold;
      d.bands.push_back(band);
    }
  }

  void read_curve(const json& s, const std::string& p, DiffuseStyle& d) {
    const json* c = member(s, "curve");
    std::string cp = p + "/curve";
    if (!c || !c->is_object()) {
      error(c ? cp : p, "`curve` mode needs `curve`: {\"points\": [[x, y], ...], \"log2_remap\", \"lut_size\"}");
      return;
    }
    check_keys(*c, cp, {"points", "log2_remap", "lut_size"});
    d.log2_remap = boolean(*c, cp, "log2_remap", false);
    d.lut_size = integer(*c, cp, "lut_size", d.lut_size, 2, 4096);
    const json* pts = member(*c, "points");
    std::string pp = cp + "/points";
    if (!pts || !pts->is_array() || pts->size() < 2 || pts->size() > kMaxCurvePoints) {
      error(pts ? pp : cp, "`points` must be an array of 2 to " + std::to_string(kMaxCurvePoints) + " [x, y] pairs" +
                               (pts && pts->is_array() ? ", got " + std::to_string(pts->size()) : std::string()));
      return;
    }
    for (size_t i = 0; i < pts->size(); ++i) {
      const json& pt = (*pts)[i];
      std::string ip = json_pointer_append(pp, std::to_string(i));
      if (!pt.is_array() || pt.size() != 2 || !pt[0].is_number() || !pt[1].is_number()) {
        error(ip, "each curve point must be [x, y] with two numbers");
        continue;
      }
      CurvePoint cpnt{pt[0].get<double>(), pt[1].get<double>()};
      if (cpnt.x < 0 || cpnt.x > 1) error(ip + "/0", "curve x " + format_number(cpnt.x) + " is outside [0, 1]");
      if (cpnt.y < 0 || cpnt.y > 1) error(ip + "/1", "curve y " + format_number(cpnt.y) + " is outside [0, 1]");
      if (!d.curve.empty() && cpnt.x <= d.curve.back().x)
        error(ip + "/0", "curve x values must increase: " + format_number(cpnt.x) + " follows " +
                             format_number(d.curve.back().x));
      d.curve.push_back(cpnt);
    }
    if (d.curve.size() >= 2 && (d.curve.front().x != 0 || d.curve.back().x != 1)) {
      error(pp, "the curve must cover [0, 1]: its first point needs x = 0 and its last x = 1");
    }
  }

  // A section that is present is on unless it says `"enabled": false`.
  bool enabled(const json& s, const std::string& p) { return boolean(s, p, "enabled", true); }

  void read_specular(const json& root, SpecularStyle& sp) {
    const json* s = section(root, "specular");
    if (!s) return;
    const std::string p = "/specular";
    check_keys(*s, p, {"enabled", "gloss", "threshold", "strength", "color", "feather_px"});
    sp.enabled = enabled(*s, p);
    sp.gloss = number(*s, p, "gloss", sp.gloss, 0, 1000);
    sp.threshold = number(*s, p, "threshold", sp.threshold, 0, 1);
    sp.strength = number(*s, p, "strength", sp.strength, 0, 16);
    color(*s, p, "color", sp.color);
    sp.feather_px = number(*s, p, "feather_px", sp.feather_px, 0, 16);
  }

  void read_rim(const json& root, RimStyle& r) {
    const json* s = section(root, "rim");
    if (!s) return;
    const std::string p = "/rim";
    check_keys(*s, p, {"enabled", "threshold", "spread", "strength", "color", "shape", "feather_px"});
    r.enabled = enabled(*s, p);
    r.threshold = number(*s, p, "threshold", r.threshold, 0, 1);
    r.spread = number(*s, p, "spread", r.spread, 0, 1);
    r.strength = number(*s, p, "strength", r.strength, 0, 16);
    color(*s, p, "color", r.color);
    r.shape = static_cast<BandShape>(choice(*s, p, "shape", {"flat", "graded"}, static_cast<int>(r.shape)));
    r.feather_px = number(*s, p, "feather_px", r.feather_px, 0, 16);
  }

  void read_shadows(const json& root, StyleModel& m) {
    const json* s = section(root, "shadows");
    if (!s) return;
    check_keys(*s, "/shadows", {"received"});
    m.shadows = static_cast<ShadowMode>(
        choice(*s, "/shadows", "received", {"none", "fold", "after"}, static_cast<int>(m.shadows)));
  }

  void read_lights(const json& root, StyleModel& m) {
    const json* s = section(root, "lights");
    if (!s) return;
    check_keys(*s, "/lights", {"policy", "clamp"});
    m.multi_light = static_cast<MultiLightPolicy>(choice(*s, "/lights", "policy", {"per_light", "accumulate"}, 0));
    m.clamp_light = boolean(*s, "/lights", "clamp", m.clamp_light);
  }

  void read_outline(const json& root, OutlineStyle& o) {
    const json* s = section(root, "outline");
    if (!s) return;
    const std::string p = "/outline";
    check_keys(*s, p, {"enabled", "unit", "width", "color", "fade_distance"});
    o.enabled = enabled(*s, p);
    o.unit = static_cast<OutlineUnit>(choice(*s, p, "unit", {"model", "pixels"}, static_cast<int>(o.unit)));
    double max_width = o.unit == OutlineUnit::Pixels ? 64.0 : 1.0;
    o.width = number(*s, p, "width", o.width, 0, max_width);
    color(*s, p, "color", o.color);
    o.fade_distance = number(*s, p, "fade_distance", o.fade_distance, 0, 1e6);
    if (member(*s, "fade_distance") && o.unit != OutlineUnit::Pixels)
      key_error(p + "/fade_distance", "`fade_distance` applies only when `unit` is \"pixels\"");
  }

  const PresetReadOptions& options_;
};

}  // namespace

bool is_safe_identifier(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  if (!alpha(name[0])) return false;
  if (!std::all_of(name.begin(), name.end(), [&](char c) { return alpha(c) || digit(c); })) return false;
  if (name.rfind("gl_", 0) == 0 || name.find("__") != std::string::npos) return false;  // reserved prefixes
  return reserved_words().count(name) == 0;
}

std::optional<StyleModel> read_preset_text(const std::string& text, const std::string& display_path,
                                           Diagnostics& diags, const PresetReadOptions& options) {
  JsonDocument doc;
  if (!doc.parse(text, display_path, diags)) return std::nullopt;
  Diagnostics local;
  PresetReader reader(doc, local, options);
  auto model = reader.read();
  // The reader visits keys in sorted order; report in the order a person reads the file.
  std::vector<Diagnostic> sorted = local.all();
  std::stable_sort(sorted.begin(), sorted.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::tie(a.pos.line, a.pos.col) < std::tie(b.pos.line, b.pos.col);
  });
  for (const auto& d : sorted) diags.error(d.file, d.pos, d.message);
  return model;
}

std::optional<StyleModel> read_preset_file(const std::string& path, Diagnostics& diags,
                                           const PresetReadOptions& options) {
  CheckedRead file = read_checked_file(path, {kMaxDocumentBytes, "", "the preset file"});
  if (!file.ok) {
    diags.error(path, {}, file.error);
    return std::nullopt;
  }
  return read_preset_text(file.bytes, path, diags, options);
}

}  // namespace toonc
