#include "pipeline/build_inputs.h"

#include <cstring>
#include <map>

#include "io/file_io.h"
#include "pipeline/pipeline.h"

namespace toonc {

const std::map<std::string, std::string_view>& embedded_files();  // generated/embedded_files.cpp

namespace {

// 8 bytes a step, multiply-xorshift mixing (in the spirit of MurmurHash64A): a few GB/s, so
// hashing every output of a no-op rebuild costs well under a millisecond per preset.
uint64_t hash_bytes(std::string_view bytes, uint64_t seed) {
  const uint64_t m = 0xC6A4A7935BD1E995ull;
  uint64_t h = seed ^ (bytes.size() * m);
  size_t i = 0;
  for (; i + 8 <= bytes.size(); i += 8) {
    uint64_t k;
    std::memcpy(&k, bytes.data() + i, 8);
    k *= m, k ^= k >> 47, k *= m;
    h ^= k, h *= m;
  }
  uint64_t tail = 0;
  for (size_t j = 0; i + j < bytes.size(); ++j) tail |= uint64_t(uint8_t(bytes[i + j])) << (8 * j);
  h ^= tail, h *= m;
  h ^= h >> 47, h *= m, h ^= h >> 47;
  return h;
}

std::string hex(uint64_t v) {
  static const char digits[] = "0123456789abcdef";
  std::string out(16, '0');
  for (int i = 15; i >= 0; --i, v >>= 4) out[i] = digits[v & 15];
  return out;
}

// Adds one named part to a running fingerprint: its name and length frame it, so parts cannot
// run into each other.
void mix(uint64_t& h, std::string_view name, std::string_view bytes) {
  h = hash_bytes(name, h);
  h = hash_bytes(bytes, h ^ bytes.size());
}

// toonc's own part: its version and every compiled-in template, computed once per process.
uint64_t toonc_part() {
  static const uint64_t part = [] {
    uint64_t h = 0x746F6F6E63ull;  // "toonc"
    mix(h, "version", TOONC_VERSION);
    for (const auto& [name, text] : embedded_files()) mix(h, name, text);
    return h;
  }();
  return part;
}

std::string options_key(const BuildOptions& o) {
  std::string key = "targets:";
  for (Target t : o.targets) key += std::string(target_name(t)) + ",";
  key += " validate:" + std::to_string(o.validate) + " bake:" + std::to_string(o.plan.bake) +
         " cost:" + std::to_string(o.measure_cost) + " outside:" + std::to_string(o.preset.allow_outside_paths);
  return key;
}

}  // namespace

std::string content_hash(std::string_view bytes) { return hex(hash_bytes(bytes, 0x9E3779B97F4A7C15ull)); }

namespace {

// Every file the preset names, with the bytes the preset reader checked (never a second read).
std::vector<std::pair<std::string, const std::vector<uint8_t>*>> referenced(const StyleModel& style) {
  std::vector<std::pair<std::string, const std::vector<uint8_t>*>> out;
  if (style.hatching.enabled && !style.hatching.source.generated && !style.hatching.source.resolved_path.empty())
    out.emplace_back(style.hatching.source.resolved_path, &style.hatching.source.png);
  for (const TextureMap* m : {&style.maps.base, &style.maps.shade, &style.maps.normal, &style.maps.control,
                              &style.maps.emission})
    if (m->present) out.emplace_back(m->resolved_path, &m->png);
  return out;
}

}  // namespace

std::vector<std::string> preset_referenced_files(const StyleModel& style) {
  std::vector<std::string> out;
  for (const auto& [path, bytes] : referenced(style)) out.push_back(path);
  return out;
}

std::string inputs_fingerprint(const std::string& preset_bytes, const StyleModel& style, const BuildOptions& options) {
  uint64_t h = toonc_part();
  mix(h, "preset", preset_bytes);
  for (const auto& [path, checked] : referenced(style)) {
    std::string bytes(checked->begin(), checked->end());
    if (bytes.empty() && !read_file_text(path, &bytes)) bytes = std::string("\0missing", 8);
    mix(h, "file", bytes);
  }
  if (!options.plan.scene.source_file.empty()) {
    std::string bytes;
    mix(h, "scene", read_file_text(options.plan.scene.source_file, &bytes) ? bytes : std::string("\0missing", 8));
  }
  mix(h, "options", options_key(options));
  return hex(h);
}

}  // namespace toonc
