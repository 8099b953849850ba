// toonc: the command line. Parses arguments and runs one command; all work is in lib/.
#include <algorithm>
#include <iostream>

#include "command_registry.h"
#include "exit_codes.h"
#include "preset_runs.h"

namespace toonc::cli {

std::vector<RegisteredCommand>& command_registry() {
  static std::vector<RegisteredCommand> commands;
  return commands;
}

}  // namespace toonc::cli

int main(int argc, char** argv) {
  using namespace toonc::cli;
  CLI::App app{"toonc: compiles a toon style preset to validated Godot 4, GLSL and HLSL shaders"};
  app.set_version_flag("--version", std::string("toonc ") + TOONC_VERSION);
  app.require_subcommand(1);
  app.fallthrough();
  GlobalOptions global;
  app.add_flag("--json", global.json, "Print a machine-readable JSON report on stdout");

  auto& commands = command_registry();
  std::sort(commands.begin(), commands.end(),
            [](const RegisteredCommand& a, const RegisteredCommand& b) { return a.order < b.order; });
  std::vector<std::pair<CLI::App*, CommandRun>> runs;
  for (auto& command : commands) {
    size_t before = app.get_subcommands({}).size();
    CommandRun run = command.setup(app, global);
    auto subs = app.get_subcommands({});
    if (subs.size() > before) runs.emplace_back(subs.back(), std::move(run));
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kUsageError;
  }
  for (auto& [sub, run] : runs) {
    if (sub->parsed()) {
      try {
        return run();
      } catch (const std::exception& e) {
        // --json promises a report on stdout and nothing on stderr, even for an internal error.
        if (global.json) std::cout << error_report(kInternalError, e.what(), toonc::Diagnostics{}) << "\n";
        else std::cerr << "toonc: error: " << toonc::printable_text(e.what()) << "\n";
        return kInternalError;
      }
    }
  }
  return kUsageError;
}
