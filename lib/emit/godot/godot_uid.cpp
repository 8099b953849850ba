#include "emit/godot/godot_uid.h"

#include <filesystem>
#include <map>
#include <sstream>

namespace toonc {
namespace {

// Godot's digit set: its constants are off by one (GH-83843), so 'z' and '9' never appear.
constexpr char kDigits[] = "abcdefghijklmnopqrstuvwxy012345678";
constexpr int64_t kBase = sizeof(kDigits) - 1;  // 34

uint64_t fnv1a64(const std::string& s) {
  uint64_t h = 0xCBF29CE484222325ull;
  for (unsigned char c : s) h = (h ^ c) * 0x100000001B3ull;
  return h;
}

// The folder-relative path an ext_resource's `path="..."` names from `from` (a file's path in
// the preset folder): `toon.gdshader` beside it, `../textures/x.png` one up.
std::string resolve(const std::string& from, const std::string& target) {
  return (std::filesystem::path(from).parent_path() / target).lexically_normal().generic_string();
}

// Inserts ` uid="..."` into a `[gd_resource ...]` / `[gd_scene ...]` header, or between the
// type and the path of an `[ext_resource type=".." path=".."]` line.
std::string with_uids(const EmittedFile& f, const std::string& preset_name, const std::map<std::string, int64_t>& ids) {
  std::istringstream in(f.text);
  std::string out, line;
  while (std::getline(in, line)) {
    if ((line.rfind("[gd_resource ", 0) == 0 || line.rfind("[gd_scene ", 0) == 0) && line.back() == ']' &&
        line.find(" uid=") == std::string::npos) {
      line.insert(line.size() - 1, " uid=\"" + godot_uid_text(godot_uid_for(preset_name, f.path)) + "\"");
    } else if (line.rfind("[ext_resource ", 0) == 0 && line.find(" uid=") == std::string::npos) {
      size_t p = line.find(" path=\"");
      size_t end = p == std::string::npos ? p : line.find('"', p + 7);
      if (end != std::string::npos) {
        auto it = ids.find(resolve(f.path, line.substr(p + 7, end - p - 7)));
        if (it != ids.end()) line.insert(p, " uid=\"" + godot_uid_text(it->second) + "\"");
      }
    }
    out += line + "\n";
  }
  if (!f.text.empty() && f.text.back() != '\n') out.pop_back();
  return out;
}

}  // namespace

std::string godot_uid_text(int64_t id) {
  std::string digits;
  do {
    digits.insert(digits.begin(), kDigits[id % kBase]);
    id /= kBase;
  } while (id > 0);
  return "uid://" + digits;
}

int64_t godot_uid_for(const std::string& preset_name, const std::string& path) {
  int64_t id = int64_t(fnv1a64("toonc:" + preset_name + "/" + path) & 0x7FFFFFFFFFFFFFFFull);
  return id == 0 ? 1 : id;
}

void add_godot_uids(const std::string& preset_name, std::vector<EmittedFile>& files) {
  std::map<std::string, int64_t> ids;  // every Godot file that has a uid, by folder path
  for (const auto& f : files)
    if (f.language == Target::Godot) ids[f.path] = godot_uid_for(preset_name, f.path);
  std::vector<EmittedFile> sidecars;
  for (auto& f : files) {
    if (f.language != Target::Godot) continue;
    if (f.kind == "material" || f.kind == "scene") f.text = with_uids(f, preset_name, ids);
    if (!f.is_godot_shader()) continue;
    EmittedFile uid;
    uid.language = Target::Godot;
    uid.pass = f.pass;
    uid.kind = "uid";
    uid.path = f.path + ".uid";
    uid.text = godot_uid_text(ids[f.path]) + "\n";
    sidecars.push_back(std::move(uid));
  }
  for (auto& s : sidecars) files.push_back(std::move(s));
}

std::vector<std::string> check_godot_uid_file(const EmittedFile& sidecar, const std::string& display) {
  const std::string& t = sidecar.text;
  bool ok = t.rfind("uid://", 0) == 0 && t.size() > 7 && t.back() == '\n';
  for (size_t i = 6; ok && i + 1 < t.size(); ++i) ok = std::string(kDigits).find(t[i]) != std::string::npos;
  if (ok) return {};
  return {display + ":1:1: error: not a Godot resource uid (one line `uid://` and base-34 digits)"};
}

}  // namespace toonc
