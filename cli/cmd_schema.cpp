// `toonc schema [--scene]`: prints the preset (or scene) JSON Schema, the same bytes as the file in
// style_presets/.
#include <iostream>

#include "command_registry.h"
#include "emit/template.h"
#include "exit_codes.h"

namespace toonc::cli {
namespace {

CommandRegistrar schema_command(30, [](CLI::App& app, const GlobalOptions&) -> CommandRun {
  auto scene = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("schema", "Print the preset JSON Schema (or, with --scene, the scene schema)");
  cmd->add_flag("--scene", *scene, "Print the scene description schema instead");
  return [scene] {
    std::cout << embedded_file(*scene ? "style_presets/toonc.scene.schema.json" : "style_presets/toonc.schema.json");
    return static_cast<int>(kOk);
  };
});

}  // namespace
}  // namespace toonc::cli
