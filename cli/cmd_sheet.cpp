// `toonc sheet PRESET... -o sheet.png`: a contact sheet, one labelled row per preset with its
// look on the sphere and on the cube (the cube shows the hard-edge outline gaps), so a person
// can compare every look at once. Nothing generated is committed; docs/rendering.md shows how
// to make one.
#include <filesystem>
#include <iostream>

#include "command_registry.h"
#include "exit_codes.h"
#include "image/compose.h"
#include "image/image.h"
#include "render/preset_input.h"
#include "render_setup.h"

namespace toonc::cli {
namespace {

struct SheetArgs {
  std::vector<std::string> presets;
  std::string out = "sheet.png";
  std::string target = "glsl";
  std::string device;
  int size = 160;
  int aa = 4;
};

std::vector<render::Scene> sheet_scenes(int size) {
  render::Scene sphere = render::make_sphere_scene(size);
  sphere.objects[0].tess = 96;
  render::Scene cube = render::make_sphere_scene(size);
  cube.objects[0].mesh = render::MeshKind::Cube;
  cube.objects[0].tess = 2;
  cube.objects[0].rotate_y_degrees = 35;
  cube.camera.eye = {0, 1.8, 3.6};
  return {sphere, cube};
}

int run_sheet(const SheetArgs& a) {
  int code = kOk;
  auto renderer = open_renderer(a.device, &code);
  if (!renderer) return code;
  const int label_h = 14;
  std::vector<ImageRGBA8> rows;
  for (const std::string& preset : a.presets) {
    BuildResult build;
    if (!compile_for_render(preset, &build, &code)) return code;
    render::RenderInput input;
    std::string error;
    if (!render::make_render_input(build, parse_render_target(a.target), &input, &error)) {
      std::cerr << "toonc: error: " << error << "\n";
      return kValidationFailed;
    }
    std::vector<ImageRGBA8> cells;
    for (const render::Scene& scene : sheet_scenes(a.size)) {
      render::RenderOptions options;
      options.samples = a.aa;
      render::RenderOutput out;
      render::RenderError rerr;
      if (!renderer->render(scene, input, options, &out, &rerr)) {
        std::cerr << "toonc: error: " << preset << ": " << rerr.message << "\n";
        return render_error_exit_code(rerr);
      }
      cells.push_back(out.image);
    }
    const uint8_t bg[4] = {32, 32, 36, 255}, ink[4] = {235, 235, 235, 255};
    ImageRGBA8 row = tile_images(cells, int(cells.size()), 1, 2, bg);
    ImageRGBA8 labelled(row.width, row.height + label_h);
    for (size_t i = 0; i < labelled.pixels.size(); i += 4) std::copy(bg, bg + 4, &labelled.pixels[i]);
    for (int y = 0; y < row.height; ++y) std::copy(row.at(0, y), row.at(0, y) + row.width * 4, labelled.at(0, y + label_h));
    draw_text(&labelled, 4, 4, build.style.name, ink, 1);
    rows.push_back(std::move(labelled));
    std::cerr << "sheet: " << build.style.name << "\n";
  }
  const uint8_t bg[4] = {32, 32, 36, 255};
  ImageRGBA8 sheet = tile_images(rows, rows.size() > 3 ? 2 : 1, 1, 4, bg);
  std::string error;
  if (!write_png(a.out, sheet, &error)) {
    std::cerr << "toonc: error: " << error << "\n";
    return kInternalError;
  }
  std::cout << "wrote " << a.out << " (" << rows.size() << " presets, " << sheet.width << "x" << sheet.height << ")\n";
  return kOk;
}

CommandRegistrar sheet_command(60, [](CLI::App& app, const GlobalOptions&) -> CommandRun {
  auto a = std::make_shared<SheetArgs>();
  auto* cmd = app.add_subcommand("sheet", "Render every given preset on a sphere and a cube into one labelled PNG");
  cmd->add_option("presets", a->presets, "Preset files (JSON)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", a->out, "Output PNG")->capture_default_str();
  cmd->add_option("--target", a->target, "Shader language")->check(CLI::IsMember({"glsl", "hlsl"}))->capture_default_str();
  cmd->add_option("--device", a->device, "Use the Vulkan device whose name contains this text");
  cmd->add_option("--size", a->size, "Cell size in pixels")->check(CLI::Range(16, 1024))->capture_default_str();
  cmd->add_option("--aa", a->aa, "MSAA samples")->check(CLI::IsMember({1, 2, 4, 8}))->capture_default_str();
  return [a] { return run_sheet(*a); };
});

}  // namespace
}  // namespace toonc::cli
