// toonc: the command line. Parses arguments and runs one command; all work is in lib/.
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command_registry.h"
#include "diagnostics_format.h"
#include "exit_codes.h"
#include "preset_runs.h"
#include "usage_check.h"

namespace toonc::cli {

std::vector<RegisteredCommand>& command_registry() {
  static std::vector<RegisteredCommand> commands;
  return commands;
}

bool GlobalOptions::show_progress() const { return progress || (!machine() && ::isatty(2)); }

namespace {

// Which report a bad command line gets: argv is not parsed yet, so look for the flags directly.
std::string requested_format(int argc, char** argv) {
  std::string format = "text";
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--") break;
    if (a == "--json") format = "json";
    if (a == "--diagnostics-format" && i + 1 < argc) format = argv[i + 1];
    if (a.rfind("--diagnostics-format=", 0) == 0) format = a.substr(std::strlen("--diagnostics-format="));
  }
  return format;
}

// A usage error as the report the caller asked for: CI parsing --json or SARIF gets one too.
int usage_error(const std::string& message, int argc, char** argv) {
  std::string format = requested_format(argc, argv);
  if (format == "json") {
    nlohmann::ordered_json j = {{"ok", false}, {"exit_code", int(kUsageError)}, {"error", message}, {"usage_error", true}};
    std::cout << j.dump(2) << "\n";
  } else if (format == "sarif") {
    std::cout << sarif_log({}, kUsageError, message) << "\n";
  } else {
    std::cerr << "toonc: error: " << message << "\n";
  }
  return kUsageError;
}

}  // namespace
}  // namespace toonc::cli

int main(int argc, char** argv) {
  using namespace toonc::cli;
  CLI::App app{"toonc: compiles a toon style preset to validated Godot 4, GLSL and HLSL shaders"};
  app.set_version_flag("--version", std::string("toonc ") + TOONC_VERSION);
  app.require_subcommand(1);
  app.fallthrough();
  GlobalOptions global;
  app.add_flag("--json", global.json, "Print a machine-readable JSON report on stdout");
  app.add_option("--diagnostics-format", global.diagnostics_format,
                 "text (stderr), json (the --json report) or sarif (a SARIF 2.1.0 log on stdout)")
      ->check(CLI::IsMember({"text", "json", "sarif"}));
  app.add_flag("--progress", global.progress, "Print `[i/N] preset` on stderr before each preset (default: when stderr is a terminal)");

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

  std::string unknown = find_unknown_option(app, argc, argv);
  if (!unknown.empty()) return usage_error(unknown, argc, argv);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (requested_format(argc, argv) == "text") {
      app.exit(e);
      return kUsageError;
    }
    return usage_error(e.what(), argc, argv);
  }
  if (global.diagnostics_format == "json") global.json = true;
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
