// Helpers shared by the tests: repository paths, file reading, the bundled presets.
#pragma once

#include <string>
#include <vector>

namespace toonc::test {

std::string source_path(const std::string& relative);  // TOONC_SOURCE_DIR/relative
std::string read_text(const std::string& path);
std::vector<std::string> bundled_presets();             // style_presets/*.json except the *.schema.json files

// Runs the toonc CLI with `args`; returns its exit code and fills stdout/stderr.
int run_cli(const std::string& args, std::string* out = nullptr, std::string* err = nullptr);

}  // namespace toonc::test
