#include "preset/preset_reader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>

#include "io/file_io.h"
#include "preset/edges_section.h"
#include "preset/maps_section.h"
#include "preset/field_reader.h"
#include "preset/preset_field_reader.h"
#include "preset/json_document.h"

namespace toonc {
namespace {

using nlohmann::json;
using field_reader_detail::format_number;
using field_reader_detail::json_type_name;

// Reads one preset. Keys, types, ranges, defaults and mode rules come from the field table
// (style/preset_fields.h); what is left here is where each value goes and the rules between
// fields that the table cannot state. On a problem it reports, keeps the default and goes on,
// so all errors come out in one run.
class PresetReader : PresetFieldReader {
 public:
  PresetReader(const JsonDocument& doc, Diagnostics& diags, const PresetReadOptions& options)
      : PresetFieldReader(doc, diags), options_(options) {}

  std::optional<StyleModel> read() {
    const json& root = doc_.root();
    if (!root.is_object()) {
      error("", "a preset must be a JSON object, got " + json_type_name(root));
      return std::nullopt;
    }
    StyleModel m;
    m.source_file = doc_.file();
    check_section(root, "", "");
    text(root, "", "/$schema");
    read_name(root, m);
    m.description = text(root, "", "/description");
    color(root, "", "/base_color", m.base_color);
    color(root, "", "/shade_color", m.shade_color);
    color(root, "", "/ambient_color", m.ambient_color);
    read_diffuse(root, m.diffuse);
    read_specular(root, m.specular);
    read_rim(root, m.rim);
    read_shadows(root, m);
    read_lights(root, m);
    read_outline(root, m.outline);
    read_edges_section(doc_, diags_, root, m.edges);
    read_hatching_section(doc_, root, options_, diags_, m.hatching);
    read_maps_section(doc_, root, options_, diags_, m.maps);
    if (diags_.has_errors()) return std::nullopt;
    return m;
  }

 private:
  void read_name(const json& root, StyleModel& m) {
    m.name = text(root, "", "/name");
    if (member(root, "name") && member(root, "name")->is_string() && !is_safe_identifier(m.name)) {
      error("/name", "`name` must be an identifier ([A-Za-z_][A-Za-z0-9_]*, at most 64 characters, no `gl_` "
                     "prefix or `__`, not a reserved word), got \"" + m.name + "\"");
    }
  }

  void read_diffuse(const json& root, DiffuseStyle& d) {
    const json* s = section(root, "diffuse");
    if (!s) return;
    const std::string p = "/diffuse";
    check_section(*s, p, p);
    d.mode = static_cast<BandMode>(choice(*s, p, "/diffuse/mode"));
    d.shape = static_cast<BandShape>(choice(*s, p, "/diffuse/shape"));
    d.threshold = number(*s, p, "/diffuse/threshold");
    d.feather_px = number(*s, p, "/diffuse/feather_px");
    if (d.mode == BandMode::Bands) read_bands(*s, p, d);
    if (d.mode == BandMode::Curve) read_curve(*s, p, d);
  }

  void read_bands(const json& s, const std::string& p, DiffuseStyle& d) {
    const json* bands = member(s, "bands");
    if (!bands) return;  // reported as missing by check_section
    const FieldDef& rule = preset_field("/diffuse/bands");
    std::string bp = p + "/bands";
    if (!bands->is_array() || bands->size() < rule.min || bands->size() > rule.max) {
      error(bp, std::string(rule.required_message));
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
      check_section(b, ip, "/diffuse/bands/*");
      Band band;
      band.threshold = number(b, ip, "/diffuse/bands/*/threshold");
      color(b, ip, "/diffuse/bands/*/color", band.color);
      // Not in the table: a rule between array items, which JSON Schema cannot state either.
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
    if (!c) return;  // reported as missing by check_section
    std::string cp = p + "/curve";
    if (!c->is_object()) {
      error(cp, std::string(preset_field("/diffuse/curve").required_message));
      return;
    }
    check_section(*c, cp, cp);
    d.log2_remap = boolean(*c, cp, "/diffuse/curve/log2_remap");
    d.lut_size = integer(*c, cp, "/diffuse/curve/lut_size");
    read_curve_points(*c, cp, d);
  }

  void read_curve_points(const json& c, const std::string& cp, DiffuseStyle& d) {
    const json* pts = member(c, "points");
    if (!pts) return;  // reported as missing by check_section
    const FieldDef& rule = preset_field("/diffuse/curve/points");
    std::string pp = cp + "/points";
    // At most `max` (256) points: more than a curve editor shows and than the LUT (at most 4096
    // texels) can tell apart at any useful spacing; a million points would only make a huge .tres.
    if (!pts->is_array() || pts->size() < rule.min || pts->size() > rule.max) {
      error(pp, std::string(rule.required_message) +
                    (pts->is_array() ? ", got " + std::to_string(pts->size()) : std::string()));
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

  void read_specular(const json& root, SpecularStyle& sp) {
    const json* s = section(root, "specular");
    if (!s) return;
    const std::string p = "/specular";
    check_section(*s, p, p);
    sp.enabled = boolean(*s, p, "/specular/enabled");
    sp.gloss = number(*s, p, "/specular/gloss");
    sp.threshold = number(*s, p, "/specular/threshold");
    sp.strength = number(*s, p, "/specular/strength");
    color(*s, p, "/specular/color", sp.color);
    sp.feather_px = number(*s, p, "/specular/feather_px");
  }

  void read_rim(const json& root, RimStyle& r) {
    const json* s = section(root, "rim");
    if (!s) return;
    const std::string p = "/rim";
    check_section(*s, p, p);
    r.enabled = boolean(*s, p, "/rim/enabled");
    r.threshold = number(*s, p, "/rim/threshold");
    r.spread = number(*s, p, "/rim/spread");
    r.lift = number(*s, p, "/rim/lift");
    r.strength = number(*s, p, "/rim/strength");
    color(*s, p, "/rim/color", r.color);
    r.shape = static_cast<BandShape>(choice(*s, p, "/rim/shape"));
    r.feather_px = number(*s, p, "/rim/feather_px");
  }

  void read_shadows(const json& root, StyleModel& m) {
    const json* s = section(root, "shadows");
    if (!s) return;
    check_section(*s, "/shadows", "/shadows");
    m.shadows = static_cast<ShadowMode>(choice(*s, "/shadows", "/shadows/received"));
  }

  void read_lights(const json& root, StyleModel& m) {
    const json* s = section(root, "lights");
    if (!s) return;
    check_section(*s, "/lights", "/lights");
    m.multi_light = static_cast<MultiLightPolicy>(choice(*s, "/lights", "/lights/policy"));
    m.clamp_light = boolean(*s, "/lights", "/lights/clamp");
  }

  void read_outline(const json& root, OutlineStyle& o) {
    const json* s = section(root, "outline");
    if (!s) return;
    const std::string p = "/outline";
    check_section(*s, p, p);
    o.enabled = boolean(*s, p, "/outline/enabled");
    o.unit = static_cast<OutlineUnit>(choice(*s, p, "/outline/unit"));
    o.normals = static_cast<OutlineNormals>(choice(*s, p, "/outline/normals"));
    o.width = number(*s, p, "/outline/width");
    color(*s, p, "/outline/color", o.color);
    o.fade_distance = number(*s, p, "/outline/fade_distance");
  }

  const PresetReadOptions& options_;
};

}  // namespace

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
