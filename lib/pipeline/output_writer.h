// Writes built presets into DIR/<name>/ file by file, all or nothing, and safe to run inside a
// Godot project (docs/cli.md#output-contract):
//   - only files whose bytes change are rewritten (the others keep their mtime);
//   - only files an earlier build wrote (its manifest's `build.outputs`) are ever deleted;
//     anything else in the folder (Godot's .uid/.import sidecars, a user's files) is left alone;
//   - first every preset's changed files are staged in DIR/<name>/.toonc-stage-<pid>/ (the same
//     file system), nothing visible changed: a failure while staging any preset removes all
//     staged files and changes nothing;
//   - then per preset a journal (.toonc-journal: what to move in, what to delete) is written,
//     the staged files are renamed into place, stale files deleted, the manifest renamed last.
//     A build killed at any moment leaves the journal; the next build (or `repair`) rolls it
//     forward before anything else, so each folder is as before or as after, with a manifest
//     that matches its files;
//   - builds into one DIR are serialized by flock(2) on DIR/.toonc.lock;
//   - leftovers of dead builds (stage folders, the old writer's .toonc-PID-* folders) are
//     removed; failing to remove one is a warning, not an error.
// The guarantee is for a killed process; files are not fsync'ed (a power cut is not covered).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "pipeline/pipeline.h"

namespace toonc {

// Holds DIR/.toonc.lock (flock, exclusive) while alive; released on destruction or death.
class OutputLock {
 public:
  // Blocks until no other build holds DIR's lock. `create`: make DIR when missing (otherwise a
  // missing DIR gives null without an error). Null with *error when the lock cannot be taken.
  static std::unique_ptr<OutputLock> acquire(const std::string& out_dir, bool create, std::string* error);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  const std::string& dir() const { return dir_; }

 private:
  OutputLock(std::string dir, int fd) : dir_(std::move(dir)), fd_(fd) {}
  std::string dir_;
  int fd_;
};

struct WriteSummary {
  std::vector<std::string> warnings;  // cleanup that failed; the build still succeeded
  size_t written = 0;                 // files (re)written, manifests included
  size_t unchanged = 0;               // files whose bytes were already on disk
  size_t deleted = 0;                 // files an earlier build wrote that this one no longer makes
};

// Finishes a killed build's journal in DIR/<name>/ and removes stale staging there. `lock`
// must be DIR's. Returns an empty string, else why the folder cannot be repaired.
std::string repair_preset_folder(const OutputLock& lock, const std::string& name, WriteSummary* summary);

// True when DIR/<name>/manifest.json records `fingerprint` and every file it lists is on disk
// with the recorded size and hash (the caller holds `lock` and repaired the folder first).
bool preset_up_to_date(const OutputLock& lock, const std::string& name, const std::string& fingerprint);

// Writes every result (each BuildResult::outputs() plus its manifest). Takes DIR's lock unless
// `held` is given. Returns an empty string on success, else a message saying what failed.
std::string write_outputs(const std::vector<const BuildResult*>& results, const std::string& out_dir,
                          WriteSummary* summary = nullptr, const OutputLock* held = nullptr);

// Test-only (the kill tests): SIGKILL this process at the writer's `step`th step from now
// (0: never); and how many steps ran since. TOONC_TEST_KILL_AT=N does the same for a process.
void set_output_writer_kill_point(long step);
long output_writer_steps();

// Every file write_outputs() writes for `r`, relative to `DIR/<r.folder>/`, in writing order.
std::vector<std::string> output_files(const BuildResult& r);

}  // namespace toonc
