#include "test_support.h"

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace toonc::test {

std::string source_path(const std::string& relative) { return std::string(TOONC_SOURCE_DIR) + "/" + relative; }

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> bundled_presets() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(source_path("style_presets"))) {
    auto name = e.path().filename().string();
    bool schema = name.size() > 12 && name.compare(name.size() - 12, 12, ".schema.json") == 0;
    if (e.path().extension() == ".json" && !schema) out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

int run_cli(const std::string& args, std::string* out, std::string* err) {
  auto dir = std::filesystem::temp_directory_path() / ("toonc_cli_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::string out_file = (dir / "stdout").string(), err_file = (dir / "stderr").string();
  std::string cmd = std::string(TOONC_CLI_PATH) + " " + args + " >" + out_file + " 2>" + err_file;
  int status = std::system(cmd.c_str());
  if (out) *out = read_text(out_file);
  if (err) *err = read_text(err_file);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace toonc::test
