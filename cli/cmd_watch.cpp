// `toonc watch PRESET...|DIR... -o OUT`: builds every preset, then rebuilds a preset whenever it
// or a file it reads (hatch PNG, scene) changes, until interrupted (Ctrl-C, SIGTERM: exit 0).
// Linux inotify on the folders that hold those files, so an editor's save by rename is seen too.
// Each preset is built and written on its own: a preset that does not read (e.g. saved
// half-written) prints the same diagnostics as `build`, keeps its previous outputs, and is
// built again on its next save.
#include <poll.h>
#include <signal.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <thread>

#include "build_options.h"
#include "command_registry.h"
#include "exit_codes.h"
#include "pipeline/depfile.h"
#include "pipeline/output_writer.h"
#include "preset_runs.h"

namespace toonc::cli {
namespace {
namespace fs = std::filesystem;

volatile sig_atomic_t g_stop = 0;
void request_stop(int) { g_stop = 1; }

struct WatchArgs {
  BuildArgs build;
  std::vector<std::string> sources;  // preset files or folders of presets
};

std::string absolute_path(const std::string& p) { return fs::weakly_canonical(fs::absolute(p)).string(); }

bool is_preset_file(const fs::path& p) {
  std::string name = p.filename().string();
  return p.extension() == ".json" && name.find(".schema.json") == std::string::npos && name[0] != '.';
}

class Watcher {
 public:
  Watcher(const WatchArgs& args, const GlobalOptions& global) : args_(args), global_(global) {}

  int run() {
    fd_ = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    if (fd_ < 0) {
      std::cerr << "toonc: error: inotify is not available: " << std::strerror(errno) << "\n";
      return kInternalError;
    }
    auto options = make_build_options(args_.build, &scene_diags_);
    if (!options) {
      std::cerr << scene_diags_.format();
      return kBadPreset;
    }
    options_ = *options;
    // The same manifest as `toonc build` without --cost: no per-stage `cost` (options_ leaves it off).
    for (const auto& s : args_.sources) {
      if (fs::is_directory(s)) {
        watch_folder(absolute_path(s));
        preset_folders_.insert(absolute_path(s));
        for (const auto& e : fs::directory_iterator(s))
          if (e.is_regular_file() && is_preset_file(e.path())) add_preset(e.path().string());
      } else {
        add_preset(s);
      }
    }
    std::vector<std::string> all;
    for (const auto& [path, inputs] : presets_) all.push_back(path);
    rebuild(all);
    std::cerr << "toonc: watching " << presets_.size() << " preset(s); Ctrl-C stops\n" << std::flush;
    loop();
    close(fd_);
    return kOk;
  }

 private:
  void watch_folder(const std::string& folder) {
    if (watched_.count(folder)) return;
    int wd = inotify_add_watch(fd_, folder.c_str(), IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE | IN_DELETE);
    if (wd >= 0) {
      watched_[folder] = wd;
      folder_of_wd_[wd] = folder;
    }
  }

  void add_preset(const std::string& path) {
    std::string key = absolute_path(path);
    if (presets_.count(key)) return;
    presets_[key] = {key};
    display_[key] = path;
    watch_folder(fs::path(key).parent_path().string());
  }

  // Builds each preset on its own and writes those that built; records what each read.
  void rebuild(const std::vector<std::string>& keys) {
    for (size_t i = 0; i < keys.size(); ++i) {
      const std::string& key = keys[i];
      if (global_.show_progress() && keys.size() > 1)
        std::cerr << "[" << i + 1 << "/" << keys.size() << "] " << display_[key] << "\n";
      auto runs = compile_presets({display_[key]}, options_, args_.build.out_dir, {args_.build.folder_name, false, {}});
      print_diagnostics(runs);
      const BuildResult& r = runs[0].result;
      if (r.preset_ok) {
        std::vector<std::string> inputs;
        for (const auto& in : build_inputs(r, display_[key])) {
          inputs.push_back(absolute_path(in));
          watch_folder(fs::path(inputs.back()).parent_path().string());
        }
        presets_[key] = inputs;
      }
      if (exit_code_for(runs) != kOk) {
        std::cerr << "toonc: " << display_[key] << ": not rebuilt; its previous outputs are kept\n" << std::flush;
        continue;
      }
      std::string error = write_outputs({&r}, args_.build.out_dir);
      if (!error.empty()) std::cerr << "toonc: error: " << error << "\n";
      else std::cout << "wrote " << args_.build.out_dir << "/" << r.folder << "/ (" << r.files.size() << " files validated)\n";
      std::cout << std::flush;
      std::cerr << std::flush;
    }
  }

  // The presets a changed file concerns: itself, or those that read it.
  std::vector<std::string> affected(const std::string& changed) {
    std::vector<std::string> out;
    fs::path p(changed);
    if (!presets_.count(changed) && preset_folders_.count(p.parent_path().string()) && is_preset_file(p) &&
        fs::exists(p))
      add_preset(changed);  // a new preset in a watched folder
    for (const auto& [key, inputs] : presets_)
      if (key == changed || std::find(inputs.begin(), inputs.end(), changed) != inputs.end()) out.push_back(key);
    return out;
  }

  void loop() {
    std::set<std::string> pending;
    auto quiet_since = std::chrono::steady_clock::now();
    alignas(inotify_event) char buffer[16384];
    while (!g_stop) {
      pollfd p{fd_, POLLIN, 0};
      int ready = poll(&p, 1, 50);
      if (ready > 0) {
        ssize_t n;
        while ((n = read(fd_, buffer, sizeof buffer)) > 0) {
          for (char* at = buffer; at < buffer + n;) {
            auto* e = reinterpret_cast<inotify_event*>(at);
            at += sizeof(inotify_event) + e->len;
            auto folder = folder_of_wd_.find(e->wd);
            if (folder == folder_of_wd_.end() || e->len == 0) continue;
            pending.insert((fs::path(folder->second) / e->name).string());
          }
        }
        quiet_since = std::chrono::steady_clock::now();
        continue;
      }
      // Editors write in bursts (truncate, write, rename): build once the folder is quiet.
      if (pending.empty() || std::chrono::steady_clock::now() - quiet_since < std::chrono::milliseconds(100)) continue;
      std::set<std::string> keys;
      for (const auto& changed : pending)
        for (const auto& key : affected(changed)) keys.insert(key);
      pending.clear();
      if (!keys.empty()) rebuild({keys.begin(), keys.end()});
    }
  }

  const WatchArgs& args_;
  const GlobalOptions& global_;
  BuildOptions options_;
  Diagnostics scene_diags_;
  int fd_ = -1;
  std::map<std::string, std::vector<std::string>> presets_;  // absolute path -> absolute inputs
  std::map<std::string, std::string> display_;               // absolute path -> as given
  std::set<std::string> preset_folders_;                     // folders given: new presets join
  std::map<std::string, int> watched_;
  std::map<int, std::string> folder_of_wd_;
};

int run_watch(const WatchArgs& args, const GlobalOptions& global) {
  struct sigaction action {};
  action.sa_handler = request_stop;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  Watcher watcher(args, global);
  return watcher.run();
}

CommandRegistrar watch_command(12, [](CLI::App& app, const GlobalOptions& global) -> CommandRun {
  auto args = std::make_shared<WatchArgs>();
  auto* cmd = app.add_subcommand("watch", "Build each preset, then rebuild it whenever it or a file it reads changes (Ctrl-C stops)");
  cmd->add_option("sources", args->sources, "Preset files, or folders whose *.json presets to watch")
      ->required()
      ->check(CLI::ExistingPath);
  add_build_options(cmd, args->build, /*with_presets=*/false);
  cmd->add_option("-o,--out", args->build.out_dir, "Output folder")->capture_default_str();
  return [args, &global] { return run_watch(*args, global); };
});

}  // namespace
}  // namespace toonc::cli
