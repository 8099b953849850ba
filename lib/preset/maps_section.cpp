#include "preset/maps_section.h"

#include "preset/preset_field_reader.h"
#include "preset/texture_file.h"

namespace toonc {
namespace {

// PNG color types with no color channels: a normal map needs red and green.
bool has_color_channels(int png_color_type) { return png_color_type == 2 || png_color_type == 3 || png_color_type == 6; }

// Reads `maps`; keys, ranges, defaults and choices (the control channels among them) come from
// the field table. What it adds: each texture is checked and kept as bytes, a normal map must
// have color channels, and controls that read the control map need its texture.
class MapsReader : PresetFieldReader {
 public:
  MapsReader(const JsonDocument& doc, Diagnostics& diags, const PresetReadOptions& options)
      : PresetFieldReader(doc, diags), options_(options) {}

  void read(const json& root, MapsStyle& m) {
    const json* s = section(root, "maps");
    if (!s) return;
    const std::string p = "/maps";
    check_section(*s, p, p);
    read_map(*s, "base", m.base);
    read_map(*s, "shade", m.shade);
    if (read_map(*s, "normal", m.normal)) {
      m.normal_strength = number(*member(*s, "normal"), "/maps/normal", "/maps/normal/strength");
      if (m.normal.present && !has_color_channels(png_color_type_)) {
        error("/maps/normal/texture", "normal map \"" + m.normal.texture_path +
                                          "\" has no color channels (a gray or gray + alpha PNG); a tangent-space "
                                          "normal map needs red and green (an RGB or RGBA PNG)");
        m.normal.present = false;
      }
    }
    read_control(*s, m);
    if (read_map(*s, "emission", m.emission))
      m.emission_strength = number(*member(*s, "emission"), "/maps/emission", "/maps/emission/strength");
    if (const json* a = member(*s, "alpha")) {
      const std::string ap = "/maps/alpha";
      if (!a->is_object()) {
        error(ap, "`alpha` must be an object such as {\"mode\": \"cutout\", \"threshold\": 0.5}");
      } else {
        check_section(*a, ap, ap);
        m.alpha = static_cast<AlphaMode>(choice(*a, ap, "/maps/alpha/mode"));
        m.alpha_threshold = number(*a, ap, "/maps/alpha/threshold");
        if (m.alpha == AlphaMode::Cutout && !member(*s, "base"))
          error(ap + "/mode", "`mode` \"cutout\" cuts by the base map's alpha, but `maps` has no `base`");
      }
    }
  }

 private:
  // The map object `key` of `maps`: its texture (when the row requires one, or it is given) and
  // its sampler state. False when absent or not an object.
  bool read_map(const json& maps, const std::string& key, TextureMap& map) {
    const json* v = member(maps, key);
    if (!v) return false;
    const std::string p = "/maps/" + key;
    if (!v->is_object()) {
      error(p, "`" + key + "` must be an object such as {\"texture\": \"" + key + ".png\"}");
      return false;
    }
    check_section(*v, p, p);
    map.scale_u = number(*v, p, p + "/scale_u");
    map.scale_v = number(*v, p, p + "/scale_v");
    map.offset_u = number(*v, p, p + "/offset_u");
    map.offset_v = number(*v, p, p + "/offset_v");
    map.filter = static_cast<MapFilter>(choice(*v, p, p + "/filter"));
    map.mipmaps = boolean(*v, p, p + "/mipmaps");
    map.repeat = boolean(*v, p, p + "/repeat");
    png_color_type_ = -1;
    const json* t = member(*v, "texture");
    if (!t) return true;  // required ones are reported by check_section
    std::string texture = text(*v, p, p + "/texture");
    if (!t->is_string()) return true;  // reported by text()
    CheckedTexture file = check_texture_file({texture, doc_.file(), "a map", 1, 4096}, options_);
    if (!file.ok) {
      error(p + "/texture", file.error);
      return true;
    }
    map.present = true;
    map.texture_path = texture;
    map.resolved_path = file.resolved_path;
    map.width = file.width;
    map.height = file.height;
    map.png = std::move(file.bytes);
    png_color_type_ = file.png_color_type;
    return true;
  }

  void read_control(const json& maps, MapsStyle& m) {
    if (!read_map(maps, "control", m.control)) return;
    const json& c = *member(maps, "control");
    const std::string p = "/maps/control";
    m.shading_shift = static_cast<ControlSource>(choice(c, p, "/maps/control/shading_shift"));
    m.shading_shift_strength = number(c, p, "/maps/control/shading_shift_strength");
    m.specular_mask = static_cast<ControlSource>(choice(c, p, "/maps/control/specular_mask"));
    m.rim_mask = static_cast<ControlSource>(choice(c, p, "/maps/control/rim_mask"));
    if (member(c, "texture")) return;
    const std::pair<const char*, ControlSource> controls[] = {
        {"shading_shift", m.shading_shift}, {"specular_mask", m.specular_mask}, {"rim_mask", m.rim_mask}};
    for (const auto& [key, source] : controls)
      if (reads_map(source))
        error(p + "/" + key, std::string("`") + key + "` reads the control map, but `control` has no `texture`; give "
                             "one or read a vertex-color channel (\"vertex.r\" ...)");
  }

  const PresetReadOptions& options_;
  int png_color_type_ = -1;  // of the map read last
};

}  // namespace

void read_maps_section(const JsonDocument& doc, const nlohmann::json& root, const PresetReadOptions& options,
                       Diagnostics& diags, MapsStyle& out) {
  MapsReader(doc, diags, options).read(root, out);
}

}  // namespace toonc
