#include "godot_render_setup.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "exit_codes.h"
#include "render_setup.h"

namespace toonc::cli {
namespace fs = std::filesystem;

bool compile_for_godot_render(const std::string& preset, BuildResult* result, int* exit_code) {
  BuildOptions options;
  options.targets = {Target::Glsl, Target::Hlsl, Target::Godot};
  return compile_validated(preset, options, result, exit_code);
}

bool locate_godot(const std::string& engine_dir, godot_engine::EngineLocation* engine, int* exit_code) {
  std::string missing;
  if (godot_engine::locate_engine(godot_engine::harness_search_dirs(engine_dir), engine, &missing)) return true;
  std::cerr << "toonc: error: " << missing << "\n";
  *exit_code = kEnvironmentMissing;
  return false;
}

GodotWorkDir::GodotWorkDir(const std::string& keep) {
  std::error_code ec;
  if (!keep.empty()) {
    fs::create_directories(keep, ec);
    if (!ec) path_ = fs::absolute(keep).string();
    return;
  }
  std::string tmpl = (fs::temp_directory_path() / "toonc-godot-render-XXXXXX").string();
  if (mkdtemp(tmpl.data())) {
    path_ = tmpl;
    temporary_ = true;
  }
}

GodotWorkDir::~GodotWorkDir() {
  if (!temporary_) return;
  std::error_code ec;
  fs::remove_all(path_, ec);
}

void print_parity(const godot_render::PresetParity& p) {
  for (const auto& d : p.godot.diagnostics) {
    std::cerr << d.file;
    if (d.pos.line > 0) std::cerr << ":" << d.pos.line << ":" << d.pos.col;
    std::cerr << ": " << (d.severity == Severity::Error ? "error" : "warning") << ": " << d.message << "\n";
  }
  if (!p.godot.rendered) {
    std::cout << "godot: " << p.build->style.name << ": no frame came back\n";
    return;
  }
  std::cout << "godot vs glsl: " << p.report.summary() << "\n";
  for (const auto& r : p.probes)
    std::cout << "probe " << r.probe.name << " (" << r.probe.x << "," << r.probe.y << "): error " << r.error
              << (r.pass ? " ok" : " FAIL") << "\n";
  std::cout << (p.pass() ? "Godot matches the GLSL render" : "Godot does NOT match the GLSL render") << "\n";
}

}  // namespace toonc::cli
