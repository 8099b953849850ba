// `toonc schema [--scene]`: prints the preset JSON Schema, generated from the field table (the
// committed style_presets/toonc.schema.json is its output), or the scene schema.
// `toonc schema --refresh-docs FILE...` rewrites the field tables generated into those docs
// (docs/preset.md, docs/hatching.md) after a change to the field table.
#include <fstream>
#include <iostream>

#include "command_registry.h"
#include "emit/template.h"
#include "exit_codes.h"
#include "io/file_io.h"
#include "preset/field_docs.h"
#include "preset/preset_schema.h"

namespace toonc::cli {
namespace {

struct SchemaArgs {
  bool scene = false;
  std::vector<std::string> refresh_docs;
};

int refresh_docs(const std::vector<std::string>& paths) {
  for (const std::string& path : paths) {
    std::string text;
    if (!read_file_text(path, &text)) {
      std::cerr << path << ": error: cannot read the file\n";
      return kUsageError;
    }
    std::string refreshed = refresh_field_tables(text);
    if (refreshed != text) std::ofstream(path, std::ios::binary) << refreshed;
  }
  return kOk;
}

CommandRegistrar schema_command(30, [](CLI::App& app, const GlobalOptions&) -> CommandRun {
  auto args = std::make_shared<SchemaArgs>();
  auto* cmd = app.add_subcommand("schema", "Print the preset JSON Schema (or, with --scene, the scene schema)");
  cmd->add_flag("--scene", args->scene, "Print the scene description schema instead");
  cmd->add_option("--refresh-docs", args->refresh_docs,
                  "Rewrite the field tables generated into these Markdown files (between toonc:fields markers)")
      ->check(CLI::ExistingFile);
  return [args] {
    if (!args->refresh_docs.empty()) return refresh_docs(args->refresh_docs);
    if (args->scene) std::cout << embedded_file("style_presets/toonc.scene.schema.json");
    else std::cout << preset_schema_text();
    return static_cast<int>(kOk);
  };
});

}  // namespace
}  // namespace toonc::cli
