#include "godot_render/pck_writer.h"

#include <cmath>
#include <cstring>

namespace toonc::godot_render {
namespace {

constexpr uint32_t kMagic = 0x43504447;  // "GDPC"
constexpr uint32_t kFormatVersion = 3;
constexpr uint32_t kRelativeFileBase = 2;  // PACK_REL_FILEBASE: offsets count from the file base
constexpr size_t kAlignment = 16;

void put32(std::string& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
void put64(std::string& out, uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
void pad_to(std::string& out, size_t alignment) { out.append((alignment - out.size() % alignment) % alignment, '\0'); }

uint32_t rotl(uint32_t x, int c) { return (x << c) | (x >> (32 - c)); }

}  // namespace

std::array<uint8_t, 16> md5(const std::string& data) {
  static const int shift[64] = {7, 12, 17, 22, 7, 12, 17, 22, 7, 12, 17, 22, 7, 12, 17, 22,
                                5, 9,  14, 20, 5, 9,  14, 20, 5, 9,  14, 20, 5, 9,  14, 20,
                                4, 11, 16, 23, 4, 11, 16, 23, 4, 11, 16, 23, 4, 11, 16, 23,
                                6, 10, 15, 21, 6, 10, 15, 21, 6, 10, 15, 21, 6, 10, 15, 21};
  uint32_t k[64];
  for (int i = 0; i < 64; ++i) k[i] = static_cast<uint32_t>(std::floor(std::fabs(std::sin(i + 1.0)) * 4294967296.0));
  uint32_t h[4] = {0x67452301, 0xefcdab89, 0x98badcfe, 0x10325476};
  std::string msg = data;
  const uint64_t bits = static_cast<uint64_t>(data.size()) * 8;
  msg.push_back(static_cast<char>(0x80));
  while (msg.size() % 64 != 56) msg.push_back('\0');
  put64(msg, bits);
  for (size_t off = 0; off < msg.size(); off += 64) {
    uint32_t w[16];
    for (int i = 0; i < 16; ++i) {
      const auto* p = reinterpret_cast<const unsigned char*>(msg.data() + off + 4 * i);
      w[i] = uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
    }
    uint32_t a = h[0], b = h[1], c = h[2], d = h[3];
    for (int i = 0; i < 64; ++i) {
      uint32_t f;
      int g;
      if (i < 16) { f = (b & c) | (~b & d); g = i; }
      else if (i < 32) { f = (d & b) | (~d & c); g = (5 * i + 1) % 16; }
      else if (i < 48) { f = b ^ c ^ d; g = (3 * i + 5) % 16; }
      else { f = c ^ (b | ~d); g = (7 * i) % 16; }
      uint32_t next = d;
      d = c;
      c = b;
      b = b + rotl(a + f + k[i] + w[g], shift[i]);
      a = next;
    }
    h[0] += a; h[1] += b; h[2] += c; h[3] += d;
  }
  std::array<uint8_t, 16> out{};
  for (int i = 0; i < 16; ++i) out[i] = static_cast<uint8_t>((h[i / 4] >> (8 * (i % 4))) & 0xff);
  return out;
}

std::string write_pck(const std::vector<PackFile>& files) {
  std::string header;
  put32(header, kMagic);
  put32(header, kFormatVersion);
  put32(header, kPackEngineMajor);
  put32(header, kPackEngineMinor);
  put32(header, kPackEnginePatch);
  put32(header, kRelativeFileBase);
  const size_t fixed = header.size() + 8 + 8 + 16 * 4;
  const uint64_t file_base = (fixed + kAlignment - 1) / kAlignment * kAlignment;  // 0x70

  std::string body;
  std::vector<uint64_t> offsets;
  for (const auto& f : files) {
    offsets.push_back(body.size());
    body += f.data;
    pad_to(body, kAlignment);
  }
  std::string directory;
  put32(directory, static_cast<uint32_t>(files.size()));
  for (size_t i = 0; i < files.size(); ++i) {
    std::string path = files[i].path;
    pad_to(path, 4);
    put32(directory, static_cast<uint32_t>(path.size()));
    directory += path;
    put64(directory, offsets[i]);
    put64(directory, files[i].data.size());
    auto digest = md5(files[i].data);
    directory.append(reinterpret_cast<const char*>(digest.data()), digest.size());
    put32(directory, 0);
  }
  put64(header, file_base);
  put64(header, file_base + body.size());  // the directory follows the files
  header.append(16 * 4, '\0');
  header.append(file_base - header.size(), '\0');
  return header + body + directory;
}

}  // namespace toonc::godot_render
