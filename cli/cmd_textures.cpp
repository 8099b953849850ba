// `toonc textures PRESET... -o DIR`: writes the textures each preset needs (the hatch pattern,
// generated or the preset's own PNG; the baked band curve) as DIR/<preset name>/textures/*.png,
// the same files `toonc build` writes, without compiling any shader.
#include <filesystem>
#include <iostream>

#include "command_registry.h"
#include "exit_codes.h"
#include "io/file_io.h"
#include "pipeline/pipeline.h"

namespace toonc::cli {
namespace {

namespace fs = std::filesystem;

struct TexturesArgs {
  std::vector<std::string> presets;
  std::string out_dir = "out";
  bool allow_outside_paths = false;
};

// Writes next to the destination and renames, so a reader never sees half a PNG.
bool write_atomically(const fs::path& path, const std::vector<uint8_t>& bytes, std::string* error) {
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  fs::path temp = path;
  temp += ".tmp";
  if (!write_file_text(temp.string(), std::string(bytes.begin(), bytes.end()), error)) return false;
  fs::rename(temp, path, ec);
  if (ec) *error = "cannot rename " + temp.string() + " to " + path.string() + ": " + ec.message();
  return !ec;
}

int run_textures(const TexturesArgs& args, const GlobalOptions&) {
  BuildOptions options;
  options.validate = false;  // no shader is written, so none needs compiling
  options.targets = {Target::Glsl};
  options.preset.allow_outside_paths = args.allow_outside_paths;
  std::vector<BuildResult> results;
  bool bad = false;
  for (const auto& path : args.presets) {
    results.push_back(compile_preset_file(path, options));
    std::cerr << results.back().diagnostics.format();  // escaped when added (lib/diag)
    bad = bad || !results.back().preset_ok || results.back().diagnostics.has_errors();
  }
  if (bad) {
    std::cerr << "toonc: nothing written\n";
    return kBadPreset;
  }
  for (const auto& r : results) {
    if (r.binaries.empty()) std::cout << r.style.name << ": the preset needs no texture\n";
    for (const auto& b : r.binaries) {
      fs::path out = fs::path(args.out_dir) / r.style.name / b.path;
      std::string error;
      if (!write_atomically(out, b.bytes, &error)) {
        std::cerr << "toonc: error: " << error << "\n";
        return kInternalError;
      }
      std::cout << "wrote " << out.generic_string() << "\n";
    }
  }
  return kOk;
}

CommandRegistrar textures_command(25, [](CLI::App& app, const GlobalOptions& global) -> CommandRun {
  auto args = std::make_shared<TexturesArgs>();
  auto* cmd = app.add_subcommand("textures", "Write the textures each preset needs (hatch pattern, band curve) as PNG");
  cmd->add_option("presets", args->presets, "Preset files (JSON)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", args->out_dir, "Output folder: DIR/<preset name>/textures/")->capture_default_str();
  cmd->add_flag("--allow-outside-paths", args->allow_outside_paths,
                "Let a preset's hatch texture path leave the preset's folder");
  return [args, &global] { return run_textures(*args, global); };
});

}  // namespace
}  // namespace toonc::cli
