#include "emit/template.h"

#include <stdexcept>
#include <vector>

namespace toonc {

const std::map<std::string, std::string_view>& embedded_files();

std::string_view embedded_file(const std::string& path) {
  auto& files = embedded_files();
  auto it = files.find(path);
  if (it == files.end()) throw std::runtime_error("no embedded file `" + path + "`");
  return it->second;
}

namespace {

struct Tag {
  char kind;         // '#', '^', '/', or 0 for a value
  std::string name;
  size_t begin, end; // the tag's extent in the text, braces included
};

bool line_holds_only(std::string_view text, size_t begin, size_t end, size_t& line_begin, size_t& line_end) {
  line_begin = begin;
  while (line_begin > 0 && (text[line_begin - 1] == ' ' || text[line_begin - 1] == '\t')) --line_begin;
  if (line_begin > 0 && text[line_begin - 1] != '\n') return false;
  line_end = end;
  while (line_end < text.size() && (text[line_end] == ' ' || text[line_end] == '\t' || text[line_end] == '\r')) ++line_end;
  if (line_end < text.size() && text[line_end] != '\n') return false;
  if (line_end < text.size()) ++line_end;  // swallow the newline
  return true;
}

}  // namespace

std::string render_template(std::string_view text, const TemplateContext& ctx, const std::string& name,
                            std::vector<size_t>* origin) {
  std::string out;
  // Appends a piece of the template that starts at offset `from`.
  auto append = [&](std::string_view piece, size_t from) {
    out.append(piece);
    if (origin)
      for (size_t i = 0; i < piece.size(); ++i) origin->push_back(from + i);
  };
  out.reserve(text.size() * 2);
  struct Open {
    std::string name;
    bool emitting_before;
  };
  std::vector<Open> stack;
  bool emitting = true;
  size_t pos = 0;
  int line = 1;
  auto fail = [&](const std::string& msg) {
    throw std::runtime_error(name + ":" + std::to_string(line) + ": template error: " + msg);
  };
  while (pos < text.size()) {
    size_t open = text.find("{{", pos);
    if (open == std::string_view::npos) {
      if (emitting) append(text.substr(pos), pos);
      break;
    }
    size_t close = text.find("}}", open);
    if (close == std::string_view::npos) fail("unclosed `{{`");
    for (size_t i = pos; i < open; ++i) line += text[i] == '\n';
    Tag tag;
    std::string body(text.substr(open + 2, close - open - 2));
    tag.kind = (body[0] == '#' || body[0] == '^' || body[0] == '/') ? body[0] : 0;
    tag.name = tag.kind ? body.substr(1) : body;
    tag.begin = open;
    tag.end = close + 2;

    size_t line_begin, line_end;
    bool standalone = tag.kind && line_holds_only(text, tag.begin, tag.end, line_begin, line_end);
    size_t text_end = standalone ? line_begin : tag.begin;
    if (emitting) append(text.substr(pos, text_end - pos), pos);
    pos = standalone ? line_end : tag.end;
    if (standalone && line_end > tag.end) ++line;

    if (tag.kind == 0) {
      auto it = ctx.values.find(tag.name);
      if (it == ctx.values.end()) fail("no value for `{{" + tag.name + "}}`");
      if (emitting) {
        out += it->second;
        if (origin) origin->insert(origin->end(), it->second.size(), tag.begin);
      }
    } else if (tag.kind == '/') {
      if (stack.empty() || stack.back().name != tag.name) fail("`{{/" + tag.name + "}}` closes no open section");
      emitting = stack.back().emitting_before;
      stack.pop_back();
    } else {
      if (!ctx.known_flags.count(tag.name)) fail("unknown flag `" + tag.name + "`");
      bool on = ctx.flags.count(tag.name) != 0;
      stack.push_back({tag.name, emitting});
      emitting = emitting && (tag.kind == '#' ? on : !on);
    }
  }
  if (!stack.empty()) fail("section `" + stack.back().name + "` is never closed");
  return out;
}

}  // namespace toonc
