// The output contract of lib/pipeline/output_writer.h, tried for real: per-file updates keep
// unchanged files' mtimes, only files toonc wrote are deleted, foreign files are never touched,
// a staging failure in any preset changes nothing, a process SIGKILLed at every step of the
// writer leaves each folder as before or (after the repair the next build does) as after, two
// writers into one folder always leave one whole build, and a full file system changes nothing.
#include <gtest/gtest.h>

#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "concurrency/parallel_for.h"
#include "pipeline/build_inputs.h"
#include "pipeline/output_writer.h"
#include "pipeline/pipeline.h"
#include "test_support.h"

namespace toonc {
namespace {

namespace fs = std::filesystem;
using Files = std::map<std::string, std::string>;  // path in the preset folder -> bytes

// Two builds of one preset: B changes a value (some files change) and drops HLSL (its files
// must be deleted). No shader validation: the writer does not care, and it keeps this fast.
struct Builds {
  BuildResult a, b, other;  // `other`: a second preset, for the across-presets cases
};

const Builds& builds() {
  static const Builds b = [] {
    Builds out;
    std::string text = test::read_text(test::source_path("style_presets/study_hatch.json"));
    BuildOptions options;
    options.validate = false;
    out.a = compile_preset_text(text, "study_hatch.json", options);
    std::string changed = text;
    changed.replace(changed.find("\"width\": 0.02"), 13, "\"width\": 0.03");
    options.targets = {Target::Godot, Target::Glsl};
    out.b = compile_preset_text(changed, "study_hatch.json", options);
    out.other = compile_preset_text(test::read_text(test::source_path("style_presets/flat_minimal.json")),
                                    "flat_minimal.json", options);
    return out;
  }();
  return b;
}

Files expected_files(const BuildResult& r) {
  Files f;
  for (const auto& [path, bytes] : r.outputs()) f[path] = std::string(bytes);
  f["manifest.json"] = r.manifest_json;
  return f;
}

// Every regular file under `dir`, by relative path.
Files files_in(const fs::path& dir) {
  Files f;
  if (!fs::exists(dir)) return f;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) f[fs::relative(e.path(), dir).generic_string()] = test::read_text(e.path().string());
  return f;
}

// The folder without the foreign files a test put there.
Files toonc_files(const fs::path& dir, const Files& foreign) {
  Files f = files_in(dir);
  for (const auto& [path, bytes] : foreign) f.erase(path);
  return f;
}

int64_t mtime_ns(const fs::path& p) {
  struct stat st;
  EXPECT_EQ(::stat(p.c_str(), &st), 0) << p;
  return int64_t(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
}

void set_old_mtime(const fs::path& p) {
  struct timespec times[2] = {{1000000000, 0}, {1000000000, 0}};
  ASSERT_EQ(::utimensat(AT_FDCWD, p.c_str(), times, AT_SYMLINK_NOFOLLOW), 0);
}

void write_text(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// Godot's sidecars and a user's own files, which no build may touch.
const Files kForeign = {{"textures/hatch_pattern.png.import", "[remap]\nimporter=\"texture\"\n"},
                        {"godot/toon.gdshader.import_notes.txt", "mine\n"},
                        {"hlsl/my_own.hlsl", "// a user's file in a folder toonc writes\n"},
                        {"README.txt", "user notes\n"}};

class OutputWriter : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("toonc_writer_test_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    out_ = root_ / "out";
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  std::string write(const std::vector<const BuildResult*>& results, WriteSummary* summary = nullptr) {
    return write_outputs(results, out_.string(), summary);
  }
  void add_foreign() {
    for (const auto& [path, text] : kForeign) write_text(out_ / "study_hatch" / path, text);
  }
  void expect_foreign_intact() {
    for (const auto& [path, text] : kForeign)
      EXPECT_EQ(test::read_text((out_ / "study_hatch" / path).string()), text) << path;
  }
  fs::path root_, out_;
};

TEST_F(OutputWriter, RewritesOnlyChangedFilesAndKeepsTheOthersMtime) {
  const Builds& b = builds();
  ASSERT_EQ(write({&b.a}), "");
  fs::path dir = out_ / "study_hatch";
  EXPECT_EQ(files_in(dir), expected_files(b.a));
  for (const auto& [path, bytes] : expected_files(b.a)) set_old_mtime(dir / path);

  WriteSummary same;
  ASSERT_EQ(write({&b.a}, &same), "");  // the same build again: nothing is rewritten
  EXPECT_EQ(same.written, 0u);
  for (const auto& [path, bytes] : expected_files(b.a)) EXPECT_EQ(mtime_ns(dir / path), 1000000000LL * 1000000000) << path;

  WriteSummary changed;
  ASSERT_EQ(write({&b.b}, &changed), "");
  EXPECT_EQ(files_in(dir), expected_files(b.b));
  Files before = expected_files(b.a), after = expected_files(b.b);
  size_t kept = 0;
  for (const auto& [path, bytes] : after) {
    bool same_bytes = before.count(path) && before[path] == bytes;
    EXPECT_EQ(mtime_ns(dir / path) == 1000000000LL * 1000000000, same_bytes) << path;
    kept += same_bytes;
  }
  EXPECT_GT(kept, 3u);  // e.g. the textures and the untouched shaders
  EXPECT_EQ(changed.unchanged, kept);
  EXPECT_GT(changed.deleted, 0u);  // hlsl/*.hlsl
  EXPECT_FALSE(fs::exists(dir / "hlsl"));  // emptied, and toonc made it
}

TEST_F(OutputWriter, DeletesOnlyWhatItWroteAndNeverTouchesForeignFiles) {
  const Builds& b = builds();
  ASSERT_EQ(write({&b.a}), "");
  add_foreign();
  for (const auto& [path, text] : kForeign) set_old_mtime(out_ / "study_hatch" / path);
  ASSERT_EQ(write({&b.b}), "");  // drops HLSL: hlsl/ keeps the user's file
  expect_foreign_intact();
  for (const auto& [path, text] : kForeign) EXPECT_EQ(mtime_ns(out_ / "study_hatch" / path), 1000000000LL * 1000000000);
  EXPECT_EQ(toonc_files(out_ / "study_hatch", kForeign), expected_files(b.b));
  EXPECT_FALSE(fs::exists(out_ / "study_hatch/hlsl/toon.hlsl"));
}

TEST_F(OutputWriter, ManifestPathsLeavingTheFolderAreNeverDeleted) {
  const Builds& b = builds();
  ASSERT_EQ(write({&b.a}), "");
  write_text(root_ / "victim.txt", "keep me\n");
  // A tampered manifest that lists files outside its folder.
  auto m = nlohmann::json::parse(test::read_text((out_ / "study_hatch/manifest.json").string()));
  m["build"]["outputs"].push_back({{"path", "../../victim.txt"}, {"size", 8}, {"hash", "0"}});
  m["build"]["outputs"].push_back({{"path", (root_ / "victim.txt").string()}, {"size", 8}, {"hash", "0"}});
  write_text(out_ / "study_hatch/manifest.json", m.dump());
  ASSERT_EQ(write({&b.b}), "");
  EXPECT_EQ(test::read_text((root_ / "victim.txt").string()), "keep me\n");
}

TEST_F(OutputWriter, AStagingFailureInAnyPresetChangesNothing) {
  const Builds& b = builds();
  ASSERT_EQ(write({&b.a}), "");
  Files before = files_in(out_);
  // The second preset's folder cannot take its files: `glsl` is a file there.
  write_text(out_ / "flat_minimal/glsl", "in the way\n");
  before = files_in(out_);
  std::string error = write({&b.b, &b.other});
  EXPECT_NE(error.find("cannot write the outputs (nothing was changed)"), std::string::npos) << error;
  EXPECT_NE(error.find("flat_minimal/glsl is not a folder"), std::string::npos) << error;
  EXPECT_EQ(files_in(out_), before);  // study_hatch as before, no stage folder, no journal
}

// Presets are staged and committed on worker threads (-j): the summary and the failure a build
// reports are the same at any -j, the first failing preset in the order given.
TEST_F(OutputWriter, EveryJobCountReportsTheSameSummaryAndFirstFailure) {
  const Builds& b = builds();
  struct RestoreJobs {
    ~RestoreJobs() { set_default_jobs(default_jobs()); }
  } restore;
  std::vector<std::string> errors, summaries;
  for (int jobs : {1, 4}) {
    set_default_jobs(jobs);
    fs::remove_all(out_);
    WriteSummary summary;
    ASSERT_EQ(write({&b.a, &b.other}, &summary), "") << "-j" << jobs;
    ASSERT_EQ(write({&b.b, &b.other}, &summary), "") << "-j" << jobs;
    EXPECT_EQ(files_in(out_ / "study_hatch"), expected_files(b.b)) << "-j" << jobs;
    EXPECT_EQ(files_in(out_ / "flat_minimal"), expected_files(b.other)) << "-j" << jobs;
    summaries.push_back(std::to_string(summary.written) + " " + std::to_string(summary.unchanged) + " " +
                        std::to_string(summary.deleted));
    // Both presets' folders cannot take their files: `glsl` is a file in each.
    fs::remove_all(out_);
    write_text(out_ / "flat_minimal/glsl", "in the way\n");
    write_text(out_ / "study_hatch/glsl", "in the way\n");
    write_text(out_ / ".toonc.lock", "");  // made by the first write; not a change
    Files before = files_in(out_);
    errors.push_back(write({&b.b, &b.other}));
    EXPECT_NE(errors.back().find("study_hatch/glsl is not a folder"), std::string::npos) << errors.back();
    EXPECT_EQ(files_in(out_), before) << "-j" << jobs;
  }
  EXPECT_EQ(summaries[0], summaries[1]);
  EXPECT_EQ(errors[0], errors[1]);
}

TEST_F(OutputWriter, LeftoversOfDeadBuildsAreCleanedUp) {
  const Builds& b = builds();
  ASSERT_EQ(write({&b.a}), "");
  pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);  // a pid that no process has now
  std::string tag = ".toonc-" + std::to_string(dead);
  write_text(out_ / "study_hatch" / ".toonc-stage-1" / "glsl/toon.frag", "half staged");
  write_text(out_ / "study_hatch" / ".toonc-journal.tmp", "toonc-journal 1\n");
  write_text(out_ / (tag + "-new-study_hatch") / "manifest.json", "{}");
  write_text(out_ / (tag + "-old-gone") / "manifest.json", "{\"old\": true}");  // killed between the renames
  WriteSummary summary;
  ASSERT_EQ(write({&b.b}, &summary), "");
  EXPECT_FALSE(fs::exists(out_ / "study_hatch/.toonc-stage-1"));
  EXPECT_FALSE(fs::exists(out_ / "study_hatch/.toonc-journal.tmp"));
  EXPECT_FALSE(fs::exists(out_ / (tag + "-new-study_hatch")));
  EXPECT_EQ(test::read_text((out_ / "gone/manifest.json").string()), "{\"old\": true}");  // put back
  EXPECT_EQ(files_in(out_ / "study_hatch"), expected_files(b.b));
}

// Stops a writer (a forked child) with SIGKILL at every one of its steps in turn: before the
// repair the folder is A or mid-commit (journal present); after it, A or B exactly, with the
// foreign files untouched and nothing of the writer left.
TEST_F(OutputWriter, KilledAtEveryStepLeavesBeforeOrAfter) {
  const Builds& b = builds();
  const Files a_files = expected_files(b.a), b_files = expected_files(b.b);
  int kills = 0, befores = 0, afters = 0;
  for (long step = 1; step < 200; ++step) {
    fs::remove_all(out_);
    ASSERT_EQ(write({&b.a}), "");
    add_foreign();
    pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      set_output_writer_kill_point(step);
      ::_exit(write({&b.b}).empty() ? 0 : 1);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    fs::path dir = out_ / "study_hatch";
    if (WIFEXITED(status)) {  // past the last step: the build finished
      EXPECT_EQ(WEXITSTATUS(status), 0);
      EXPECT_EQ(toonc_files(dir, kForeign), b_files);
      break;
    }
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "step " << step;
    ++kills;
    if (!fs::exists(dir / ".toonc-journal")) {
      Files now = toonc_files(dir, kForeign);
      for (auto it = now.begin(); it != now.end();)  // staging is hidden (a dot folder)
        it = it->first.rfind(".toonc-", 0) == 0 ? now.erase(it) : std::next(it);
      EXPECT_TRUE(now == a_files || now == b_files) << "step " << step << ": neither before nor after, no journal";
    }
    std::string error;
    auto lock = OutputLock::acquire(out_.string(), false, &error);
    ASSERT_TRUE(lock) << error;
    ASSERT_EQ(repair_preset_folder(*lock, "study_hatch", nullptr), "");
    Files now = toonc_files(dir, kForeign);
    bool before = now == a_files, after = now == b_files;
    EXPECT_TRUE(before || after) << "step " << step << ": after the repair neither A nor B";
    befores += before, afters += after;
    expect_foreign_intact();
  }
  EXPECT_GT(kills, 10);  // every staged file, the journal, each rename and deletion
  EXPECT_GT(befores, 0);
  EXPECT_GT(afters, 0);
}

// Two writers (forked) into one folder, many rounds each, while this process checks, holding
// the lock, that the folder is always one whole build.
TEST_F(OutputWriter, ConcurrentBuildsIntoOneFolderEachLeaveAWholeBuild) {
  const Builds& b = builds();
  const Files a_files = expected_files(b.a), b_files = expected_files(b.b);
  ASSERT_EQ(write({&b.a}), "");
  add_foreign();
  std::vector<pid_t> writers;
  for (int w = 0; w < 2; ++w) {
    pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      bool ok = true;
      for (int round = 0; round < 25; ++round) ok = ok && write({(round + w) % 2 ? &b.b : &b.a}).empty();
      ::_exit(ok ? 0 : 1);
    }
    writers.push_back(child);
  }
  int checks = 0;
  for (bool running = true; running;) {
    running = false;
    for (pid_t p : writers) running = running || ::waitpid(p, nullptr, WNOHANG) == 0;
    std::string error;
    auto lock = OutputLock::acquire(out_.string(), false, &error);
    ASSERT_TRUE(lock) << error;
    Files now = toonc_files(out_ / "study_hatch", kForeign);
    ASSERT_TRUE(now == a_files || now == b_files) << "a mix of two builds after " << checks << " checks";
    ++checks;
  }
  for (pid_t p : writers) {
    int status = 0;
    if (::waitpid(p, &status, 0) == p) {
      EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    }
  }
  expect_foreign_intact();
  EXPECT_GT(checks, 1);
}

// A full file system (a 2 MiB tmpfs, filled up): the build fails saying so, and changes nothing.
TEST_F(OutputWriter, AFullFileSystemChangesNothing) {
  fs::path mnt = root_ / "tmpfs";
  fs::create_directories(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=2m") != 0) {
    GTEST_SKIP() << "SKIPPED, not run: cannot mount a tmpfs at " << mnt << " (" << std::strerror(errno)
                 << "); the full-file-system case needs root with CAP_SYS_ADMIN (CI runs as root)";
  }
  struct Unmount {
    fs::path p;
    ~Unmount() { ::umount2(p.c_str(), MNT_DETACH); }
  } unmount{mnt};
  const Builds& b = builds();
  fs::path out = mnt / "out";
  ASSERT_EQ(write_outputs({&b.a}, out.string()), "");
  Files before = files_in(out);
  // Fill what is left, keeping a few KiB: staging the next build cannot complete.
  {
    std::ofstream filler(mnt / "filler", std::ios::binary);
    std::string block(4096, 'x');
    while (filler.write(block.data(), block.size()) && filler.flush()) {}
  }
  fs::resize_file(mnt / "filler", fs::file_size(mnt / "filler") - 8192);
  std::string error = write_outputs({&b.b}, out.string());
  EXPECT_NE(error.find("no space left on the device"), std::string::npos) << error;
  EXPECT_NE(error.find("nothing was changed"), std::string::npos) << error;
  EXPECT_EQ(files_in(out), before);
  fs::remove(mnt / "filler");
  EXPECT_EQ(write_outputs({&b.b}, out.string()), "");
  EXPECT_EQ(files_in(out / "study_hatch"), expected_files(b.b));
}

TEST(IncrementalInputs, FingerprintFollowsEveryInput) {
  std::string text = test::read_text(test::source_path("style_presets/study_hatch.json"));
  BuildOptions options;
  options.validate = false;
  BuildResult r = compile_preset_text(text, "study_hatch.json", options);
  ASSERT_TRUE(r.preset_ok);
  EXPECT_EQ(r.inputs_fingerprint, inputs_fingerprint(text, r.style, options));
  std::string changed = text;
  changed.replace(changed.find("\"opacity\": 1.0"), 14, "\"opacity\": 0.9");
  EXPECT_NE(inputs_fingerprint(changed, r.style, options), r.inputs_fingerprint);
  BuildOptions baked = options;
  baked.plan.bake = true;
  EXPECT_NE(inputs_fingerprint(text, r.style, baked), r.inputs_fingerprint);
  BuildOptions cost = options;
  cost.measure_cost = true;
  EXPECT_NE(inputs_fingerprint(text, r.style, cost), r.inputs_fingerprint);
  BuildOptions glsl = options;
  glsl.targets = {Target::Glsl};
  EXPECT_NE(inputs_fingerprint(text, r.style, glsl), r.inputs_fingerprint);
}

}  // namespace
}  // namespace toonc
