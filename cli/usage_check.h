// Command-line mistakes said plainly, before CLI11 parses: an option the command does not have
// is "unknown option `--tagret`; did you mean `--target`?" (CLI11 alone lets the misspelled
// option's value reach the positional arguments and reports "File does not exist: glsl").
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace toonc::cli {

// The first unknown option in argv, as a message; empty when every option is known.
std::string find_unknown_option(CLI::App& app, int argc, char** argv);

// The closest of `candidates` to `word` within a small edit distance, or "".
std::string closest_name(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace toonc::cli
