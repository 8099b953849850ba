#include "pipeline/output_writer.h"

#include "io/file_io.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <system_error>

namespace toonc {
namespace fs = std::filesystem;

namespace {

void write_file(const fs::path& path, const void* data, size_t size) {
  if (!write_file_text(path.string(), std::string(static_cast<const char*>(data), size)))
    throw fs::filesystem_error("cannot write", path, std::make_error_code(std::errc::io_error));
}

// What write_preset() writes, relative to the preset's folder; keep the two in step.
void write_preset(const BuildResult& r, const fs::path& dir) {
  for (const auto& f : r.files) write_file(dir / f.path, f.text.data(), f.text.size());
  for (const auto& b : r.binaries) write_file(dir / b.path, b.bytes.data(), b.bytes.size());
  write_file(dir / "manifest.json", r.manifest_json.data(), r.manifest_json.size());
}

}  // namespace

std::vector<std::string> output_files(const BuildResult& r) {
  std::vector<std::string> out;
  for (const auto& f : r.files) out.push_back(f.path);
  for (const auto& b : r.binaries) out.push_back(b.path);
  out.push_back("manifest.json");
  return out;
}

std::string write_outputs(const std::vector<const BuildResult*>& results, const std::string& out_dir) {
  const fs::path root(out_dir);
  const std::string tag = ".toonc-" + std::to_string(::getpid());
  std::vector<std::pair<fs::path, fs::path>> staged;  // (temporary, final)
  try {
    fs::create_directories(root);
    for (const BuildResult* r : results) {
      fs::path tmp = root / (tag + "-new-" + r->folder);
      fs::remove_all(tmp);
      write_preset(*r, tmp);
      staged.emplace_back(tmp, root / r->folder);
    }
    // Every preset is on disk: swap each into place. A rename within one folder is atomic.
    for (const auto& [tmp, final_dir] : staged) {
      fs::path old = root / (tag + "-old-" + final_dir.filename().string());
      bool had_old = fs::exists(final_dir);
      if (had_old) fs::rename(final_dir, old);
      fs::rename(tmp, final_dir);
      if (had_old) fs::remove_all(old);
    }
  } catch (const std::exception& e) {
    std::error_code ignored;
    for (const auto& [tmp, final_dir] : staged) fs::remove_all(tmp, ignored);
    for (const BuildResult* r : results) fs::remove_all(root / (tag + "-new-" + r->folder), ignored);
    return std::string("cannot write the outputs: ") + e.what();
  }
  return "";
}

}  // namespace toonc
