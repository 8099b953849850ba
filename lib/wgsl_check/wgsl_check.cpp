#include "wgsl_check/wgsl_check.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

namespace toonc::wgsl_check {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

WgslRun parse_wgsl_output(const std::string& stdout_text, const std::vector<WgslJob>& jobs) {
  WgslRun run;
  std::map<std::string, std::string> display;  // disk path -> display path
  for (const auto& j : jobs) display[j.disk_path] = j.display_path;
  std::istringstream lines(stdout_text);
  std::string line;
  while (std::getline(lines, line)) {
    json record = json::parse(line, nullptr, false);
    if (record.is_discarded() || !record.is_object()) continue;
    if (record.contains("boot")) {
      const json& boot = record["boot"];
      run.booted = boot.value("ok", false);
      if (!run.booted) {
        run.environment_missing = true;
        run.error = boot.value("error", std::string("WebGPU unavailable"));
      }
      run.adapter = boot.value("adapter", std::string());
      run.boot_ms = boot.value("ms", 0);
      continue;
    }
    std::string file = record.value("file", std::string());
    auto it = display.find(file);
    if (it == display.end()) continue;
    const std::string& shown = it->second;
    run.answered.push_back(shown);
    for (const auto& m : record.value("messages", json::array())) {
      std::string type = m.value("type", std::string("error"));
      SourcePos pos{m.value("line", 0), m.value("col", 0)};
      std::string text = "tint: " + m.value("message", std::string());
      if (type == "info") run.diagnostics.note(shown, pos, text);
      else run.diagnostics.error(shown, pos, type == "warning" ? text + " (a Tint warning: the check allows none)" : text);
    }
    for (const auto& e : record.value("pipeline_errors", json::array()))
      run.diagnostics.error(shown, {}, "WebGPU render pipeline " + e.value("vertex", std::string()) + " + " +
                                           e.value("fragment", std::string()) + ": " + e.value("message", std::string()));
  }
  if (run.booted && run.answered.size() != jobs.size() && run.error.empty())
    run.error = "the WGSL harness answered for " + std::to_string(run.answered.size()) + " of " +
                std::to_string(jobs.size()) + " files";
  run.diagnostics.set_missing_rules("wgsl-tint");
  return run;
}

WgslRun run_wgsl_check(const godot_engine::EngineLocation& engine, const std::vector<WgslJob>& jobs,
                       const std::string& work_dir, int timeout_s) {
  std::vector<std::string> args = {engine.harness_dir + "/wgsl-check", "--json"};
  for (const auto& j : jobs) args.push_back(j.disk_path);
  std::string out_path = work_dir + "/wgsl-check.out", err_path = work_dir + "/wgsl-check.err";
  godot_engine::HarnessProcess p = godot_engine::run_harness_process(engine, args, out_path, err_path, timeout_s);
  WgslRun run;
  if (!p.spawn_error.empty()) {
    run.environment_missing = true;
    run.error = p.spawn_error;
    return run;
  }
  run = parse_wgsl_output(read_all(out_path), jobs);
  run.wall_ms = p.wall_ms;
  if (p.timed_out) run.error = "the WGSL check did not finish within " + std::to_string(timeout_s) + " s";
  else if (!run.booted && run.error.empty()) {
    run.environment_missing = true;
    run.error = "the WGSL harness gave no WebGPU device (exit " + std::to_string(p.exit_status) + "): " +
                read_all(err_path).substr(0, 2000);
  }
  return run;
}

WgslRun check_wgsl_shaders(const std::vector<const BuildResult*>& results, const godot_engine::EngineLocation& engine,
                           const std::string& work_dir, int timeout_s) {
  std::vector<WgslJob> jobs;
  for (const BuildResult* r : results)
    for (const auto& f : r->files) {
      if (f.language != Target::Wgsl) continue;
      fs::path disk = fs::absolute(fs::path(work_dir) / r->style.name / f.path);
      std::error_code ec;
      fs::create_directories(disk.parent_path(), ec);
      std::ofstream(disk, std::ios::binary) << f.text;
      jobs.push_back({disk.string(), r->style.name + "/" + f.path});
    }
  WgslRun run;
  if (jobs.empty()) {
    run.error = "no WGSL files to check";
    return run;
  }
  return run_wgsl_check(engine, jobs, work_dir, timeout_s > 0 ? timeout_s : 60 + 5 * static_cast<int>(jobs.size()));
}

}  // namespace toonc::wgsl_check
