// The one check every texture a preset names goes through (hatching's PNG, every map): the path
// resolves against the preset's folder and stays inside it unless --allow-outside-paths; the file
// is read once (lib/io/file_io.h) and those bytes must decode as a PNG of a sane size. What the
// build ships is these bytes, never the path read again.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace toonc {

struct PresetReadOptions;

struct TextureFileRequest {
  std::string texture;      // the path as the preset writes it
  std::string preset_file;  // the preset's own path (its folder anchors relative paths)
  std::string kind;         // how size errors name it: "a hatch texture", "a map"
  int min_side = 1, max_side = 4096;
};

struct CheckedTexture {
  bool ok = false;
  std::string error;          // one sentence naming the texture, when !ok
  std::string resolved_path;  // generic form
  std::vector<uint8_t> bytes;
  int width = 0, height = 0;
  int png_color_type = -1;    // IHDR: 0 gray, 2 RGB, 3 palette, 4 gray + alpha, 6 RGBA
};

CheckedTexture check_texture_file(const TextureFileRequest& request, const PresetReadOptions& options);

}  // namespace toonc
