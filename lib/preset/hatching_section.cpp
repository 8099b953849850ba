#include "preset/hatching_section.h"

#include "preset/preset_field_reader.h"
#include "preset/texture_file.h"

namespace toonc {
namespace {

// Reads `hatching`; keys, ranges, defaults and which source fields apply come from the field
// table (style/preset_fields.h). What it adds: the PNG a texture path names must exist, decode
// and stay inside the preset's folder.
class HatchingReader : PresetFieldReader {
 public:
  HatchingReader(const JsonDocument& doc, Diagnostics& diags, const PresetReadOptions& options)
      : PresetFieldReader(doc, diags), options_(options) {}

  void read(const json& root, HatchStyle& h) {
    const json* s = section(root, "hatching");
    if (!s) return;
    const std::string p = "/hatching";
    check_section(*s, p, p);
    h.enabled = boolean(*s, p, "/hatching/enabled");
    h.passes = static_cast<HatchPasses>(choice(*s, p, "/hatching/passes"));
    h.space = static_cast<HatchSpace>(choice(*s, p, "/hatching/space"));
    h.scale = number(*s, p, "/hatching/scale");
    h.rotation_degrees = number(*s, p, "/hatching/rotation_degrees");
    h.tone = static_cast<HatchTone>(choice(*s, p, "/hatching/tone"));
    Color ink{h.shadow_color[0], h.shadow_color[1], h.shadow_color[2]};
    color(*s, p, "/hatching/shadow_color", ink);
    h.shadow_color = {ink.r, ink.g, ink.b};
    h.opacity = number(*s, p, "/hatching/opacity");
    h.light_shade_opacity = number(*s, p, "/hatching/light_shade_opacity");
    h.max_density = number(*s, p, "/hatching/max_density");
    h.edge_softness = number(*s, p, "/hatching/edge_softness");
    h.tone_start = number(*s, p, "/hatching/tone_start");
    read_source(*s, p, h.source);
  }

 private:
  void read_source(const json& s, const std::string& parent, HatchSource& src) {
    const json* v = member(s, "source");
    if (!v) return;
    const std::string p = parent + "/source";
    if (!v->is_object()) {
      error(p, "`source` must be an object such as {\"kind\": \"threshold_texture\", \"texture\": \"generated\"}");
      return;
    }
    check_section(*v, p, p);
    src.kind = static_cast<HatchSourceKind>(choice(*v, p, "/hatching/source/kind"));
    src.pattern = static_cast<HatchPattern>(choice(*v, p, "/hatching/source/pattern"));
    src.texture_size = integer(*v, p, "/hatching/source/texture_size");
    if (src.kind == HatchSourceKind::Procedural) return;
    std::string texture = text(*v, p, "/hatching/source/texture");
    if (texture == preset_field("/hatching/source/texture").text) return;  // "generated"
    src.generated = false;
    src.texture_path = texture;
    check_texture_file(p + "/texture", texture, src);
  }

  // The checked PNG (preset/texture_file.h): its bytes are what the build ships.
  void check_texture_file(const std::string& pointer, const std::string& texture, HatchSource& src) {
    if (texture.empty()) {
      error(pointer, "`texture` is empty; give \"generated\" or a PNG path relative to the preset file");
      return;
    }
    CheckedTexture file = toonc::check_texture_file(
        {texture, doc_.file(), "a hatch texture", kMinHatchTextureSize, kMaxHatchTextureSize}, options_);
    if (!file.ok) {
      error(pointer, file.error);
      return;
    }
    src.resolved_path = file.resolved_path;
    src.png = std::move(file.bytes);
  }

  const PresetReadOptions& options_;
};

}  // namespace

void read_hatching_section(const JsonDocument& doc, const nlohmann::json& root, const PresetReadOptions& options,
                           Diagnostics& diags, HatchStyle& out) {
  HatchingReader(doc, diags, options).read(root, out);
}

}  // namespace toonc
