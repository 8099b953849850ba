#include "pipeline/output_writer.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <system_error>

#include "concurrency/parallel_for.h"
#include "io/file_io.h"
#include "pipeline/build_inputs.h"

namespace toonc {
namespace fs = std::filesystem;

namespace {

constexpr const char* kLockFile = ".toonc.lock";
constexpr const char* kStagePrefix = ".toonc-stage-";
constexpr const char* kJournal = ".toonc-journal";
constexpr const char* kJournalTemp = ".toonc-journal.tmp";
constexpr const char* kManifest = "manifest.json";

// Test-only: TOONC_TEST_KILL_AT=N (or set_output_writer_kill_point) kills this process
// (SIGKILL, no cleanup) at the Nth step of the writer, so the kill tests can stop a build
// between any two steps. Steps: each staged file, the journal, each rename and deletion.
// Atomic: presets are staged and committed on worker threads (-j).
std::atomic<long> g_kill_at{-1};  // -1: not read from the environment yet
std::atomic<long> g_steps{0};

void step_done() {
  if (g_kill_at < 0) {  // every thread reads the same value
    const char* v = std::getenv("TOONC_TEST_KILL_AT");
    g_kill_at = v ? std::atol(v) : 0L;
  }
  long step = ++g_steps;
  if (g_kill_at > 0 && step == g_kill_at) ::kill(::getpid(), SIGKILL);
}

struct WriteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The reason in the words of every other write of toonc (io/file_io.h): full disk, read-only, ...
[[noreturn]] void fail(const std::string& what, const fs::path& path, int err) {
  throw WriteError("cannot " + what + " " + path.string() + ": " + write_failure_reason(err));
}

// A path the manifest or journal names: relative, inside the folder, toonc's own kind of name.
bool safe_relative(const std::string& rel) {
  if (rel.empty() || rel.find('\0') != std::string::npos || rel.find('\n') != std::string::npos) return false;
  fs::path p(rel);
  if (p.is_absolute()) return false;
  for (const auto& part : p) {
    std::string s = part.string();
    if (s.empty() || s == "." || s == ".." || s.rfind(".toonc", 0) == 0) return false;
  }
  return true;
}

bool lstat_path(const fs::path& p, struct stat* st) { return ::lstat(p.c_str(), st) == 0; }

// True when `path` is a regular file holding exactly `bytes` (so it is left alone, mtime kept).
bool same_bytes(const fs::path& path, std::string_view bytes) {
  struct stat st;
  if (!lstat_path(path, &st) || !S_ISREG(st.st_mode) || size_t(st.st_size) != bytes.size()) return false;
  std::string on_disk;
  return read_file_text(path.string(), &on_disk) && on_disk == bytes;
}

void write_whole_file(const fs::path& path, std::string_view bytes) {
  int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) fail("write", path, errno);
  size_t done = 0;
  while (done < bytes.size()) {
    ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      int err = n < 0 ? errno : EIO;
      ::close(fd);
      fail("write", path, err);
    }
    done += size_t(n);
  }
  if (::close(fd) != 0) fail("write", path, errno);
}

void make_dirs(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) fail("create the folder", dir, ec.value());
}

// Refuses what a rename could not replace: a folder where a file goes, a file where a folder goes.
void check_replaceable(const fs::path& folder, const std::string& rel) {
  fs::path at = folder;
  fs::path r(rel);
  for (auto it = r.begin(); it != r.end(); ++it) {
    at /= *it;
    bool last = std::next(it) == r.end();
    struct stat st;
    if (::stat(at.c_str(), &st) != 0) return;  // missing: created at commit
    if (last ? S_ISDIR(st.st_mode) : !S_ISDIR(st.st_mode))
      throw WriteError("cannot write " + (folder / rel).string() + ": " + at.string() +
                       (last ? " is a folder" : " is not a folder"));
  }
}

// A deletion must not go through a symbolic link to somewhere outside the folder.
bool inside_without_links(const fs::path& folder, const std::string& rel) {
  fs::path at = folder;
  fs::path parent = fs::path(rel).parent_path();
  for (const auto& part : parent) {
    at /= part;
    struct stat st;
    if (!lstat_path(at, &st) || !S_ISDIR(st.st_mode)) return false;
  }
  return true;
}

// --- the journal ------------------------------------------------------------------------------

struct Journal {
  std::string stage;                 // the stage folder's name inside the preset folder
  std::vector<std::string> puts;     // staged files to move in, the manifest (if any) last
  std::vector<std::string> deletes;  // files an earlier build wrote that this one does not
};

std::string journal_text(const Journal& j) {
  std::string out = "toonc-journal 1\nstage " + j.stage + "\n";
  for (const auto& p : j.puts) out += "put " + p + "\n";
  for (const auto& d : j.deletes) out += "delete " + d + "\n";
  return out + "end\n";
}

bool parse_journal(const std::string& text, Journal* j) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != "toonc-journal 1") return false;
  bool ended = false;
  while (std::getline(in, line)) {
    if (line == "end") {
      ended = true;
      break;
    }
    size_t space = line.find(' ');
    if (space == std::string::npos) return false;
    std::string verb = line.substr(0, space), arg = line.substr(space + 1);
    if (verb == "stage" && arg.rfind(kStagePrefix, 0) == 0 && arg.find('/') == std::string::npos) j->stage = arg;
    else if (verb == "put" && safe_relative(arg)) j->puts.push_back(arg);
    else if (verb == "delete" && safe_relative(arg)) j->deletes.push_back(arg);
    else return false;
  }
  return ended && !j->stage.empty();
}

void remove_empty_parents(const fs::path& folder, fs::path rel) {
  for (rel = rel.parent_path(); !rel.empty(); rel = rel.parent_path())
    if (::rmdir((folder / rel).c_str()) != 0) break;  // not empty (a user's file): keep it
}

// Carries a journal out: every step can be repeated, so a build killed halfway through is
// finished by running this again.
void apply_journal(const fs::path& folder, const Journal& j, WriteSummary& summary) {
  const fs::path stage = folder / j.stage;
  auto put = [&](const std::string& rel) {
    fs::path from = stage / rel, to = folder / rel;
    struct stat st;
    if (!lstat_path(from, &st)) return;  // moved in before the stop
    make_dirs(to.parent_path());
    if (::rename(from.c_str(), to.c_str()) != 0) fail("move into place", to, errno);
    ++summary.written;
    step_done();
  };
  for (const auto& rel : j.puts)
    if (rel != kManifest) put(rel);
  for (const auto& rel : j.deletes) {
    fs::path target = folder / rel;
    if (!inside_without_links(folder, rel)) continue;
    if (::unlink(target.c_str()) == 0) ++summary.deleted, remove_empty_parents(folder, rel);
    else if (errno != ENOENT) fail("delete", target, errno);
    step_done();
  }
  for (const auto& rel : j.puts)
    if (rel == kManifest) put(rel);  // last: the manifest says the folder is complete
  if (::unlink((folder / kJournal).c_str()) != 0 && errno != ENOENT) fail("delete", folder / kJournal, errno);
  step_done();
  std::error_code ec;
  fs::remove_all(stage, ec);
  if (ec) summary.warnings.push_back("cannot remove " + stage.string() + ": " + ec.message());
}

// Removes what no journal refers to: stage folders and half-written journals of builds that
// stopped before committing (the lock says none of them is still running).
void remove_stale_staging(const fs::path& folder, const std::string& keep, WriteSummary& summary) {
  std::error_code ec;
  fs::directory_iterator it(folder, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    std::string name = it->path().filename().string();
    if (name == keep) continue;
    if (name.rfind(kStagePrefix, 0) == 0 || name == kJournalTemp) {
      std::error_code rm;
      fs::remove_all(it->path(), rm);
      if (rm) summary.warnings.push_back("cannot remove the stale " + it->path().string() + ": " + rm.message());
    }
  }
}

bool process_alive(long pid) { return pid > 0 && (::kill(pid_t(pid), 0) == 0 || errno == EPERM); }

// The writer before this one swapped whole folders through DIR/.toonc-PID-new-<name> and
// DIR/.toonc-PID-old-<name>. A dead build's "old" folder is the only copy when it died between
// its two renames: put it back; anything else of a dead build is removed.
void remove_dead_swap_folders(const fs::path& root, WriteSummary& summary) {
  std::error_code ec;
  fs::directory_iterator it(root, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    std::string name = it->path().filename().string();
    if (name.rfind(".toonc-", 0) != 0 || name == kLockFile) continue;
    char* rest = nullptr;
    long pid = std::strtol(name.c_str() + 7, &rest, 10);
    if (rest == name.c_str() + 7 || process_alive(pid)) continue;
    std::string tail = rest;
    std::error_code op;
    if (tail.rfind("-old-", 0) == 0 && !fs::exists(root / tail.substr(5))) fs::rename(it->path(), root / tail.substr(5), op);
    else if (tail.rfind("-new-", 0) == 0 || tail.rfind("-old-", 0) == 0) fs::remove_all(it->path(), op);
    if (op) summary.warnings.push_back("cannot clean up " + it->path().string() + ": " + op.message());
  }
}

// --- what a folder holds -----------------------------------------------------------------------

struct ListedOutput {
  std::string path;
  uint64_t size = 0;
  std::string hash;
};

// The manifest's build record when it is the document's last member, as toonc writes it, parsed
// alone: a no-op rebuild of 30 presets spent a quarter of its time lexing the ~70 KB of interface
// description before it. Anything else (a record moved or nested by an edit, a manifest of an
// older toonc) gives null, and the caller parses the whole document.
nlohmann::json trailing_build_record(const std::string& text) {
  static constexpr std::string_view kMember = "\n  \"build\": ";
  size_t at = text.rfind(kMember);
  size_t close = text.find_last_not_of(" \t\r\n");
  if (at == std::string::npos || close == std::string::npos || text[close] != '}' || close < at) return nullptr;
  // Between the member and the document's final '}' there must be exactly one JSON object: a
  // "build" deeper in the document would leave its parents' closing braces in the range.
  auto record = nlohmann::json::parse(text.begin() + static_cast<std::ptrdiff_t>(at + kMember.size()),
                                      text.begin() + static_cast<std::ptrdiff_t>(close), nullptr, false);
  if (!record.is_object()) return nullptr;
  return nlohmann::json{{"build", std::move(record)}};
}

// The files an earlier build wrote, from its manifest: `build.outputs`, or for a manifest of a
// toonc before it, the `files` and texture `file` entries. Empty when there is none.
std::vector<ListedOutput> listed_outputs(const fs::path& folder, std::string* fingerprint = nullptr) {
  std::string text;
  std::vector<ListedOutput> out;
  if (!read_file_text((folder / kManifest).string(), &text)) return out;
  auto m = trailing_build_record(text);
  if (m.is_null()) m = nlohmann::json::parse(text, nullptr, false);
  if (!m.is_object()) return out;
  // A manifest is input here (a user may have edited it): every member is looked up, never assumed.
  auto member = [](const nlohmann::json& j, const char* key) -> const nlohmann::json* {
    auto it = j.is_object() ? j.find(key) : j.end();
    return it == j.end() ? nullptr : &*it;
  };
  auto add = [&](const nlohmann::json* path, const nlohmann::json* entry) {
    if (!path || !path->is_string() || !safe_relative(path->get<std::string>())) return;
    ListedOutput o;
    o.path = path->get<std::string>();
    if (auto* size = entry ? member(*entry, "size") : nullptr; size && size->is_number_unsigned()) o.size = size->get<uint64_t>();
    if (auto* hash = entry ? member(*entry, "hash") : nullptr; hash && hash->is_string()) o.hash = hash->get<std::string>();
    out.push_back(o);
  };
  const nlohmann::json* build = member(m, "build");
  const nlohmann::json* outputs = build ? member(*build, "outputs") : nullptr;
  if (outputs && outputs->is_array()) {
    const nlohmann::json* inputs = member(*build, "inputs");
    if (fingerprint && inputs && inputs->is_string()) *fingerprint = inputs->get<std::string>();
    for (const auto& e : *outputs) add(member(e, "path"), &e);
    return out;
  }
  if (auto* files = member(m, "files"); files && files->is_array())
    for (const auto& e : *files) add(member(e, "path"), nullptr);
  if (auto* textures = member(m, "textures"); textures && textures->is_array())
    for (const auto& e : *textures) add(member(e, "file"), nullptr);
  return out;
}

// --- one build ---------------------------------------------------------------------------------

struct StagedPreset {
  fs::path folder;
  bool created = false;  // the folder did not exist before this build
  Journal journal;
};

void stage_preset(const BuildResult& r, StagedPreset& s, WriteSummary& summary) {
  s.journal.stage = std::string(kStagePrefix) + std::to_string(::getpid());
  struct stat st;
  if (!lstat_path(s.folder, &st)) {
    make_dirs(s.folder);
    s.created = true;
  } else if (!S_ISDIR(st.st_mode) && !(S_ISLNK(st.st_mode) && fs::is_directory(s.folder))) {
    throw WriteError("cannot write " + s.folder.string() + ": it is not a folder");
  }
  const fs::path stage = s.folder / s.journal.stage;
  std::error_code ec;
  fs::remove_all(stage, ec);
  auto stage_file = [&](const std::string& rel, std::string_view bytes) {
    if (same_bytes(s.folder / rel, bytes)) {
      ++summary.unchanged;
      return;
    }
    check_replaceable(s.folder, rel);
    make_dirs((stage / rel).parent_path());
    write_whole_file(stage / rel, bytes);
    s.journal.puts.push_back(rel);
    step_done();
  };
  std::set<std::string> produced;
  for (const auto& [rel, bytes] : r.outputs()) {
    stage_file(rel, bytes);
    produced.insert(rel);
  }
  stage_file(kManifest, r.manifest_json);
  produced.insert(kManifest);
  for (const auto& old : listed_outputs(s.folder)) {
    struct stat ost;
    if (!produced.count(old.path) && lstat_path(s.folder / old.path, &ost) && !S_ISDIR(ost.st_mode))
      s.journal.deletes.push_back(old.path);
  }
}

void discard(const std::vector<StagedPreset>& staged) {
  std::error_code ignored;
  for (const auto& s : staged) {
    if (s.journal.stage.empty()) continue;
    fs::remove_all(s.folder / s.journal.stage, ignored);
    if (s.created) ::rmdir(s.folder.c_str());  // only when still empty
  }
}

void add_summary(WriteSummary& total, const WriteSummary& part) {
  total.warnings.insert(total.warnings.end(), part.warnings.begin(), part.warnings.end());
  total.written += part.written;
  total.unchanged += part.unchanged;
  total.deleted += part.deleted;
}

// Runs `write_one(i, summary)` for each of `n` presets on worker threads (-j): each preset has
// its own folder, so they are independent, and writing ~900 small files one after another was
// most of a 30-preset build's serial tail. Summaries are added and the first failure reported
// in preset order, so the outcome is the same at any -j. Returns the failed preset's index and
// message; nullopt when all succeeded.
std::optional<std::pair<size_t, std::string>> for_each_preset(
    size_t n, WriteSummary& total, const std::function<void(size_t, WriteSummary&)>& write_one) {
  std::vector<WriteSummary> parts(n);
  std::vector<std::string> errors(n);
  parallel_for(n, [&](size_t i) {
    try {
      write_one(i, parts[i]);
    } catch (const std::exception& e) {
      errors[i] = e.what();
    }
  });
  for (const auto& part : parts) add_summary(total, part);
  for (size_t i = 0; i < n; ++i)
    if (!errors[i].empty()) return std::make_pair(i, errors[i]);
  return std::nullopt;
}

void commit_preset(const StagedPreset& s, WriteSummary& summary) {
  if (s.journal.puts.empty() && s.journal.deletes.empty()) {
    std::error_code ec;
    fs::remove_all(s.folder / s.journal.stage, ec);
    return;
  }
  // The journal appears whole or not at all (a rename), and only after every file is staged.
  write_whole_file(s.folder / kJournalTemp, journal_text(s.journal));
  step_done();
  if (::rename((s.folder / kJournalTemp).c_str(), (s.folder / kJournal).c_str()) != 0)
    fail("write", s.folder / kJournal, errno);
  step_done();
  apply_journal(s.folder, s.journal, summary);
}

}  // namespace

// The same list, in the same order, as BuildResult::outputs() and the manifest, deferred
// textures included (`toonc outputs` names what a build would write).
std::vector<std::string> output_files(const BuildResult& r) {
  std::vector<std::string> out;
  for (const auto& f : r.files) out.push_back(f.path);
  for (const auto& b : r.binaries) out.push_back(b.path);
  out.push_back(kManifest);
  return out;
}

void set_output_writer_kill_point(long step) {
  g_kill_at = step;
  g_steps = 0;
}

long output_writer_steps() { return g_steps; }

std::unique_ptr<OutputLock> OutputLock::acquire(const std::string& out_dir, bool create, std::string* error) {
  std::error_code ec;
  if (!fs::is_directory(out_dir, ec)) {
    if (!create) return nullptr;
    fs::create_directories(out_dir, ec);
    if (ec) {
      *error = "cannot create the output folder " + out_dir + ": " + write_failure_reason(ec.value());
      return nullptr;
    }
  }
  fs::path lock_path = fs::path(out_dir) / kLockFile;
  int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) {
    *error = "cannot open the lock file " + lock_path.string() + ": " + write_failure_reason(errno);
    return nullptr;
  }
  while (::flock(fd, LOCK_EX) != 0) {
    if (errno == EINTR) continue;
    *error = "cannot lock " + lock_path.string() + ": " + write_failure_reason(errno);
    ::close(fd);
    return nullptr;
  }
  return std::unique_ptr<OutputLock>(new OutputLock(out_dir, fd));
}

OutputLock::~OutputLock() { ::close(fd_); }  // closing releases the flock

std::string repair_preset_folder(const OutputLock& lock, const std::string& name, WriteSummary* summary) {
  WriteSummary local;
  WriteSummary& sum = summary ? *summary : local;
  const fs::path folder = fs::path(lock.dir()) / name;
  std::string text;
  try {
    if (read_file_text((folder / kJournal).string(), &text)) {
      Journal j;
      if (!parse_journal(text, &j))
        return (folder / kJournal).string() + " is not a journal this toonc can finish; the folder may be "
               "half-updated by a stopped build: delete the journal and build again (a rebuild rewrites "
               "every file that differs)";
      apply_journal(folder, j, sum);
      sum.warnings.push_back("finished the update of " + folder.string() + " that a stopped build left half done");
    }
  } catch (const std::exception& e) {
    return std::string("cannot finish the stopped build's update of ") + folder.string() + ": " + e.what();
  }
  remove_stale_staging(folder, "", sum);
  return "";
}

bool preset_up_to_date(const OutputLock& lock, const std::string& name, const std::string& fingerprint) {
  const fs::path folder = fs::path(lock.dir()) / name;
  std::string recorded;
  std::vector<ListedOutput> outputs = listed_outputs(folder, &recorded);
  if (fingerprint.empty() || recorded != fingerprint || outputs.empty()) return false;
  for (const auto& o : outputs) {
    struct stat st;
    if (!lstat_path(folder / o.path, &st) || !S_ISREG(st.st_mode) || uint64_t(st.st_size) != o.size) return false;
    std::string bytes;
    if (!read_file_text((folder / o.path).string(), &bytes) || content_hash(bytes) != o.hash) return false;
  }
  return true;
}

std::string write_outputs(const std::vector<const BuildResult*>& results, const std::string& out_dir,
                          WriteSummary* summary, const OutputLock* held) {
  WriteSummary local;
  WriteSummary& sum = summary ? *summary : local;
  std::unique_ptr<OutputLock> own;
  std::string error;
  if (!held) {
    own = OutputLock::acquire(out_dir, true, &error);
    if (!own) return "cannot write the outputs: " + error;
    held = own.get();
  }
  remove_dead_swap_folders(out_dir, sum);
  for (const BuildResult* r : results) {
    std::string why = repair_preset_folder(*held, r->folder, &sum);
    if (!why.empty()) return "cannot write the outputs: " + why;
  }
  std::vector<StagedPreset> staged;
  for (const BuildResult* r : results) staged.push_back({fs::path(out_dir) / r->folder, false, {}});
  auto stage_failure = for_each_preset(results.size(), sum, [&](size_t i, WriteSummary& part) {
    stage_preset(*results[i], staged[i], part);
  });
  if (stage_failure) {
    discard(staged);
    sum.written = 0;
    return "cannot write the outputs (nothing was changed): " + stage_failure->second;
  }
  // Every preset is staged: commit each. A rename inside one folder does not run out of space,
  // so a failure here is rare; the journal then stays and the next build finishes it.
  auto commit_failure = for_each_preset(staged.size(), sum, [&](size_t i, WriteSummary& part) {
    commit_preset(staged[i], part);
  });
  if (commit_failure)
    return "cannot write the outputs: " + commit_failure->second + " (" + staged[commit_failure->first].folder.string() +
           " is half-updated; its journal lets the next build finish it)";
  return "";
}

}  // namespace toonc
