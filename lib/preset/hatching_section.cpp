#include "preset/hatching_section.h"

#include <filesystem>

#include "image/image.h"
#include "preset/preset_field_reader.h"

namespace toonc {
namespace {

namespace fs = std::filesystem;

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

  // Resolves `texture` against the preset's folder and checks the file it names.
  void check_texture_file(const std::string& pointer, const std::string& texture, HatchSource& src) {
    if (texture.empty()) {
      error(pointer, "`texture` is empty; give \"generated\" or a PNG path relative to the preset file");
      return;
    }
    fs::path given(texture);
    fs::path preset_dir = fs::path(doc_.file()).parent_path();
    fs::path resolved = (given.is_absolute() ? given : preset_dir / given).lexically_normal();
    fs::path inside = given.lexically_normal();
    bool escapes = given.is_absolute() || (!inside.empty() && *inside.begin() == "..");
    std::error_code ec;
    if (!escapes && fs::exists(resolved, ec)) {  // a symbolic link may still lead outside
      fs::path real = fs::weakly_canonical(resolved, ec), dir = fs::weakly_canonical(preset_dir.empty() ? "." : preset_dir, ec);
      auto rel = real.lexically_relative(dir);
      escapes = rel.empty() || *rel.begin() == "..";
    }
    if (escapes && !options_.allow_outside_paths) {
      error(pointer, "texture path \"" + texture + "\" leaves the preset's folder; keep textures beside the preset "
                     "or pass --allow-outside-paths");
      return;
    }
    if (resolved.extension() != ".png") {
      error(pointer, "texture \"" + texture + "\" is not a .png file");
      return;
    }
    if (!fs::is_regular_file(resolved, ec)) {
      error(pointer, "texture \"" + texture + "\" does not exist (looked for " + resolved.generic_string() + ")");
      return;
    }
    ImageRGBA8 image;
    std::string why;
    if (!read_png(resolved.string(), &image, &why)) {
      error(pointer, "texture \"" + texture + "\" does not decode as PNG: " + why);
      return;
    }
    if (image.width < kMinHatchTextureSize || image.height < kMinHatchTextureSize ||
        image.width > kMaxHatchTextureSize || image.height > kMaxHatchTextureSize) {
      error(pointer, "texture \"" + texture + "\" is " + std::to_string(image.width) + "x" +
                         std::to_string(image.height) + "; a hatch texture needs sides from " +
                         std::to_string(kMinHatchTextureSize) + " to " + std::to_string(kMaxHatchTextureSize));
      return;
    }
    src.resolved_path = resolved.generic_string();
  }

  const PresetReadOptions& options_;
};

}  // namespace

void read_hatching_section(const JsonDocument& doc, const nlohmann::json& root, const PresetReadOptions& options,
                           Diagnostics& diags, HatchStyle& out) {
  HatchingReader(doc, diags, options).read(root, out);
}

}  // namespace toonc
