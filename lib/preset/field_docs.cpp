#include "preset/field_docs.h"

#include <cmath>
#include <sstream>
#include <vector>

#include "style/preset_fields.h"

namespace toonc {
namespace {

constexpr std::string_view kBlockStart = "<!-- toonc:fields ";
constexpr std::string_view kBlockEnd = "<!-- toonc:end -->";

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string code(std::string_view text) { return "`" + std::string(text) + "`"; }

std::string quoted_choices(std::string_view values, std::string_view separator) {
  std::string out;
  for (std::string_view v : split_choices(values)) out += (out.empty() ? "" : std::string(separator)) + code("\"" + std::string(v) + "\"");
  return out;
}

// True when `f` lies under `section` with no section of its own table in between.
bool in_table_of(const FieldDef& f, std::string_view section) {
  if (f.path.size() <= section.size() || f.path.substr(0, section.size()) != section || f.path[section.size()] != '/')
    return false;
  for (std::string_view p = field_parent(f.path); p.size() > section.size(); p = field_parent(p))
    if (const FieldDef* parent = find_preset_field(p); parent && parent->doc_table) return false;
  return true;
}

std::string field_name(const FieldDef& f, std::string_view section) {
  std::string name(f.path.substr(section.size() + 1));
  for (char& c : name)
    if (c == '/') c = '.';
  return code(name);
}

std::string type_and_range(const std::vector<const FieldDef*>& rows) {
  const FieldDef& f = *rows.front();
  auto range = [](const FieldDef& r) { return "[" + format_number(r.min) + ", " + format_number(r.max) + "]"; };
  switch (f.type) {
    case FieldType::Section: return "object";
    case FieldType::Number: {
      bool one_range = true;
      for (const FieldDef* r : rows) one_range = one_range && r->min == f.min && r->max == f.max;
      if (one_range) return "number " + range(f);
      std::string out = "number";
      for (const FieldDef* r : rows) out += (r == rows.front() ? " " : ", ") + range(*r) + " for " + quoted_choices(r->when.values, " or ");
      return out;
    }
    case FieldType::Integer: return "integer " + range(f) + (f.power_of_two ? ", a power of two" : "");
    case FieldType::Boolean: return "boolean";
    case FieldType::Choice: return quoted_choices(f.choices, ", ");
    case FieldType::Color: return "color";
    case FieldType::Text: return "string";
    case FieldType::Bands: return "array of " + format_number(f.min) + "–" + format_number(f.max) + " objects";
    case FieldType::Points: return "array of " + format_number(f.min) + "–" + format_number(f.max) + " `[x, y]`";
  }
  return "";
}

std::string color_text(const std::array<double, 3>& c) {
  return "[" + format_number(c[0]) + ", " + format_number(c[1]) + ", " + format_number(c[2]) + "]";
}

std::string default_column(const FieldDef& f) {
  if (!f.doc_default.empty()) return std::string(f.doc_default);
  switch (f.type) {
    case FieldType::Number:
    case FieldType::Integer: return code(format_number(f.number));
    case FieldType::Boolean: return code(f.number != 0 ? "true" : "false");
    case FieldType::Choice: return code("\"" + std::string(f.text) + "\"");
    case FieldType::Color: return code(color_text(f.color));
    case FieldType::Text: return f.text.empty() ? "—" : code("\"" + std::string(f.text) + "\"");
    default: return "—";
  }
}

std::string condition_text(const FieldCondition& c) {
  return code(field_key(c.field)) + " is " + quoted_choices(c.values, " or ");
}

std::string applies_column(const FieldDef& f) {
  std::vector<std::string> parts;
  for (const FieldCondition* c : {&f.when, &f.when_also}) {
    if (c->empty() || f.variant) continue;
    std::string text = condition_text(*c);
    parts.push_back(c->only_value.empty() ? text : code("\"" + std::string(c->only_value) + "\"") + " only when " + text);
  }
  if (!f.zero_refused.empty()) parts.push_back("0 refused while " + condition_text(f.zero_refused));
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : "; ") + p;
  return out.empty() ? "—" : out;
}

std::string becomes_column(const FieldDef& f) {
  std::string out;
  if (!f.uniform.empty()) {
    std::string name(f.uniform.name);
    size_t at = name.find("{}");
    if (at != std::string::npos) name.replace(at, 2, "<i>");
    out = code(name);
    const FieldUniform& u = f.uniform;
    if (u.own_hint)
      out += " (inspector [" + format_number(u.hint_min) + ", " +
             (u.hint_grows ? "max(" + format_number(u.hint_max) + ", value)" : format_number(u.hint_max)) + "])";
  }
  if (!f.doc_becomes.empty()) out += (out.empty() ? "" : " ") + std::string(f.doc_becomes);
  if (out.empty() && f.doc_table) out = "see below";
  return out.empty() ? "—" : out;
}

std::string escaped(std::string_view text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

std::string field_table_markdown(std::string_view section) {
  std::string out = "| field | meaning | type / range | default | applies when | becomes |\n|---|---|---|---|---|---|\n";
  std::span<const FieldDef> all = preset_fields();
  for (size_t i = 0; i < all.size(); ++i) {
    const FieldDef& f = all[i];
    if (!in_table_of(f, section)) continue;
    std::vector<const FieldDef*> rows{&f};
    while (i + 1 < all.size() && all[i + 1].path == f.path) rows.push_back(&all[++i]);
    if (f.type == FieldType::Section && !f.doc_table && f.doc_default.empty() && !f.required) continue;  // its fields are rows
    out += "| " + field_name(f, section) + " | " + escaped(f.doc) + " | " + escaped(type_and_range(rows)) + " | " +
           escaped(default_column(f)) + " | " + escaped(applies_column(f)) + " | " + escaped(becomes_column(f)) + " |\n";
  }
  return out;
}

std::string refresh_field_tables(const std::string& markdown) {
  std::string out;
  size_t pos = 0;
  for (size_t start; (start = markdown.find(kBlockStart, pos)) != std::string::npos;) {
    size_t header_end = markdown.find("-->", start);
    size_t end = markdown.find(kBlockEnd, header_end);
    if (header_end == std::string::npos || end == std::string::npos) break;
    std::string section = markdown.substr(start + kBlockStart.size(), header_end - start - kBlockStart.size());
    while (!section.empty() && section.back() == ' ') section.pop_back();
    if (section == "/") section.clear();
    out += markdown.substr(pos, header_end + 3 - pos) + "\n" + field_table_markdown(section);
    pos = end;
  }
  return out + markdown.substr(pos);
}

}  // namespace toonc
