#include "usage_check.h"

#include <algorithm>
#include <cctype>

#include "preset/field_reader.h"

namespace toonc::cli {
namespace {

// Every spelling of `app`'s options ("--target", "-o").
std::vector<std::string> option_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::Option* o : app.get_options()) {
    for (const auto& l : o->get_lnames()) names.push_back("--" + l);
    for (const auto& s : o->get_snames()) names.push_back("-" + s);
  }
  return names;
}

bool looks_like_number(const std::string& s) {
  return s.size() > 1 && s[0] == '-' && (std::isdigit(static_cast<unsigned char>(s[1])) || s[1] == '.');
}

}  // namespace

std::string closest_name(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  size_t best_distance = std::max<size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    size_t d = field_reader_detail::edit_distance(word, c);  // the preset reader's "did you mean"
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

std::string find_unknown_option(CLI::App& app, int argc, char** argv) {
  std::vector<std::string> known = option_names(app);  // the global ones, valid anywhere (fallthrough)
  std::string command;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--") break;  // what follows is positional
    if (arg.size() < 2 || arg[0] != '-' || looks_like_number(arg)) {
      if (command.empty()) {
        for (const CLI::App* sub : app.get_subcommands({})) {
          if (sub->get_name() != arg) continue;
          command = arg;
          auto more = option_names(*sub);
          known.insert(known.end(), more.begin(), more.end());
        }
      }
      continue;
    }
    std::string name = arg.substr(0, arg.find('='));
    if (name.size() > 2 && name[1] != '-') name = name.substr(0, 2);  // -oDIR, -j4
    if (std::find(known.begin(), known.end(), name) != known.end()) continue;
    std::string message = "unknown option `" + name + "`" + (command.empty() ? "" : " for `" + command + "`");
    std::string guess = closest_name(name, known);
    if (!guess.empty()) message += "; did you mean `" + guess + "`?";
    return message + " (see `toonc " + (command.empty() ? "" : command + " ") + "--help`)";
  }
  return "";
}

}  // namespace toonc::cli
