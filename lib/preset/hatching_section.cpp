#include "preset/hatching_section.h"

#include <filesystem>

#include "image/image.h"
#include "io/file_io.h"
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

  // Resolves `texture` against the preset's folder, reads the file it names once (lib/io:
  // one descriptor, checked with fstat and, unless --allow-outside-paths, for lying inside the
  // preset's folder) and checks those bytes; they are what the build ships.
  void check_texture_file(const std::string& pointer, const std::string& texture, HatchSource& src) {
    const std::string quoted = "texture \"" + texture + "\"";
    if (texture.empty()) {
      error(pointer, "`texture` is empty; give \"generated\" or a PNG path relative to the preset file");
      return;
    }
    if (texture.find('\0') != std::string::npos) {  // "a\u0000.png" would end with .png but open "a"
      error(pointer, quoted + " has a NUL character in its path");
      return;
    }
    fs::path given(texture);
    fs::path preset_dir = fs::path(doc_.file()).parent_path();
    fs::path resolved = (given.is_absolute() ? given : preset_dir / given).lexically_normal();
    fs::path inside = given.lexically_normal();
    bool escapes = given.is_absolute() || (!inside.empty() && *inside.begin() == "..");
    if (escapes && !options_.allow_outside_paths) {
      error(pointer, "texture path \"" + texture + "\" leaves the preset's folder; keep textures beside the preset "
                     "or pass --allow-outside-paths");
      return;
    }
    if (resolved.extension() != ".png") {
      error(pointer, quoted + " is not a .png file");
      return;
    }
    CheckedReadOptions read_options;
    read_options.max_bytes = kMaxPngBytes;
    read_options.what = quoted;
    if (!options_.allow_outside_paths) read_options.must_stay_in = preset_dir.empty() ? "." : preset_dir.string();
    CheckedRead file = read_checked_file(resolved.string(), read_options);
    if (!file.ok) {
      error(pointer, file.outside   ? file.error + "; keep textures beside the preset or pass --allow-outside-paths"
                     : file.missing ? file.error + " (looked for " + resolved.generic_string() + ")"
                                    : file.error);
      return;
    }
    std::vector<uint8_t> bytes(file.bytes.begin(), file.bytes.end());
    std::string why;
    int width = 0, height = 0;
    if (!png_dimensions(bytes, &width, &height, &why)) {
      error(pointer, quoted + " does not decode as PNG: " + why);
      return;
    }
    // The size from the header, before a pixel is allocated: a 70-byte file may claim 30000 x 30000.
    if (width < kMinHatchTextureSize || height < kMinHatchTextureSize || width > kMaxHatchTextureSize ||
        height > kMaxHatchTextureSize) {
      error(pointer, quoted + " is " + std::to_string(width) + "x" + std::to_string(height) +
                         "; a hatch texture needs sides from " + std::to_string(kMinHatchTextureSize) + " to " +
                         std::to_string(kMaxHatchTextureSize));
      return;
    }
    ImageRGBA8 image;
    if (!decode_png(bytes, &image, &why)) {
      error(pointer, quoted + " does not decode as PNG: " + why);
      return;
    }
    src.resolved_path = resolved.generic_string();
    src.png = std::move(bytes);
  }

  const PresetReadOptions& options_;
};

}  // namespace

void read_hatching_section(const JsonDocument& doc, const nlohmann::json& root, const PresetReadOptions& options,
                           Diagnostics& diags, HatchStyle& out) {
  HatchingReader(doc, diags, options).read(root, out);
}

}  // namespace toonc
