#include "preset/edges_section.h"

#include "preset/field_reader.h"

namespace toonc {
namespace {

class EdgesSectionReader : FieldReader {
 public:
  using FieldReader::FieldReader;

  void read(const json& root, EdgeStyle& e) {
    const json* s = section(root, "edges");
    if (!s) return;
    const std::string p = "/edges";
    check_keys(*s, p, {"enabled", "kernel", "combine", "sources", "line", "grazing_mask"});
    e.enabled = boolean(*s, p, "enabled", true);
    e.kernel = static_cast<EdgeKernel>(choice(*s, p, "kernel", {"sobel", "roberts"}, 0));
    e.combine = static_cast<EdgeCombine>(choice(*s, p, "combine", {"max", "sum"}, 0));
    e.grazing_mask = boolean(*s, p, "grazing_mask", false);
    read_sources(*s, p, e);
    read_line(*s, p, e);
    if (e.grazing_mask && !e.depth.enabled)
      key_error(p + "/grazing_mask", "`grazing_mask` weakens depth edges on surfaces seen edge-on; it needs the "
                                     "depth source (`sources.depth`)");
  }

 private:
  void read_sources(const json& s, const std::string& p, EdgeStyle& e) {
    const json* sources = member(s, "sources");
    const std::string sp = p + "/sources";
    if (!sources || !sources->is_object()) {
      error(sources ? sp : p, "`edges` needs `sources`: an object with at least one of `color`, `normal`, `depth`");
      return;
    }
    check_keys(*sources, sp, {"color", "normal", "depth"});
    if (const json* c = source(*sources, sp, "color")) {
      std::string cp = sp + "/color";
      check_keys(*c, cp, {"enabled", "grayscale", "weight", "tolerance", "min_magnitude"});
      e.color.tolerance = 0.05;
      e.color.min_magnitude = 0.4;
      common(*c, cp, e.color, 16);
      e.color.grayscale = static_cast<EdgeGray>(
          choice(*c, cp, "grayscale", {"lightness", "average", "bt601", "bt709"}, static_cast<int>(e.color.grayscale)));
    }
    if (const json* n = source(*sources, sp, "normal")) {
      std::string np = sp + "/normal";
      check_keys(*n, np, {"enabled", "mode", "weight", "tolerance", "min_magnitude"});
      e.normal.tolerance = 0.8;  // above the Sobel response of a surface curving 0.1 per pixel: small spheres do not fill
      e.normal.min_magnitude = 1.0;
      common(*n, np, e.normal, 32);
      e.normal.mode = static_cast<EdgeNormalMode>(
          choice(*n, np, "mode", {"gray", "per_channel"}, static_cast<int>(e.normal.mode)));
    }
    if (const json* d = source(*sources, sp, "depth")) {
      std::string dp = sp + "/depth";
      check_keys(*d, dp, {"enabled", "scale_with_depth", "weight", "tolerance", "min_magnitude"});
      e.depth.tolerance = 0.0;
      e.depth.min_magnitude = 0.5;
      common(*d, dp, e.depth, 1000);
      e.depth.scale_with_depth = boolean(*d, dp, "scale_with_depth", e.depth.scale_with_depth);
    }
    if (e.enabled && !e.any_source())
      error(sp, "`edges` is enabled but every source is off: enable `color`, `normal` or `depth`, or set "
                "`edges.enabled` to false");
  }

  // A source object; present means on unless it says `"enabled": false`.
  const json* source(const json& sources, const std::string& sp, const std::string& key) {
    const json* v = member(sources, key);
    if (!v) return nullptr;
    if (!v->is_object()) {
      error(sp + "/" + key, "`" + key + "` must be an object, got " + field_reader_detail::json_type_name(*v));
      return nullptr;
    }
    return v;
  }

  void common(const json& s, const std::string& p, EdgeSource& src, double max_magnitude) {
    src.enabled = boolean(s, p, "enabled", true);
    src.weight = number(s, p, "weight", src.weight, 0, 1);
    src.tolerance = number(s, p, "tolerance", src.tolerance, 0, max_magnitude);
    src.min_magnitude = number(s, p, "min_magnitude", src.min_magnitude, 0, max_magnitude);
    if (src.enabled && member(s, "weight") && src.weight == 0)
      error(p + "/weight", "`weight` 0 draws nothing; set `enabled` to false to leave the source out");
  }

  void read_line(const json& s, const std::string& p, EdgeStyle& e) {
    const json* line = member(s, "line");
    if (!line) return;
    const std::string lp = p + "/line";
    if (!line->is_object()) {
      error(lp, "`line` must be an object with `color`, `opacity` and `thickness_px`");
      return;
    }
    check_keys(*line, lp, {"color", "opacity", "thickness_px"});
    color(*line, lp, "color", e.line_color);
    e.opacity = number(*line, lp, "opacity", e.opacity, 0, 1);
    e.thickness_px = integer(*line, lp, "thickness_px", e.thickness_px, 1, 16);
    if (e.enabled && member(*line, "opacity") && e.opacity == 0)
      error(lp + "/opacity", "`opacity` 0 draws no line; set `edges.enabled` to false instead");
  }
};

}  // namespace

void read_edges_section(const JsonDocument& doc, Diagnostics& diags, const nlohmann::json& root, EdgeStyle& out) {
  EdgesSectionReader reader(doc, diags);
  reader.read(root, out);
}

}  // namespace toonc
