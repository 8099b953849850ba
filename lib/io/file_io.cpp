#include "io/file_io.h"

#include <fcntl.h>
#include <limits.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace toonc {
namespace {

// Closes a descriptor when it goes out of scope.
struct FdCloser {
  int fd;
  ~FdCloser() {
    if (fd >= 0) ::close(fd);
  }
};

std::string size_text(size_t bytes) {
  if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

// The real path of the file behind `fd` (Linux: /proc/self/fd), or "" when it cannot be known.
std::string descriptor_path(int fd) {
  char link[64], target[PATH_MAX + 1];
  std::snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  ssize_t n = ::readlink(link, target, PATH_MAX);
  if (n <= 0) return "";
  return std::string(target, static_cast<size_t>(n));
}

bool path_is_inside(const std::string& file, const std::string& folder) {
  if (folder == "/") return !file.empty() && file[0] == '/';
  return file.size() > folder.size() && file.compare(0, folder.size(), folder) == 0 && file[folder.size()] == '/';
}

}  // namespace

bool read_file_text(const std::string& path, std::string* text) {
  // One open, one fstat and reads straight into the string: a no-op rebuild reads every output
  // it checks, and an ifstream copied through a stringstream cost a fifth of it.
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  FdCloser closer{fd};
  struct stat st;
  if (::fstat(fd, &st) != 0 || S_ISDIR(st.st_mode)) return false;
  std::string bytes;
  if (S_ISREG(st.st_mode)) bytes.reserve(static_cast<size_t>(st.st_size));
  char chunk[65536];
  for (;;) {
    ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    if (n == 0) break;
    bytes.append(chunk, static_cast<size_t>(n));
  }
  *text = std::move(bytes);
  return true;
}

std::string write_failure_reason(int errno_value) {
  switch (errno_value) {
    case ENOSPC: return "no space left on the device";
    case EDQUOT: return "the disk quota is exceeded";
    case EROFS: return "the file system is read-only";
    case EACCES:
    case EPERM: return "permission denied";
    case EFBIG: return "the file is too large for the file system";
    case ENOTDIR: return "a part of the path is not a folder";
    case EEXIST: return "a file of that name is in the way";
    case ENAMETOOLONG: return "the path is too long";
    default: {
      std::string s = std::strerror(errno_value);
      if (!s.empty()) s[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(s[0])));
      return s;
    }
  }
}

bool write_file_text(const std::string& path, const std::string& text) {
  std::string ignored;
  return write_file_text(path, text, &ignored);
}

bool write_file_text(const std::string& path, const std::string& text, std::string* error) {
  std::error_code ec;
  std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path(), ec);
  if (ec) {
    *error = "cannot create the folder " + p.parent_path().string() + ": " + write_failure_reason(ec.value());
    return false;
  }
  // POSIX calls rather than a stream, so the reason (ENOSPC, EROFS, ...) survives to the message.
  int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    *error = "cannot write " + path + ": " + write_failure_reason(errno);
    return false;
  }
  FdCloser closer{fd};
  const char* data = text.data();
  size_t left = text.size();
  while (left > 0) {
    ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      *error = "cannot write " + path + ": " + write_failure_reason(n < 0 ? errno : ENOSPC);
      return false;
    }
    data += n;
    left -= static_cast<size_t>(n);
  }
  closer.fd = -1;
  if (::close(fd) != 0) {  // NFS and some FUSE file systems report a full disk only here
    *error = "cannot write " + path + ": " + write_failure_reason(errno);
    return false;
  }
  return true;
}

CheckedRead read_checked_file(const std::string& path, const CheckedReadOptions& options) {
  CheckedRead r;
  if (path.find('\0') != std::string::npos) {
    r.error = options.what + " has a NUL character in its path";
    return r;
  }
  int flags = O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK;  // a FIFO must not block the build
  if (!options.must_stay_in.empty()) flags |= O_NOFOLLOW;
  int fd = ::open(path.c_str(), flags);
  if (fd < 0) {
    int e = errno;
    if (e == ELOOP && !options.must_stay_in.empty()) {
      r.error = options.what + " is a symbolic link (give the file itself)";
      r.outside = true;
    } else if (e == ENOENT) {
      r.error = options.what + " does not exist";
      r.missing = true;
    } else {
      r.error = "cannot open " + options.what + ": " + write_failure_reason(e);
    }
    return r;
  }
  FdCloser closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    r.error = "cannot read " + options.what + ": " + write_failure_reason(errno);
    return r;
  }
  if (!S_ISREG(st.st_mode)) {
    r.error = options.what + (S_ISDIR(st.st_mode) ? " is a folder" : " is not a regular file");
    return r;
  }
  if (static_cast<unsigned long long>(st.st_size) > options.max_bytes) {
    r.error = options.what + " is " + std::to_string(static_cast<long long>(st.st_size)) +
              " bytes; toonc reads at most " + size_text(options.max_bytes);
    return r;
  }
  if (!options.must_stay_in.empty()) {
    std::error_code ec;
    std::string folder = std::filesystem::canonical(options.must_stay_in, ec).string();
    std::string real = descriptor_path(fd);
    if (ec || real.empty()) {
      r.error = "cannot tell where " + options.what + " lies (is /proc mounted?)";
      r.outside = true;
      return r;
    }
    if (!path_is_inside(real, folder)) {
      r.error = options.what + " leads outside the preset's folder (to " + real + ")";
      r.outside = true;
      return r;
    }
  }
  // Read through the same descriptor, never more than the cap (the file may grow meanwhile).
  r.bytes.resize(static_cast<size_t>(st.st_size));
  size_t got = 0;
  while (true) {
    if (got == r.bytes.size()) {
      if (r.bytes.size() > options.max_bytes) {
        r.error = options.what + " grew past " + size_text(options.max_bytes) + " while it was read";
        r.bytes.clear();
        return r;
      }
      r.bytes.resize(std::min(options.max_bytes + 1, r.bytes.size() + 65536));
    }
    ssize_t n = ::read(fd, &r.bytes[got], r.bytes.size() - got);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n < 0) {
      r.error = "cannot read " + options.what + ": " + write_failure_reason(errno);
      r.bytes.clear();
      return r;
    }
    if (n == 0) break;
    got += static_cast<size_t>(n);
  }
  r.bytes.resize(got);
  r.ok = true;
  return r;
}

}  // namespace toonc
