// Runs the toonc CLI as a child process and measures it (CPU time and peak memory from wait4),
// for the tests that hold toonc to its bounds on bad input: any input up to 10 MB costs at most
// 1 s and 200 MB, or gets a positioned error.
// Header-only, so the tests' CMake glob (tests/**/*_test.cpp) needs no change.
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "test_support.h"

extern char** environ;

namespace toonc::test {

struct MeasuredRun {
  int exit_code = -1;       // -1 when killed by a signal
  int signal = 0;
  std::string out, err;
  double cpu_seconds = 0;   // user + system
  double peak_mb = 0;       // ru_maxrss
};

// `args` are passed as they are (no shell), so a file name may hold any byte.

// Sanitizer builds run several times slower and keep shadow memory: the bounds scale by this.

inline double sanitizer_slowdown() {
#if defined(__SANITIZE_ADDRESS__)
  return 6.0;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return 6.0;
#else
  return 1.0;
#endif
#else
  return 1.0;
#endif
}

inline MeasuredRun run_measured(const std::vector<std::string>& args) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("toonc_measured_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string out_file = (dir / "stdout").string(), err_file = (dir / "stderr").string();
  std::vector<std::string> argv_storage{TOONC_CLI_PATH};
  argv_storage.insert(argv_storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  MeasuredRun r;
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) {
    posix_spawn_file_actions_destroy(&actions);
    r.err = "cannot start toonc";
    return r;
  }
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  struct rusage usage {};
  while (::wait4(pid, &status, 0, &usage) < 0) {
  }
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.cpu_seconds = usage.ru_utime.tv_sec + usage.ru_utime.tv_usec * 1e-6 + usage.ru_stime.tv_sec +
                  usage.ru_stime.tv_usec * 1e-6;
  r.peak_mb = usage.ru_maxrss / 1024.0;  // kilobytes on Linux
  r.out = read_text(out_file);
  r.err = read_text(err_file);
  return r;
}

}  // namespace toonc::test
