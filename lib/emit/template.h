// A small, strict template language for the target skeletons in templates/:
//   {{name}}                   replaced by a value
//   {{#flag}} ... {{/flag}}    kept when the flag is on
//   {{^flag}} ... {{/flag}}    kept when the flag is off
// A line that holds only a section tag disappears entirely, so switched-off features leave no
// blank lines. An unknown name or flag, or an unclosed section, throws: a template can never
// silently print a hole.
#pragma once

#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace toonc {

struct TemplateContext {
  std::map<std::string, std::string> values;
  std::set<std::string> known_flags;  // every flag a template may test
  std::set<std::string> flags;        // the flags that are on

  void set_flag(const std::string& name, bool on) {
    known_flags.insert(name);
    if (on) flags.insert(name);
    else flags.erase(name);
  }
};

// `name` is the template's path, for error messages. With `origin`, also where each character of
// the result comes from: its offset in `text` (a value: its tag's offset), so that a checker of
// the result (lib/shading_lang) can name the template's own line.
std::string render_template(std::string_view text, const TemplateContext& ctx, const std::string& name,
                            std::vector<size_t>* origin = nullptr);

// A template compiled into the binary (templates/**, see cmake/embed_files.cmake), by its path
// relative to the repository root, e.g. "templates/glsl/toon.frag".
std::string_view embedded_file(const std::string& path);

}  // namespace toonc
