#include "stale_outputs.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "io/file_io.h"
#include "pipeline/output_writer.h"

namespace toonc::cli {
namespace {
namespace fs = std::filesystem;

// What toonc writes at `relative` for `r` (output_writer.cpp's three kinds of file).
std::string expected_bytes(const BuildResult& r, const std::string& relative) {
  for (const auto& f : r.files)
    if (f.path == relative) return f.text;
  for (const auto& b : r.binaries)
    if (b.path == relative) return std::string(b.bytes.begin(), b.bytes.end());
  return r.manifest_json;  // "manifest.json", the only other file
}

bool is_text(const std::string& bytes) { return bytes.find('\0') == std::string::npos; }

std::string shorten(std::string line) {
  if (line.size() > 80) line = line.substr(0, 77) + "...";
  return "`" + line + "`";
}

// The first line where `a` and `b` differ (1-based), and that line of each ("" past the end).
struct FirstDifference {
  int line = 1;
  int col = 1;
  std::string committed, built;
};

FirstDifference first_difference(const std::string& committed, const std::string& built) {
  FirstDifference d;
  size_t i = 0, line_start = 0;
  while (i < committed.size() && i < built.size() && committed[i] == built[i]) {
    if (committed[i] == '\n') {
      ++d.line;
      line_start = i + 1;
    }
    ++i;
  }
  d.col = static_cast<int>(i - line_start) + 1;
  auto line_at = [&](const std::string& s) {
    if (line_start >= s.size()) return std::string("<end of file>");
    size_t end = s.find('\n', line_start);
    return s.substr(line_start, end == std::string::npos ? std::string::npos : end - line_start);
  };
  d.committed = line_at(committed);
  d.built = line_at(built);
  return d;
}

void compare_file(const BuildResult& r, const std::string& relative, const fs::path& folder, bool same_inputs,
                  Diagnostics* diags) {
  fs::path path = folder / relative;
  std::string shown = path.generic_string();
  std::string committed;
  if (!fs::is_regular_file(path) || !read_file_text(path.string(), &committed)) {
    Diagnostic d{Severity::Error, shown, {}, "missing: toonc builds this file; run `toonc build` and commit it",
                 "missing-output"};
    diags->add(d);
    return;
  }
  std::string built = expected_bytes(r, relative);
  if (committed == built) return;
  std::string what = same_inputs ? "hand-edited: differs from what toonc builds although its manifest.json matches"
                                 : "stale: differs from what toonc builds now (its inputs or toonc changed)";
  Diagnostic d{Severity::Error, shown, {}, what, same_inputs ? "hand-edited-output" : "stale-output"};
  if (is_text(committed) && is_text(built)) {
    FirstDifference first = first_difference(committed, built);
    d.pos = {first.line, first.col};
    d.message += "; first difference at line " + std::to_string(first.line) + ": committed " + shorten(first.committed) +
                 ", toonc builds " + shorten(first.built);
  } else {
    size_t at = 0;
    while (at < committed.size() && at < built.size() && committed[at] == built[at]) ++at;
    d.message += "; binary files differ from byte " + std::to_string(at);
  }
  diags->add(d);
}

void report_extra(const fs::path& path, const std::string& why, Diagnostics* diags) {
  Diagnostic d{Severity::Error, path.generic_string(), {}, "extra: " + why, "extra-output"};
  diags->add(d);
}

}  // namespace

int compare_with_committed(const std::vector<const BuildResult*>& results, const std::string& dir, Diagnostics* diags) {
  const size_t before = diags->all().size();
  const fs::path root(dir);
  std::set<std::string> folders;
  for (const BuildResult* r : results) {
    folders.insert(r->folder);
    const fs::path folder = root / r->folder;
    std::string committed_manifest;
    bool same_inputs = read_file_text((folder / "manifest.json").string(), &committed_manifest) &&
                       committed_manifest == r->manifest_json;
    std::vector<std::string> expected = output_files(*r);
    for (const auto& relative : expected) compare_file(*r, relative, folder, same_inputs, diags);
    std::set<std::string> known(expected.begin(), expected.end());
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) continue;
    std::vector<fs::path> extra;
    for (auto it = fs::recursive_directory_iterator(folder, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec))
      if (!it->is_directory() && !known.count(fs::relative(it->path(), folder).generic_string())) extra.push_back(it->path());
    std::sort(extra.begin(), extra.end());
    for (const auto& p : extra) report_extra(p, "toonc does not build this file; remove it", diags);
  }
  // A toonc output folder that no given preset builds: its preset was renamed or deleted.
  std::error_code ec;
  std::vector<fs::path> orphans;
  for (auto it = fs::directory_iterator(root, ec); !ec && it != fs::directory_iterator(); it.increment(ec))
    if (it->is_directory() && !folders.count(it->path().filename().string()) && fs::exists(it->path() / "manifest.json"))
      orphans.push_back(it->path());
  std::sort(orphans.begin(), orphans.end());
  for (const auto& p : orphans)
    report_extra(p, "a toonc output folder that none of the given presets builds; remove it or give its preset", diags);
  return static_cast<int>(diags->all().size() - before);
}

}  // namespace toonc::cli
