#include "godot_render/godot_render.h"

#include <filesystem>
#include <map>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

namespace toonc::godot_render {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A string member, or "" when it is absent, null or not a string (the harness sends nulls).
std::string string_of(const json& j, const char* key) {
  return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string();
}

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

std::string tail(const std::string& s, size_t n) { return s.size() <= n ? s : "..." + s.substr(s.size() - n); }

// "ERROR: text" / "SHADER ERROR: text" / "WARNING: text" -> severity and text.
bool godot_message(const std::string& line, Severity* severity, std::string* text) {
  static const std::regex header(R"(^\s*(SHADER ERROR|USER ERROR|SCRIPT ERROR|ERROR|SHADER WARNING|USER WARNING|WARNING):\s?(.*)$)");
  std::smatch m;
  if (!std::regex_match(line, m, header)) return false;
  *severity = m[1].str().find("WARNING") != std::string::npos ? Severity::Warning : Severity::Error;
  *text = m[2].str();
  return true;
}

}  // namespace

bool GodotFrame::has_errors() const {
  for (const auto& d : diagnostics)
    if (d.severity == Severity::Error) return true;
  return false;
}

std::string base64_decode(const std::string& text, bool* ok) {
  std::string out;
  out.reserve(text.size() * 3 / 4);
  uint32_t acc = 0;
  int bits = 0;
  *ok = true;
  for (char ch : text) {
    int v;
    if (ch >= 'A' && ch <= 'Z') v = ch - 'A';
    else if (ch >= 'a' && ch <= 'z') v = ch - 'a' + 26;
    else if (ch >= '0' && ch <= '9') v = ch - '0' + 52;
    else if (ch == '+') v = 62;
    else if (ch == '/') v = 63;
    else if (ch == '=') break;
    else if (ch == '\n' || ch == '\r') continue;
    else { *ok = false; return {}; }
    acc = (acc << 6) | static_cast<uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((acc >> bits) & 0xff));
    }
  }
  return out;
}

Diagnostic map_godot_message(Severity severity, const std::string& message, const std::string& at_line,
                             const std::string& fallback) {
  // Godot names resources as res://path, text resources with the line: "res://a/b.tres:3 - ...".
  static const std::regex res_path(R"(res://([A-Za-z0-9_./-]+?)(?::(\d+))?(?=$|[\s'"):,]))");
  Diagnostic d{severity, fallback, {}, message};
  std::smatch m;
  if (std::regex_search(message, m, res_path) || std::regex_search(at_line, m, res_path)) {
    d.file = m[1].str();
    while (!d.file.empty() && d.file.back() == '.') d.file.pop_back();  // "... resource: res://a.tres."
    if (m[2].matched) d.pos = {std::stoi(m[2].str()), 1};
  }
  return d;
}

namespace {

// "a/b/../c" -> "a/c".
std::string normalize(const std::string& path) {
  return fs::path(path).lexically_normal().generic_string();
}

}  // namespace

void attribute_missing_files(GodotFrame* frame, const GodotRenderJob& job) {
  if (!job.build) return;
  std::set<std::string> present;
  for (const auto& f : job.build->files)
    if (f.language == Target::Godot) present.insert(pack_path(*job.build, f.path));
  static const std::regex ext_path(R"re(^\[ext_resource [^\]]*path="([^"]+)")re");
  for (auto& d : frame->diagnostics) {
    if (present.count(d.file) || d.file.rfind(job.build->style.name + "/", 0) != 0) continue;
    // A file the pack does not hold: point at the line of the resource that asks for it.
    for (const auto& f : job.build->files) {
      if (f.language != Target::Godot || f.is_godot_shader()) continue;  // only resources refer
      const std::string referrer = pack_path(*job.build, f.path);
      std::istringstream lines(f.text);
      std::string line;
      int n = 0;
      while (std::getline(lines, line)) {
        ++n;
        std::smatch m;
        if (!std::regex_search(line, m, ext_path)) continue;
        std::string target = m[1].str();
        target = target.rfind("res://", 0) == 0 ? target.substr(6)
                                                 : normalize(fs::path(referrer).parent_path().generic_string() + "/" + target);
        if (target == d.file) {
          d.file = referrer;
          d.pos = {n, 1};
        }
      }
    }
  }
}

GodotRenderRun parse_render_output(const std::string& json_text, const std::vector<GodotRenderJob>& jobs) {
  GodotRenderRun run;
  json r = json::parse(json_text, nullptr, false);
  if (r.is_discarded() || !r.is_object()) {
    run.error = "godot-render printed no readable report";
    return run;
  }
  run.webgl = string_of(r, "webgl");
  if (r.contains("timings") && r["timings"].is_object()) {
    const json& t = r["timings"];
    if (t.contains("browserMs") && t["browserMs"].is_number() && t.contains("startGameMs") && t["startGameMs"].is_number())
      run.startup_ms = t["browserMs"].get<int>() + t["startGameMs"].get<int>();
  }
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < jobs.size(); ++i) {
    index[jobs[i].id] = i;
    run.frames.push_back({jobs[i].id});
  }
  auto fallback_of = [&](size_t i) {
    const auto& j = jobs[i];
    if (!j.instance.empty() || !j.build) return j.instance.empty() ? std::string("godot") : j.instance.substr(6);
    return pack_path(*j.build, j.material.empty() ? std::string("godot") : j.material);
  };
  long current = -1;
  bool done = false;
  const json log = r.contains("log") && r["log"].is_array() ? r["log"] : json::array();
  for (size_t k = 0; k < log.size(); ++k) {
    const json& e = log[k];
    if (!e.is_object()) continue;
    const std::string kind = string_of(e, "kind");
    const std::string text = string_of(e, "text");
    if (kind == "print") {
      if (starts_with(text, "Godot Engine v")) run.engine_version = text;
      else if (starts_with(text, "OpenGL API")) run.renderer = text;
      else if (starts_with(text, "TOONC-BEGIN ")) {
        auto it = index.find(text.substr(12));
        current = it == index.end() ? -1 : static_cast<long>(it->second);
      } else if (starts_with(text, "TOONC-END ")) {
        current = -1;
      } else if (text == "TOONC-DONE") {
        done = true;
      } else if (starts_with(text, "TOONC-LOAD-FAILED ") && current >= 0) {
        std::istringstream ss(text.substr(18));
        std::string id, path;
        ss >> id >> path;
        Diagnostic d = map_godot_message(Severity::Error, "Godot's ResourceLoader could not load " + path, "",
                                         fallback_of(current));
        run.frames[current].diagnostics.push_back(d);
      } else if (starts_with(text, "TOONC-FRAME ")) {
        std::istringstream ss(text.substr(12));
        std::string id, data;
        int w = 0, h = 0;
        ss >> id >> w >> h >> data;
        auto it = index.find(id);
        bool ok = false;
        std::string bytes = base64_decode(data, &ok);
        if (it == index.end() || !ok || w <= 0 || h <= 0 || bytes.size() != size_t(w) * size_t(h) * 4) {
          run.error = "godot-render returned a malformed frame for `" + id + "`";
          continue;
        }
        GodotFrame& f = run.frames[it->second];
        f.image = ImageRGBA8(w, h);
        std::copy(bytes.begin(), bytes.end(), reinterpret_cast<char*>(f.image.pixels.data()));
        f.rendered = true;
      }
    } else if (kind == "printerr") {
      Severity severity;
      std::string message;
      if (!godot_message(text, &severity, &message)) continue;
      if (message.rfind("Shader compilation failed", 0) == 0) continue;  // repeats the SHADER ERROR before it
      std::string at;
      if (k + 1 < log.size() && log[k + 1].is_object()) {
        std::string next = string_of(log[k + 1], "text");
        if (next.find("at:") != std::string::npos) at = next;
      }
      if (current >= 0) {
        run.frames[current].diagnostics.push_back(map_godot_message(severity, message, at, fallback_of(current)));
      } else {
        run.boot_diagnostics.push_back(map_godot_message(severity, message, at, "godot"));
      }
    } else if (kind == "pageerror" || kind == "exit") {
      run.boot_diagnostics.push_back({Severity::Error, "godot", {}, "the page: " + text});
    }
  }
  std::string boot_error = string_of(r, "bootError");
  if (!boot_error.empty()) {
    run.environment_missing = true;
    run.error = "Godot did not boot: " + boot_error;
  } else if (!done && run.error.empty()) {
    run.error = r.contains("timedOut") && r["timedOut"].is_boolean() && r["timedOut"].get<bool>() ? "Godot's runner did not finish before the timeout"
                                           : "Godot's runner stopped before its last job";
  }
  run.booted = done && boot_error.empty();
  for (size_t i = 0; i < jobs.size(); ++i) attribute_missing_files(&run.frames[i], jobs[i]);
  return run;
}

GodotRenderRun render_in_godot(const godot_engine::EngineLocation& engine, const std::vector<GodotRenderJob>& jobs,
                               const ProjectOptions& options, const std::string& work_dir, int timeout_s) {
  GodotRenderRun failed;
  std::vector<PackFile> files;
  if (!make_godot_project(jobs, options, &files, &failed.error)) return failed;
  const std::string pack = write_pck(files);
  const std::string pack_file = work_dir + "/toonc_render.pck";
  {
    std::ofstream out(pack_file, std::ios::binary);
    out << pack;
    if (!out) {
      failed.error = "cannot write " + pack_file;
      return failed;
    }
  }
  if (timeout_s <= 0) timeout_s = 120 + 10 * static_cast<int>(jobs.size());
  const std::string script = engine.harness_dir + "/godot-render";
  if (!fs::exists(script)) {
    failed.environment_missing = true;
    failed.error = "the installed Godot harness at " + engine.harness_dir + " has no godot-render (an older copy); " +
                   godot_engine::kInstallHint;
    return failed;
  }
  const std::string out_path = work_dir + "/godot-render.stdout", err_path = work_dir + "/godot-render.stderr";
  auto process = godot_engine::run_harness_process(
      engine, {script, "--pack", pack_file, "--timeout", std::to_string(std::max(10, timeout_s - 15))}, out_path,
      err_path, timeout_s);
  if (!process.spawn_error.empty()) {
    failed.environment_missing = true;
    failed.error = process.spawn_error;
    return failed;
  }
  GodotRenderRun run = parse_render_output(read_text(out_path), jobs);
  run.wall_ms = process.wall_ms;
  run.pack_bytes = pack.size();
  if (process.timed_out) {
    run.error = "Godot did not finish within " + std::to_string(timeout_s) + " s and was stopped";
    run.booted = false;
  } else if (process.exit_status == 2) {
    std::string why = read_text(err_path);
    run.environment_missing = true;
    run.error = "godot-render could not start Chromium or Godot: " + tail(why, 1200) + "; " + godot_engine::kInstallHint;
    run.booted = false;
  }
  return run;
}

}  // namespace toonc::godot_render
