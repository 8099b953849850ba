// lib/io and lib/diag under hostile conditions: a referenced file is read once through one
// checked descriptor (a swap race never ships another file), writes report a full disk or a
// read-only file system as such, and untrusted text is escaped before it reaches a message.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "diag/diagnostics.h"
#include "image/image.h"
#include "io/file_io.h"
#include "pipeline/pipeline.h"
#include "test_support.h"

namespace toonc {
namespace {

namespace fs = std::filesystem;

class CheckedRead_ : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("toonc_checked_read_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "in");
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }
  static void put(const fs::path& p, const std::string& bytes) {
    std::ofstream out(p, std::ios::binary);
    out << bytes;
  }
  static std::string png(int side, uint8_t value) {
    ImageRGBA8 image(side, side);
    for (auto& p : image.pixels) p = value;
    std::vector<uint8_t> bytes;
    std::string error;
    EXPECT_TRUE(encode_png(image, &bytes, &error)) << error;
    return std::string(bytes.begin(), bytes.end());
  }
  fs::path root_;
};

TEST_F(CheckedRead_, ReadsTheWholeFileThroughOneDescriptor) {
  put(root_ / "in/a.txt", "hello");
  CheckedRead r = read_checked_file((root_ / "in/a.txt").string(), {1024, (root_ / "in").string(), "the file"});
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.bytes, "hello");
}

TEST_F(CheckedRead_, RefusesAFinalSymbolicLinkOnlyWhereContainmentMatters) {
  put(root_ / "secret.txt", "secret");
  fs::create_symlink(root_ / "secret.txt", root_ / "in/link.txt");
  CheckedRead contained = read_checked_file((root_ / "in/link.txt").string(), {1024, (root_ / "in").string(), "x"});
  EXPECT_FALSE(contained.ok);
  EXPECT_TRUE(contained.outside);
  EXPECT_EQ(contained.error, "x is a symbolic link (give the file itself)");
  CheckedRead free = read_checked_file((root_ / "in/link.txt").string(), {1024, "", "x"});
  EXPECT_TRUE(free.ok) << free.error;
  EXPECT_EQ(free.bytes, "secret");
}

TEST_F(CheckedRead_, ChecksContainmentOnTheDescriptorThroughFolderLinks) {
  fs::create_directories(root_ / "elsewhere");
  put(root_ / "elsewhere/t.txt", "t");
  fs::create_directory_symlink(root_ / "elsewhere", root_ / "in/sub");
  CheckedRead r = read_checked_file((root_ / "in/sub/t.txt").string(), {1024, (root_ / "in").string(), "x"});
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.outside);
  EXPECT_NE(r.error.find("leads outside the preset's folder"), std::string::npos) << r.error;
  // A link that stays inside is fine.
  fs::create_directories(root_ / "in/real");
  put(root_ / "in/real/u.txt", "u");
  fs::create_directory_symlink(root_ / "in/real", root_ / "in/alias");
  EXPECT_TRUE(read_checked_file((root_ / "in/alias/u.txt").string(), {1024, (root_ / "in").string(), "x"}).ok);
}

TEST_F(CheckedRead_, CapsTheSizeFromFstatBeforeReading) {
  put(root_ / "in/big", "");
  fs::resize_file(root_ / "in/big", 1ull << 32);  // sparse: 4 GiB that costs no disk
  CheckedRead r = read_checked_file((root_ / "in/big").string(), {1u << 20, "", "the file"});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "the file is 4294967296 bytes; toonc reads at most 1 MiB");
  EXPECT_TRUE(r.bytes.empty());
}

TEST_F(CheckedRead_, NeverBlocksOnAFifoAndRefusesWhatIsNotARegularFile) {
  ASSERT_EQ(::mkfifo((root_ / "in/fifo").c_str(), 0644), 0);
  EXPECT_EQ(read_checked_file((root_ / "in/fifo").string(), {}).error, "the file is not a regular file");
  EXPECT_EQ(read_checked_file((root_ / "in").string(), {}).error, "the file is a folder");
  EXPECT_EQ(read_checked_file("/dev/zero", {}).error, "the file is not a regular file");
  EXPECT_EQ(read_checked_file(std::string("a\0b", 3), {}).error, "the file has a NUL character in its path");
}

// The issue's race: a checked texture swapped for a link to another file between the check and
// a second read shipped that file. Now the shipped bytes are the checked bytes, whatever the
// timing: over many rounds, a build either refuses the link or ships the real PNG's bytes.
TEST_F(CheckedRead_, SwappingTheTextureForALinkNeverShipsAnotherFile) {
  const std::string real = png(16, 100), secret = png(16, 7);  // the secret decodes too: the worst case
  put(root_ / "secret.png", secret);
  put(root_ / "in/look.json",
      R"({"name": "h", "hatching": {"source": {"kind": "threshold_texture", "texture": "ink.png"}}})");
  put(root_ / "in/real.png", real);
  fs::copy_file(root_ / "in/real.png", root_ / "in/ink.png");
  std::atomic<bool> stop{false};
  std::atomic<int> swaps{0};
  // Each swap is an atomic rename over ink.png: a copy of the real PNG, or the link.
  std::thread swapper([&] {
    for (int i = 0; !stop; ++i) {
      std::error_code ec;
      fs::remove(root_ / "in/next.png", ec);
      if (i % 2 == 0) fs::create_hard_link(root_ / "in/real.png", root_ / "in/next.png", ec);
      else fs::create_symlink(root_ / "secret.png", root_ / "in/next.png", ec);
      fs::rename(root_ / "in/next.png", root_ / "in/ink.png", ec);
      ++swaps;
    }
  });
  BuildOptions options;
  options.validate = false;
  options.targets = {Target::Glsl};
  int shipped = 0, refused = 0;
  // At least 400 builds, and on until the race was seen both ways over at least 1000 swaps (a
  // loaded machine may starve the swapper for a while); never more than 30 s.
  auto start = std::chrono::steady_clock::now();
  for (int round = 0; round < 400 || swaps < 1000 || shipped == 0 || refused == 0; ++round) {
    if (std::chrono::steady_clock::now() - start > std::chrono::seconds(30)) break;
    BuildResult r = compile_preset_file((root_ / "in/look.json").string(), options);
    bool any = false;
    for (const auto& b : r.binaries) {
      if (b.path != "textures/hatch_pattern.png") continue;
      any = true;
      std::string bytes(b.bytes.begin(), b.bytes.end());
      ASSERT_NE(bytes, secret) << "round " << round << " shipped the file behind the link";
      ASSERT_EQ(bytes, real) << "round " << round;
    }
    if (any) {
      ++shipped;
    } else {
      ++refused;
      EXPECT_TRUE(r.diagnostics.has_errors());
    }
  }
  stop = true;
  swapper.join();
  std::printf("swap race: %d builds, %d swaps, %d shipped the real PNG, %d refused the link\n", shipped + refused,
              swaps.load(), shipped, refused);
  EXPECT_GE(swaps.load(), 1000) << "the race needs many swaps to mean anything";
  EXPECT_GT(shipped, 0);
  EXPECT_GT(refused, 0) << "never caught the link: the test did not race";
}

TEST_F(CheckedRead_, AFullDiskIsReportedAsSuch) {
  std::string error;
  EXPECT_FALSE(write_file_text("/dev/full", "bytes", &error));
  EXPECT_EQ(error, "cannot write /dev/full: no space left on the device");
}

// A real full file system and a read-only one: a small tmpfs, when this process may mount one.
TEST_F(CheckedRead_, FullAndReadOnlyFileSystemsAreReportedAsSuch) {
  fs::path mnt = root_ / "mnt";
  fs::create_directories(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=64k") != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno)
                 << "; needs root with CAP_SYS_ADMIN): the /dev/full test above still covers ENOSPC";
  std::string error;
  EXPECT_FALSE(write_file_text((mnt / "big.bin").string(), std::string(1 << 20, 'x'), &error));
  EXPECT_NE(error.find("no space left on the device"), std::string::npos) << error;
  ASSERT_EQ(::mount("tmpfs", mnt.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, "size=64k"), 0) << std::strerror(errno);
  EXPECT_FALSE(write_file_text((mnt / "a.txt").string(), "a", &error));
  EXPECT_NE(error.find("the file system is read-only"), std::string::npos) << error;
  EXPECT_FALSE(write_file_text((mnt / "sub/a.txt").string(), "a", &error));
  EXPECT_NE(error.find("the file system is read-only"), std::string::npos) << error;
  ::umount(mnt.c_str());
}

TEST(PrintableText, EscapesControlCharactersAndInvalidUtf8Once) {
  EXPECT_EQ(printable_text("a\nb\tc\rd"), "a\\nb\\tc\\rd");
  EXPECT_EQ(printable_text(std::string("x\0y", 3)), "x\\0y");
  EXPECT_EQ(printable_text("\x1b[31mred\x7f"), "\\x1b[31mred\\x7f");
  EXPECT_EQ(printable_text("\xC2\x9B" "31m"), "\\xc2\\x9b31m");  // C1 CSI
  EXPECT_EQ(printable_text("caf\xC3\xA9 \xE2\x9C\x93 \xF0\x9F\x99\x82"), "caf\xC3\xA9 \xE2\x9C\x93 \xF0\x9F\x99\x82");
  EXPECT_EQ(printable_text("\xC3\x28\xFF\xED\xA0\x80"), "\\xc3(\\xff\\xed\\xa0\\x80");  // bad byte, surrogate
  EXPECT_EQ(printable_text("\xE0\x80\xAF"), "\\xe0\\x80\\xaf");                    // overlong
  std::string once = printable_text("a\nb\x1b");
  EXPECT_EQ(printable_text(once), once);
}

TEST(PrintableText, EveryDiagnosticIsEscapedWhenAdded) {
  Diagnostics d;
  d.error("a\nb.json", {1, 2}, "name \"x\ny.json:1:1: error: forged\"");
  EXPECT_EQ(d.format(), "a\\nb.json:1:2: error: name \"x\\ny.json:1:1: error: forged\"\n");
}

// A runaway input keeps the first kErrorLimit errors and one note counting the rest; warnings
// still come through, and the count (which decides the exit code) stays exact.
TEST(ErrorLimit, ErrorsPastTheLimitAreCountedNotKept) {
  Diagnostics d;
  for (int i = 0; i < kErrorLimit + 250; ++i) d.error("p.json", {i + 1, 1}, "error " + std::to_string(i));
  d.warning("p.json", {1, 1}, "a warning after the limit");
  EXPECT_EQ(d.error_count(), kErrorLimit + 250);
  ASSERT_EQ(d.all().size(), size_t(kErrorLimit) + 2);
  EXPECT_EQ(d.all()[kErrorLimit].severity, Severity::Note);
  EXPECT_EQ(d.all()[kErrorLimit].message, "250 more errors after the first 100 not shown");
  EXPECT_EQ(d.all().back().severity, Severity::Warning);

  Diagnostics merged;
  merged.error("q.json", {1, 1}, "its own error");
  merged.append(d);
  EXPECT_EQ(merged.error_count(), kErrorLimit + 251);
  EXPECT_LE(merged.all().size(), size_t(kErrorLimit) + 3);
}

}  // namespace
}  // namespace toonc
