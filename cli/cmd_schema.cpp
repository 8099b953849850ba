// `toonc schema`: prints the preset JSON Schema (the same file as style_presets/toonc.schema.json).
#include <iostream>

#include "command_registry.h"
#include "emit/template.h"
#include "exit_codes.h"

namespace toonc::cli {
namespace {

CommandRegistrar schema_command(30, [](CLI::App& app, const GlobalOptions&) -> CommandRun {
  app.add_subcommand("schema", "Print the preset JSON Schema");
  return [] {
    std::cout << embedded_file("style_presets/toonc.schema.json");
    return static_cast<int>(kOk);
  };
});

}  // namespace
}  // namespace toonc::cli
