#include "usage_check.h"

#include <algorithm>
#include <cctype>

namespace toonc::cli {
namespace {

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      // A swap of two neighbours (`tagret`) counts as one edit, not two.
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) row[j] = std::min(row[j], diagonal);
      diagonal = above;
    }
  }
  return row[b.size()];
}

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
    size_t d = edit_distance(word, c);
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
