// Each command lives in its own cmd_*.cpp and registers itself here at static-init time, so
// adding a command touches no other file. A command adds a CLI11 subcommand and returns the
// function to run when that subcommand was chosen.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <vector>

namespace toonc::cli {

struct GlobalOptions {
  bool json = false;  // machine-readable report on stdout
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
