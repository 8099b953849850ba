#include "preset/edges_section.h"

#include "preset/preset_field_reader.h"

namespace toonc {
namespace {

// Reads `edges`; the field table (style/preset_fields.h) gives every key, range and default.
// What it adds are the two rules between fields the table does not state (the schema writer
// states them too, lib/preset/preset_schema.cpp): the grazing mask needs the depth source, and
// an enabled pass needs a source that is on.
class EdgesSectionReader : PresetFieldReader {
 public:
  using PresetFieldReader::PresetFieldReader;

  void read(const json& root, EdgeStyle& e) {
    const json* s = section(root, "edges");
    if (!s) return;
    const std::string p = "/edges";
    check_section(*s, p, p);
    e.enabled = boolean(*s, p, "/edges/enabled");
    e.kernel = static_cast<EdgeKernel>(choice(*s, p, "/edges/kernel"));
    e.combine = static_cast<EdgeCombine>(choice(*s, p, "/edges/combine"));
    e.grazing_mask = boolean(*s, p, "/edges/grazing_mask");
    read_sources(*s, p, e);
    read_line(*s, p, e);
    if (e.grazing_mask && !e.depth.enabled)
      key_error(p + "/grazing_mask", "`grazing_mask` weakens depth edges on surfaces seen edge-on; it needs the "
                                     "depth source (`sources.depth`)");
  }

 private:
  void read_sources(const json& s, const std::string& p, EdgeStyle& e) {
    const json* sources = member(s, "sources");
    if (!sources) return;  // reported as missing by check_section
    const std::string sp = p + "/sources";
    if (!sources->is_object()) {
      error(sp, std::string(preset_field(sp).required_message));
      return;
    }
    check_section(*sources, sp, sp);
    if (const json* c = source(*sources, sp, "color", e.color)) {
      e.color.grayscale = static_cast<EdgeGray>(choice(*c, sp + "/color", "/edges/sources/color/grayscale"));
    }
    if (const json* n = source(*sources, sp, "normal", e.normal)) {
      e.normal.mode = static_cast<EdgeNormalMode>(choice(*n, sp + "/normal", "/edges/sources/normal/mode"));
    }
    if (const json* d = source(*sources, sp, "depth", e.depth)) {
      e.depth.scale_with_depth = boolean(*d, sp + "/depth", "/edges/sources/depth/scale_with_depth");
    }
    if (e.enabled && !e.any_source())
      error(sp, "`edges` is enabled but every source is off: enable `color`, `normal` or `depth`, or set "
                "`edges.enabled` to false");
  }

  // A source object (present means on unless it says `"enabled": false`) and the fields every
  // source has; nullptr when absent.
  const json* source(const json& sources, const std::string& sp, const std::string& key, EdgeSource& src) {
    const json* v = member(sources, key);
    if (!v) return nullptr;
    const std::string p = sp + "/" + key;
    if (!v->is_object()) {
      error(p, "`" + key + "` must be an object, got " + field_reader_detail::json_type_name(*v));
      return nullptr;
    }
    check_section(*v, p, p);
    src.enabled = boolean(*v, p, p + "/enabled");
    src.weight = number(*v, p, p + "/weight");
    src.tolerance = number(*v, p, p + "/tolerance");
    src.min_magnitude = number(*v, p, p + "/min_magnitude");
    return v;
  }

  void read_line(const json& s, const std::string& p, EdgeStyle& e) {
    const json* line = member(s, "line");
    if (!line) return;
    const std::string lp = p + "/line";
    if (!line->is_object()) {
      error(lp, "`line` must be an object with `color`, `opacity` and `thickness_px`");
      return;
    }
    check_section(*line, lp, lp);
    color(*line, lp, "/edges/line/color", e.line_color);
    e.opacity = number(*line, lp, "/edges/line/opacity");
    e.thickness_px = integer(*line, lp, "/edges/line/thickness_px");
  }
};

}  // namespace

void read_edges_section(const JsonDocument& doc, Diagnostics& diags, const nlohmann::json& root, EdgeStyle& out) {
  EdgesSectionReader reader(doc, diags);
  reader.read(root, out);
}

}  // namespace toonc
