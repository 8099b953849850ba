// Each command lives in its own cmd_*.cpp and registers itself here at static-init time, so
// adding a command touches no other file. A command adds a CLI11 subcommand and returns the
// function to run when that subcommand was chosen.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace toonc::cli {

struct GlobalOptions {
  bool json = false;  // machine-readable report on stdout
  std::string diagnostics_format = "text";  // --diagnostics-format: text, json (= --json) or sarif
  bool progress = false;                    // --progress: `[i/N] preset` on stderr even when not a terminal

  bool sarif() const { return diagnostics_format == "sarif"; }
  bool machine() const { return json || sarif(); }  // stdout is a report; nothing human on stderr
  bool show_progress() const;                       // --progress, or stderr is a terminal and not machine()
};

using CommandRun = std::function<int()>;
using CommandSetup = std::function<CommandRun(CLI::App& app, const GlobalOptions& global)>;

struct RegisteredCommand {
  int order;  // position in --help
  CommandSetup setup;
};

std::vector<RegisteredCommand>& command_registry();

struct CommandRegistrar {
  CommandRegistrar(int order, CommandSetup setup) {
    command_registry().push_back({order, std::move(setup)});
  }
};

}  // namespace toonc::cli
