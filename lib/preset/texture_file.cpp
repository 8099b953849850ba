#include "preset/texture_file.h"

#include <filesystem>

#include "image/image.h"
#include "io/file_io.h"
#include "preset/hatching_section.h"

namespace toonc {

namespace fs = std::filesystem;

CheckedTexture check_texture_file(const TextureFileRequest& req, const PresetReadOptions& options) {
  CheckedTexture out;
  const std::string& texture = req.texture;
  const std::string quoted = "texture \"" + texture + "\"";
  auto fail = [&](std::string message) {
    out.error = std::move(message);
    return out;
  };
  if (texture.empty()) return fail("the texture path is empty; give a PNG path relative to the preset file");
  if (texture.find('\0') != std::string::npos)  // "a\u0000.png" would end with .png but open "a"
    return fail(quoted + " has a NUL character in its path");
  fs::path given(texture);
  fs::path preset_dir = fs::path(req.preset_file).parent_path();
  fs::path resolved = (given.is_absolute() ? given : preset_dir / given).lexically_normal();
  fs::path inside = given.lexically_normal();
  bool escapes = given.is_absolute() || (!inside.empty() && *inside.begin() == "..");
  if (escapes && !options.allow_outside_paths)
    return fail("texture path \"" + texture + "\" leaves the preset's folder; keep textures beside the preset "
                "or pass --allow-outside-paths");
  if (resolved.extension() != ".png") return fail(quoted + " is not a .png file");
  CheckedReadOptions read_options;
  read_options.max_bytes = kMaxPngBytes;
  read_options.what = quoted;
  if (!options.allow_outside_paths) read_options.must_stay_in = preset_dir.empty() ? "." : preset_dir.string();
  CheckedRead file = read_checked_file(resolved.string(), read_options);
  if (!file.ok)
    return fail(file.outside   ? file.error + "; keep textures beside the preset or pass --allow-outside-paths"
                : file.missing ? file.error + " (looked for " + resolved.generic_string() + ")"
                               : file.error);
  std::vector<uint8_t> bytes(file.bytes.begin(), file.bytes.end());
  std::string why;
  int width = 0, height = 0;
  if (!png_dimensions(bytes, &width, &height, &why)) return fail(quoted + " does not decode as PNG: " + why);
  // The size from the header, before a pixel is allocated: a 70-byte file may claim 30000 x 30000.
  if (width < req.min_side || height < req.min_side || width > req.max_side || height > req.max_side)
    return fail(quoted + " is " + std::to_string(width) + "x" + std::to_string(height) + "; " + req.kind +
                " needs sides from " + std::to_string(req.min_side) + " to " + std::to_string(req.max_side));
  ImageRGBA8 image;
  if (!decode_png(bytes, &image, &why)) return fail(quoted + " does not decode as PNG: " + why);
  out.ok = true;
  out.resolved_path = resolved.generic_string();
  out.width = width;
  out.height = height;
  out.png_color_type = bytes.size() > 25 ? bytes[25] : -1;  // 8-byte signature, IHDR length, type, w, h, depth
  out.bytes = std::move(bytes);
  return out;
}

}  // namespace toonc
