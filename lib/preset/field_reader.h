// Typed, range-checked access to the fields of a JsonDocument, shared by the preset and scene
// readers. Each accessor reports a problem at the value's position, keeps the fallback and goes
// on, so every error in a file comes out in one run.
#pragma once

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "diag/diagnostics.h"
#include "preset/json_document.h"
#include "style/style_model.h"

namespace toonc {

namespace field_reader_detail {
using nlohmann::json;

// Levenshtein distance, for "did you mean" suggestions.
inline size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

inline std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

inline std::string json_type_name(const json& v) {
  if (v.is_object()) return "an object";
  if (v.is_array()) return "an array";
  if (v.is_string()) return "a string";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  return "null";
}

}  // namespace field_reader_detail

class FieldReader {
 public:
  FieldReader(const JsonDocument& doc, Diagnostics& diags) : doc_(doc), diags_(diags) {}

 protected:
  using json = nlohmann::json;

  void error(const std::string& pointer, const std::string& message) {
    diags_.error(doc_.file(), doc_.value_pos(pointer), message);
  }
  void key_error(const std::string& pointer, const std::string& message) {
    diags_.error(doc_.file(), doc_.key_pos(pointer), message);
  }

  void check_keys(const json& obj, const std::string& pointer, const std::vector<std::string>& allowed) {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      if (std::find(allowed.begin(), allowed.end(), it.key()) != allowed.end()) continue;
      std::string best;
      // Suggest only a near miss: at most a third of the name wrong (and at most 2 edits).
      size_t best_distance = std::min<size_t>(3, it.key().size() / 3 + 1);
      for (const auto& a : allowed) {
        size_t dist = field_reader_detail::edit_distance(it.key(), a);
        if (dist < best_distance) best_distance = dist, best = a;
      }
      std::string where = pointer.empty() ? root_name_ : "`" + pointer.substr(1) + "`";
      std::string msg = "unknown field `" + it.key() + "` in " + where;
      if (!best.empty()) msg += "; did you mean `" + best + "`?";
      key_error(json_pointer_append(pointer, it.key()), msg);
    }
  }

  // A value quoted in a message exactly as the file writes it ("64.0000001", not "64"); the
  // formatted number when the source is not at hand.
  std::string as_written(const std::string& pointer, double value) const {
    std::string source = doc_.value_source(pointer);
    return source.empty() ? field_reader_detail::format_number(value) : source;
  }

  // Returns the member's JSON value, or nullptr when absent.
  const json* member(const json& obj, const std::string& key) {
    auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
  }

  double number(const json& obj, const std::string& pointer, const std::string& key, double fallback,
                double min, double max) {
    const json* v = member(obj, key);
    if (!v) return fallback;
    std::string p = json_pointer_append(pointer, key);
    if (!v->is_number()) {
      error(p, "`" + key + "` must be a number, got " + field_reader_detail::json_type_name(*v));
      return fallback;
    }
    double d = v->get<double>();
    if (!std::isfinite(d) || d < min || d > max) {
      error(p, "`" + key + "` is " + as_written(p, d) + ", outside its range [" + field_reader_detail::format_number(min) + ", " +
                   field_reader_detail::format_number(max) + "]");
      return fallback;
    }
    return d;
  }

  int integer(const json& obj, const std::string& pointer, const std::string& key, int fallback, int min, int max) {
    const json* v = member(obj, key);
    if (!v) return fallback;
    std::string p = json_pointer_append(pointer, key);
    // JSON has one number type: 256.0 is the integer 256, as JSON Schema's "integer" says.
    double d = v->is_number() ? v->get<double>() : 0.5;
    bool integral = v->is_number_integer() || (v->is_number_float() && std::isfinite(d) && std::floor(d) == d);
    if (!integral) {
      std::string got = v->is_number() ? "a number with a fractional part" : field_reader_detail::json_type_name(*v);
      error(p, "`" + key + "` must be an integer, got " + got);
      return fallback;
    }
    // d, not get<long long>: above INT64_MAX nlohmann keeps an unsigned value that would wrap
    // negative; as a double it is simply out of range.
    if (d < min || d > max) {
      error(p, "`" + key + "` is " + as_written(p, d) + ", outside its range [" +
                   std::to_string(min) + ", " + std::to_string(max) + "]");
      return fallback;
    }
    return static_cast<int>(d);
  }

  bool boolean(const json& obj, const std::string& pointer, const std::string& key, bool fallback) {
    const json* v = member(obj, key);
    if (!v) return fallback;
    if (!v->is_boolean()) {
      error(json_pointer_append(pointer, key), "`" + key + "` must be true or false, got " + field_reader_detail::json_type_name(*v));
      return fallback;
    }
    return v->get<bool>();
  }

  std::string string_value(const json& obj, const std::string& pointer, const std::string& key,
                           const std::string& fallback) {
    const json* v = member(obj, key);
    if (!v) return fallback;
    if (!v->is_string()) {
      error(json_pointer_append(pointer, key), "`" + key + "` must be a string, got " + field_reader_detail::json_type_name(*v));
      return fallback;
    }
    return v->get<std::string>();
  }

  // An enum given as one of `choices`; returns its index, or `fallback`.
  int choice(const json& obj, const std::string& pointer, const std::string& key,
             const std::vector<std::string>& choices, int fallback) {
    if (!member(obj, key)) return fallback;
    std::string s = string_value(obj, pointer, key, "\x01");
    if (s == "\x01") return fallback;
    auto it = std::find(choices.begin(), choices.end(), s);
    if (it != choices.end()) return static_cast<int>(it - choices.begin());
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "`" : ", `") + c + "`";
    error(json_pointer_append(pointer, key), "`" + key + "` is `" + s + "`; expected one of " + list);
    return fallback;
  }

  // A color as "#rrggbb" or [r, g, b] with channels in [0, 1] (sRGB-encoded, as artists pick them).
  void color(const json& obj, const std::string& pointer, const std::string& key, Color& out) {
    const json* v = member(obj, key);
    if (!v) return;
    std::string p = json_pointer_append(pointer, key);
    if (v->is_string()) {
      std::string s = v->get<std::string>();
      bool ok = s.size() == 7 && s[0] == '#' &&
                std::all_of(s.begin() + 1, s.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); });
      if (!ok) {
        error(p, "`" + key + "` must be a color as \"#rrggbb\" or [r, g, b], got \"" + s + "\"");
        return;
      }
      auto channel = [&](int i) { return std::stoi(s.substr(1 + 2 * i, 2), nullptr, 16) / 255.0; };
      out = {channel(0), channel(1), channel(2)};
      return;
    }
    if (v->is_array() && v->size() == 3) {
      double c[3];
      bool ok = true;
      for (int i = 0; i < 3; ++i) {
        const json& e = (*v)[i];
        std::string ep = json_pointer_append(p, std::to_string(i));
        if (!e.is_number() || e.get<double>() < 0 || e.get<double>() > 1) {
          error(ep, "each channel of `" + key + "` must be a number in [0, 1]");
          ok = false;
        } else {
          c[i] = e.get<double>();
        }
      }
      if (ok) out = {c[0], c[1], c[2]};
      return;
    }
    error(p, "`" + key + "` must be a color as \"#rrggbb\" or [r, g, b], got " + field_reader_detail::json_type_name(*v));
  }

  // A section object; nullptr when absent or not an object (the latter reported).
  const json* section(const json& obj, const std::string& key) {
    const json* v = member(obj, key);
    if (!v) return nullptr;
    if (!v->is_object()) {
      error("/" + key, "`" + key + "` must be an object, got " + field_reader_detail::json_type_name(*v));
      return nullptr;
    }
    return v;
  }

  const JsonDocument& doc_;
  Diagnostics& diags_;
  std::string root_name_ = "the preset";  // how messages name the top-level object
};

}  // namespace toonc
