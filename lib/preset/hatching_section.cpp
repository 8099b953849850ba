#include "preset/hatching_section.h"

#include <filesystem>

#include "image/image.h"
#include "io/file_io.h"
#include "preset/field_reader.h"

namespace toonc {
namespace {

namespace fs = std::filesystem;

class HatchingReader : FieldReader {
 public:
  HatchingReader(const JsonDocument& doc, Diagnostics& diags, const PresetReadOptions& options)
      : FieldReader(doc, diags), options_(options) {}

  void read(const json& root, HatchStyle& h) {
    const json* s = section(root, "hatching");
    if (!s) return;
    const std::string p = "/hatching";
    check_keys(*s, p, {"enabled", "passes", "space", "scale", "rotation_degrees", "source", "tone", "shadow_color",
                       "opacity", "light_shade_opacity", "max_density", "edge_softness", "tone_start"});
    h.enabled = boolean(*s, p, "enabled", true);
    h.passes = static_cast<HatchPasses>(choice(*s, p, "passes", {"layered", "folded"}, 0));
    h.space = static_cast<HatchSpace>(choice(*s, p, "space", {"screen", "object"}, 0));
    h.scale = number(*s, p, "scale", h.scale, 0, 100);
    h.rotation_degrees = number(*s, p, "rotation_degrees", h.rotation_degrees, -360, 360);
    h.tone = static_cast<HatchTone>(choice(*s, p, "tone", {"banded", "continuous"}, 0));
    Color ink{h.shadow_color[0], h.shadow_color[1], h.shadow_color[2]};
    color(*s, p, "shadow_color", ink);
    h.shadow_color[0] = ink.r, h.shadow_color[1] = ink.g, h.shadow_color[2] = ink.b;
    h.opacity = number(*s, p, "opacity", h.opacity, 0, 1);
    h.light_shade_opacity = number(*s, p, "light_shade_opacity", h.light_shade_opacity, 0, 1);
    h.max_density = number(*s, p, "max_density", h.max_density, 0, 1);
    h.edge_softness = number(*s, p, "edge_softness", h.edge_softness, 0, 0.5);
    h.tone_start = number(*s, p, "tone_start", h.tone_start, 0, 1);
    if (member(*s, "tone_start") && h.tone != HatchTone::Continuous)
      key_error(p + "/tone_start", "`tone_start` applies only when `tone` is \"continuous\"");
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
    check_keys(*v, p, {"kind", "texture", "pattern", "texture_size"});
    src.kind = static_cast<HatchSourceKind>(
        choice(*v, p, "kind", {"rgb_texture", "threshold_texture", "procedural"}, static_cast<int>(src.kind)));
    src.pattern = static_cast<HatchPattern>(choice(*v, p, "pattern", {"lines", "cross_hatch", "dots"}, 0));
    src.texture_size = integer(*v, p, "texture_size", src.texture_size, 32, 1024);
    if (member(*v, "texture_size") && (src.texture_size & (src.texture_size - 1)) != 0)
      error(p + "/texture_size", "`texture_size` must be a power of two (tileable mip chain), got " +
                                     std::to_string(src.texture_size));
    if (src.kind == HatchSourceKind::Procedural) {
      if (member(*v, "texture"))
        key_error(p + "/texture", "`texture` is used only by the texture kinds; a procedural pattern needs none");
      if (member(*v, "texture_size"))
        key_error(p + "/texture_size", "`texture_size` is used only by generated textures");
      return;
    }
    std::string texture = string_value(*v, p, "texture", "generated");
    if (texture == "generated") return;
    src.generated = false;
    src.texture_path = texture;
    if (member(*v, "texture_size"))
      key_error(p + "/texture_size", "`texture_size` is used only when `texture` is \"generated\"");
    if (member(*v, "pattern"))
      key_error(p + "/pattern", "`pattern` is used only by procedural and generated patterns, not by a PNG file");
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
