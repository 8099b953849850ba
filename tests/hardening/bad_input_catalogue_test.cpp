// The bad-input catalogue: each case is one hostile or broken input, run through the real CLI
// (`toonc build ... -o OUT`, or `check`, `cost`, `--scene`, `--json`). Every case asserts the exit
// code, the positioned message (`file:line:col: error: ...`, the position computed from where the
// offending text sits in the input), that nothing was written, that stderr has no control
// character and no line a preset could have forged, and the bounds: at most 1 s of CPU and
// 200 MB of memory (scaled in sanitizer builds). Classes: JSON syntax, document bounds, values
// quoted as written, escaping of untrusted text, texture files (size, header, links, NUL),
// scene files, and --json reports.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "hardening/measured_run.h"
#include "image/image.h"
#include "test_support.h"

namespace toonc {
namespace {

namespace fs = std::filesystem;

struct Case {
  std::string name;
  std::string preset;        // the preset's text (p.json)
  std::string at;            // the text the error points at (its first occurrence); "" = no position
  std::string message;       // expected message (after `error: `), a prefix is enough
  int exit = 3;
  std::function<void(const fs::path&)> setup = nullptr;  // extra files beside the preset
  std::string command = "build";                         // build | check | cost | textures
  bool json = false;         // --json: the message is looked for in the report, stderr must be empty
  std::string scene;         // when set, written as s.json and passed as --scene; positions are in it
  size_t at_occurrence = 0;  // which occurrence of `at` (0 = first)
};

// 1-based line and column (in code points; a leading UTF-8 BOM is no column) of `needle`.
// "<END>" is the end of the text.
std::pair<int, int> position_of(const std::string& text, const std::string& needle, size_t occurrence) {
  size_t at = needle == "<END>" ? text.size() : text.find(needle);
  for (size_t i = 0; i < occurrence && at != std::string::npos && needle != "<END>"; ++i) at = text.find(needle, at + 1);
  EXPECT_NE(at, std::string::npos) << "the case's `at` text is not in its input: " << needle;
  int line = 1, col = 1;
  size_t start = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
  for (size_t i = start; i < at; ++i) {
    if (text[i] == '\n') line++, col = 1;
    else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) col++;
  }
  return {line, col};
}

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string png_bytes(int width, int height) {
  ImageRGBA8 image(width, height);
  for (auto& p : image.pixels) p = 200;
  std::vector<uint8_t> bytes;
  std::string error;
  EXPECT_TRUE(encode_png(image, &bytes, &error)) << error;
  return std::string(bytes.begin(), bytes.end());
}

// A PNG signature and an IHDR claiming `width` x `height`, then one tiny IDAT: about 70 bytes.
std::string png_header_claiming(uint32_t width, uint32_t height) {
  std::string good = png_bytes(8, 8);
  for (int i = 0; i < 4; ++i) {
    good[16 + i] = static_cast<char>((width >> (24 - 8 * i)) & 0xFF);
    good[20 + i] = static_cast<char>((height >> (24 - 8 * i)) & 0xFF);
  }
  return good;  // the IHDR CRC is now wrong too: either way, no pixel memory may be allocated
}

std::string hatch(const std::string& texture) {
  return R"({"name": "h", "hatching": {"source": {"kind": "threshold_texture", "texture": )" + texture + "}}}";
}

std::string repeat(const std::string& s, size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (size_t i = 0; i < n; ++i) out += s;
  return out;
}

// Many keys nobody defined, ~1.3 MB: each error's position must not rescan the file.
// (45 000 keys: 90 000 values, under the document's value bound.)
std::string many_unknown_keys() {
  std::string text = "{\"name\": \"u\"";
  for (int i = 0; i < 45000; ++i) text += ",\n \"k" + std::to_string(i) + "_unknown_padding\": 1";
  return text + "}";
}

std::vector<Case> catalogue() {
  std::vector<Case> c;
  // --- JSON syntax: the parser's reason, at its position, without nlohmann's internal ids.
  c.push_back({"literal_typo", R"({"name": "a", "rim": {"spread": tru}})", "tru}", "invalid JSON: invalid literal `tru` (while parsing value)"});
  c.push_back({"number_overflow", R"({"name": "a", "rim": {"spread": 1e400}})", "1e400", "invalid JSON: the number 1e400 is too large"});
  c.push_back({"nul_after_document", std::string("{\"name\": \"a\"}\0{\"x\": 1}", 22), std::string("\0", 1), "invalid JSON: a NUL byte"});
  c.push_back({"nul_inside_document", std::string("{\"name\": \0\"a\"}", 14), std::string("\0", 1), "invalid JSON: a NUL byte"});
  c.push_back({"bom_then_error", "\xEF\xBB\xBF{\"name\": \"a\", \"rim\": {\"spread\": 7}}", "7", "`spread` is 7, outside its range [0, 1]"});
  c.push_back({"bom_then_syntax_error", "\xEF\xBB\xBF{\"name\": \"a\",, }", ", }", "invalid JSON:"});
  c.push_back({"unclosed_object", "{\"name\": \"a\"", "<END>", "invalid JSON:"});
  c.push_back({"trailing_comma", R"({"name": "a",})", "}", "invalid JSON:"});
  c.push_back({"missing_colon", R"({"name" "a"})", "\"a\"", "invalid JSON:"});
  c.push_back({"garbage_after_document", R"({"name": "a"} x)", "x", "invalid JSON:"});
  c.push_back({"empty_file", "", "<END>", "invalid JSON:"});
  c.push_back({"whitespace_only", "   \n  ", "<END>", "invalid JSON:"});
  c.push_back({"invalid_utf8_in_string", "{\"name\": \"a\", \"description\": \"caf\xC3\x28\"}", "\x28\"}", "invalid JSON:"});
  c.push_back({"invalid_utf8_outside_string", "{\"name\": \"a\", \xFF: 1}", "\xFF", "invalid JSON:"});
  c.push_back({"lone_surrogate", R"({"name": "a", "description": "\ud800"})", "\"}", "invalid JSON:"});
  c.push_back({"control_char_in_string", "{\"name\": \"a\x01\"}", "\x01", "invalid JSON:"});
  c.push_back({"duplicate_key", R"({"name": "a", "name": "b"})", "\"name\": \"b\"", "key `name` is given twice in this object"});
  c.push_back({"top_level_array", R"([{"name": "a"}])", "[", "a preset must be a JSON object, got an array"});
  c.push_back({"top_level_string", R"("name")", "\"name\"", "a preset must be a JSON object, got a string"});
  // --- Document bounds: depth, value count, size; positioned, linear time, bounded memory.
  // The root is level 1: the 64th bracket inside it opens level 65.
  const std::string deep = "nesting deeper than 64 levels";
  c.push_back({.name = "nesting_65_levels", .preset = "{\"name\": \"a\", \"x\": " + repeat("[", 64) + repeat("]", 64) + "}",
               .at = "[]", .message = deep});
  c.push_back({.name = "nesting_64_levels_fine_then_error", .preset = "{\"name\": \"a\", \"x\": " + repeat("[", 63) + repeat("]", 63) + ", \"rim\": 0}",
               .at = "0}", .message = "`rim` must be an object"});
  c.push_back({.name = "nesting_20000_levels", .preset = "{\"x\": " + repeat("[", 20000) + repeat("]", 20000) + "}", .at = "[",
               .message = deep, .at_occurrence = 63});
  c.push_back({.name = "nesting_200000_unclosed", .preset = repeat("[", 200000), .at = "[", .message = deep, .at_occurrence = 64});
  c.push_back({.name = "nesting_objects_deep", .preset = repeat("{\"a\": ", 100000), .at = "{", .message = deep, .at_occurrence = 64});
  // Counted: the root, "name", "a", "x", the array, then its elements: element 99995 is value 100001.
  c.push_back({.name = "too_many_values", .preset = "{\"name\": \"a\", \"x\": [" + repeat("0,", 150000) + "0]}", .at = "0",
               .message = "the document holds more than 100000 values", .at_occurrence = 99995});
  c.push_back({"many_unknown_keys_1_3_mb", many_unknown_keys(), "\"k0_", "unknown field `k0_unknown_padding` in the preset"});
  c.push_back({"long_unknown_key_1_mb", "{\"name\": \"a\", \"" + repeat("k", 1 << 20) + "\": 1}", "\"kkk", "unknown field `kkk"});
  c.push_back({"ten_mb_whitespace_then_error", "{\"name\": \"a\"," + repeat(" ", 10 << 20) + "\"rim\": 5}", "5", "`rim` must be an object"});
  c.push_back({"ten_mb_string", "{\"name\": \"a\", \"description\": \"" + repeat("d", 10 << 20) + "\", \"rim\": 1}", "1}", "`rim` must be an object"});
  c.push_back({"file_over_16_mib", "{\"name\": \"a\"}" + repeat(" ", 17 << 20), "", "the preset file is 17825805 bytes; toonc reads at most 16 MiB"});
  c.push_back({"million_curve_points",
               "{\"name\": \"a\", \"diffuse\": {\"mode\": \"curve\", \"curve\": {\"points\": [" + repeat("[0.5, 0.5],", 30000) + "[1, 1]]}}}",
               "[[", "`points` must be an array of 2 to 256 [x, y] pairs, got 30001"});
  c.push_back({"bands_too_many", R"({"name": "a", "diffuse": {"mode": "bands", "bands": [)" + repeat(R"({"threshold": 0.5, "color": "#000000"},)", 9) + R"({"threshold": 0.9, "color": "#000000"}]}})",
               "[{", "`bands` mode needs `bands`: an array of 1 to 8"});
  // --- Values quoted as written.
  c.push_back({"lut_size_2_pow_64_minus_1", R"({"name": "a", "diffuse": {"mode": "curve", "curve": {"points": [[0, 0], [1, 1]], "lut_size": 18446744073709551615}}})",
               "18446744073709551615", "`lut_size` is 18446744073709551615, outside its range [2, 4096]"});
  c.push_back({"lut_size_2_pow_63", R"({"name": "a", "diffuse": {"mode": "curve", "curve": {"points": [[0, 0], [1, 1]], "lut_size": 9223372036854775808}}})",
               "9223372036854775808", "`lut_size` is 9223372036854775808, outside its range"});
  c.push_back({"lut_size_negative_huge", R"({"name": "a", "diffuse": {"mode": "curve", "curve": {"points": [[0, 0], [1, 1]], "lut_size": -9223372036854775808}}})",
               "-9223372036854775808", "`lut_size` is -9223372036854775808, outside its range"});
  c.push_back({"lut_size_float", R"({"name": "a", "diffuse": {"mode": "curve", "curve": {"points": [[0, 0], [1, 1]], "lut_size": 64.5}}})",
               "64.5", "`lut_size` must be an integer, got a number"});
  c.push_back({"width_just_over", R"({"name": "a", "outline": {"unit": "pixels", "width": 64.0000001}})", "64.0000001",
               "`width` is 64.0000001, outside its range [0, 64]"});
  c.push_back({"threshold_exponent", R"({"name": "a", "rim": {"threshold": 1.5e0}})", "1.5e0", "`threshold` is 1.5e0, outside its range [0, 1]"});
  c.push_back({"gloss_huge", R"({"name": "a", "specular": {"gloss": 1e308}})", "1e308", "`gloss` is 1e308, outside its range [0, 1000]"});
  c.push_back({"negative_zero_ok_but_neg_small", R"({"name": "a", "rim": {"spread": -0.0000001}})", "-0.0000001", "`spread` is -0.0000001, outside"});
  c.push_back({"empty_name", R"({"name": ""})", "\"\"", "`name` must be an identifier"});
  c.push_back({"schema_not_string", R"({"$schema": 5, "name": "a"})", "5", "`$schema` must be a string, got a number"});
  // --- Untrusted text is escaped: no forged lines, no terminal escapes, no raw NUL.
  c.push_back({"name_forges_error_line", R"({"name": "a\n/etc/x.json:1:1: error: forged"})", "\"a\\n", "`name` must be an identifier"});
  c.push_back({"name_with_escape_sequence", R"({"name": "\u001b[2J\u001b[31mred"})", "\"\\u001b", "`name` must be an identifier"});
  c.push_back({"name_with_nul", R"({"name": "ab\u0000cd"})", "\"ab", "`name` must be an identifier"});
  c.push_back({"name_with_c1_csi", R"({"name": "\u009b31m"})", "\"\\u009b", "`name` must be an identifier"});
  c.push_back({"name_with_bidi_and_del", R"({"name": "a\u007fb"})", "\"a\\u007f", "`name` must be an identifier"});
  c.push_back({"enum_value_forges_line", R"({"name": "a", "diffuse": {"mode": "step\r\nx.json:9:9: error: forged"}})", "\"step", "`mode` is `step\\r\\nx.json:9:9"});
  c.push_back({"unknown_key_with_escape", R"({"name": "a", "\u001b]0;pwned\u0007": 1})", "\"\\u001b]0", "unknown field `\\x1b]0;pwned\\x07` in the preset"});
  c.push_back({"color_with_newline", R"({"name": "a", "base_color": "#ff\n0000"})", "\"#ff", "`base_color` must be a color as \"#rrggbb\" or [r, g, b], got \"#ff\\n0000\""});
  // --- Texture files: read once, checked on the descriptor, size from the header.
  c.push_back({"texture_nul_in_path", hatch(R"("notpng\u0000.png")"), "\"notpng", "texture \"notpng\\0.png\" has a NUL character in its path",
               3, [](const fs::path& d) { write_bytes(d / "notpng", "secret"); }});
  c.push_back({"texture_header_30000", hatch(R"("big.png")"), "\"big.png\"", "texture \"big.png\" is 30000x30000; a hatch texture needs sides from 8 to 4096",
               3, [](const fs::path& d) { write_bytes(d / "big.png", png_header_claiming(30000, 30000)); }});
  c.push_back({"texture_header_1e6", hatch(R"("big.png")"), "\"big.png\"", "texture \"big.png\" is 1000000x1000000",
               3, [](const fs::path& d) { write_bytes(d / "big.png", png_header_claiming(1000000, 1000000)); }});
  c.push_back({"texture_header_2_pow_31", hatch(R"("big.png")"), "\"big.png\"", "texture \"big.png\" does not decode as PNG: the png header gives an invalid size",
               3, [](const fs::path& d) { write_bytes(d / "big.png", png_header_claiming(0x80000000u, 8)); }});
  c.push_back({"texture_sparse_1_gib", hatch(R"("sparse.png")"), "\"sparse.png\"", "texture \"sparse.png\" is 1073741824 bytes; toonc reads at most 64 MiB",
               3, [](const fs::path& d) {
                 write_bytes(d / "sparse.png", png_bytes(8, 8));
                 fs::resize_file(d / "sparse.png", 1ull << 30);
               }});
  c.push_back({"texture_truncated", hatch(R"("cut.png")"), "\"cut.png\"", "texture \"cut.png\" does not decode as PNG",
               3, [](const fs::path& d) { write_bytes(d / "cut.png", png_bytes(16, 16).substr(0, 40)); }});
  c.push_back({"texture_not_png", hatch(R"("text.png")"), "\"text.png\"", "texture \"text.png\" does not decode as PNG: not a png file",
               3, [](const fs::path& d) { write_bytes(d / "text.png", "hello"); }});
  c.push_back({"texture_too_small", hatch(R"("tiny.png")"), "\"tiny.png\"", "texture \"tiny.png\" is 4x4",
               3, [](const fs::path& d) { write_bytes(d / "tiny.png", png_bytes(4, 4)); }});
  c.push_back({"texture_is_symlink_to_passwd", hatch(R"("link.png")"), "\"link.png\"", "texture \"link.png\" is a symbolic link",
               3, [](const fs::path& d) { fs::create_symlink("/etc/passwd", d / "link.png"); }});
  c.push_back({"texture_folder_symlink_outside", hatch(R"("ink/out.png")"), "\"ink/out.png\"", "texture \"ink/out.png\" leads outside the preset's folder",
               3, [](const fs::path& d) {
                 fs::create_directories(d.parent_path() / (d.filename().string() + "_outside"));
                 write_bytes(d.parent_path() / (d.filename().string() + "_outside") / "out.png", png_bytes(8, 8));
                 fs::create_directory_symlink(d.parent_path() / (d.filename().string() + "_outside"), d / "ink");
               }});
  c.push_back({"texture_is_fifo", hatch(R"("pipe.png")"), "\"pipe.png\"", "texture \"pipe.png\" is not a regular file",
               3, [](const fs::path& d) { ::mkfifo((d / "pipe.png").c_str(), 0644); }});
  c.push_back({"texture_is_folder", hatch(R"("dir.png")"), "\"dir.png\"", "texture \"dir.png\" is a folder",
               3, [](const fs::path& d) { fs::create_directory(d / "dir.png"); }});
  c.push_back({"texture_dev_zero", hatch(R"("/dev/zero.png")"), "\"/dev/zero.png\"", "texture path \"/dev/zero.png\" leaves the preset's folder"});
  c.push_back({"texture_parent", hatch(R"("../p.png")"), "\"../p.png\"", "texture path \"../p.png\" leaves the preset's folder"});
  c.push_back({"texture_missing", hatch(R"("none.png")"), "\"none.png\"", "texture \"none.png\" does not exist"});
  c.push_back({"texture_empty_path", hatch(R"("")"), "\"\"", "`texture` is empty"});
  c.push_back({"texture_newline_in_path", hatch(R"("a\nb.png")"), "\"a\\nb", "texture \"a\\nb.png\" does not exist"});
  c.push_back({"texture_not_string", hatch("42"), "42", "`texture` must be a string, got a number"});
  // --- Scene files take the same reader and the same bounds.
  c.push_back({.name = "scene_deep", .preset = R"({"name": "a"})", .at = "[", .message = deep, .scene = "{\"lights\": " + repeat("[", 5000),
               .at_occurrence = 63});
  c.push_back({"scene_nul", R"({"name": "a"})", std::string("\0", 1), "invalid JSON: a NUL byte", 3, nullptr, "build", false, std::string("{}\0junk", 7)});
  c.push_back({"scene_value_as_written", R"({"name": "a"})", "4.0000001", "`directional` must be an integer", 3, nullptr, "build", false,
               R"({"lights": {"directional": 4.0000001}})"});
  c.push_back({"scene_big_integer", R"({"name": "a"})", "18446744073709551615", "`point` is 18446744073709551615, outside its range [0, 4]", 3, nullptr,
               "check", false, R"({"lights": {"point": 18446744073709551615}})"});
  c.push_back({"scene_escape", R"({"name": "a"})", "\"\\u001b", "`platform` is `\\x1b[31m`", 3, nullptr, "build", false, R"({"platform": "\u001b[31m"})"});
  // --- --json: always a JSON report on stdout, nothing on stderr.
  c.push_back({"json_invalid_utf8", "{\"name\": \"a\", \xC3\x28: 1}", "\xC3", "invalid JSON:", 3, nullptr, "build", true});
  c.push_back({"json_escape_in_message", R"({"name": "\u001b[31m"})", "\"\\u001b", "`name` must be an identifier", 3, nullptr, "check", true});
  c.push_back({"json_cost_bad_preset", R"({"name": "a", "rim": {"spread": 7}})", "7", "`spread` is 7, outside its range [0, 1]", 3, nullptr, "cost", true});
  c.push_back({"json_cost_bad_scene", R"({"name": "a"})", "5", "`lights` must be an object", 3, nullptr, "cost", true, R"({"lights": 5})"});
  c.push_back({.name = "json_build_bad_scene", .preset = R"({"name": "a"})", .at = "[", .message = deep, .json = true,
               .scene = repeat("[", 100), .at_occurrence = 64});
  c.push_back({.name = "json_deep_preset", .preset = repeat("[", 100000), .at = "[", .message = deep, .command = "check", .json = true,
               .at_occurrence = 64});
  c.push_back({"json_huge_number", R"({"name": "a", "rim": {"spread": -1e999}})", "-1e999", "invalid JSON: the number -1e999 is too large", 3, nullptr, "build", true});
  c.push_back({"textures_bad_texture", hatch(R"("big.png")"), "\"big.png\"", "texture \"big.png\" is 30000x30000", 3,
               [](const fs::path& d) { write_bytes(d / "big.png", png_header_claiming(30000, 30000)); }, "textures"});
  return c;
}

class BadInput : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("toonc_bad_input_" + std::to_string(::getpid()) + "_" + GetParam().name);
    fs::remove_all(root_);
    fs::create_directories(root_ / "in");
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }
  fs::path root_;
};

TEST_P(BadInput, IsRefusedWithAPositionedErrorWithinBoundsAndWritesNothing) {
  const Case& c = GetParam();
  fs::path dir = root_ / "in", out = root_ / "out";
  std::string preset = (dir / "p.json").string(), scene = (dir / "s.json").string();
  write_bytes(preset, c.preset);
  if (c.setup) c.setup(dir);
  std::vector<std::string> args;
  if (c.json) args.push_back("--json");
  args.push_back(c.command);
  args.push_back(preset);
  if (c.command == "build" || c.command == "textures") args.insert(args.end(), {"-o", out.string()});
  if (!c.scene.empty()) {
    write_bytes(scene, c.scene);
    args.insert(args.end(), {"--scene", scene});
  }
  test::MeasuredRun r = test::run_measured(args);

  EXPECT_EQ(r.signal, 0) << "killed by signal " << r.signal << "\n" << r.err;
  EXPECT_EQ(r.exit_code, c.exit) << r.err << r.out;
  const std::string& file = c.scene.empty() ? preset : scene;
  const std::string& text = c.scene.empty() ? c.preset : c.scene;
  std::string where = file;
  if (!c.at.empty()) {
    auto [line, col] = position_of(text, c.at, c.at_occurrence);
    where += ":" + std::to_string(line) + ":" + std::to_string(col);
  }
  if (c.json) {
    EXPECT_EQ(r.err, "") << "--json prints nothing on stderr";
    nlohmann::json report;
    ASSERT_NO_THROW(report = nlohmann::json::parse(r.out)) << r.out;
    EXPECT_FALSE(report["ok"].get<bool>());
    EXPECT_EQ(report["exit_code"], c.exit);
    bool found = false;
    std::vector<nlohmann::json> lists;
    if (report.contains("diagnostics")) lists.push_back(report["diagnostics"]);
    if (report.contains("presets"))
      for (const auto& p : report["presets"]) lists.push_back(p["diagnostics"]);
    for (const auto& list : lists)
      for (const auto& d : list) {
        std::string line = d["file"].get<std::string>();
        if (d["line"].get<int>() > 0) line += ":" + std::to_string(d["line"].get<int>()) + ":" + std::to_string(d["col"].get<int>());
        found = found || (line == where && d["message"].get<std::string>().rfind(c.message, 0) == 0);
      }
    EXPECT_TRUE(found) << "expected " << where << ": error: " << c.message << "\n" << r.out;
  } else {
    std::string expected = where + ": error: " + c.message;
    EXPECT_NE(r.err.find(expected), std::string::npos) << "expected " << expected << "\ngot:\n" << r.err.substr(0, 2000);
  }
  // Nothing a preset says reaches a terminal raw: no control character but the line ends, and
  // every line is toonc's own (a message for one of the case's files, or toonc's summary).
  for (unsigned char ch : r.err) EXPECT_TRUE(ch == '\n' || ch >= 0x20) << "control character " << int(ch) << " on stderr";
  size_t start = 0;
  int lines = 0;
  while (start < r.err.size() && lines++ < 50) {
    std::string line = r.err.substr(start, r.err.find('\n', start) - start);
    start += line.size() + 1;
    bool ours = line.rfind(preset, 0) == 0 || line.rfind(scene, 0) == 0 || line.rfind("toonc: ", 0) == 0;
    EXPECT_TRUE(ours) << "a line toonc did not write: " << line.substr(0, 200);
  }
  EXPECT_FALSE(fs::exists(out)) << "a refused build must write nothing";
  double slow = test::sanitizer_slowdown();
  EXPECT_LE(r.cpu_seconds, 1.0 * slow) << "CPU seconds";
  EXPECT_LE(r.peak_mb, 200.0 * slow) << "peak MB";
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInput, ::testing::ValuesIn(catalogue()),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

TEST(BadInputCatalogue, HasAtLeastSixtyCases) { EXPECT_GE(catalogue().size(), 60u); }

// A file name is bytes, not UTF-8: a preset whose name is not valid UTF-8 builds like any other,
// and --json still gives a report (the name escaped as \xNN).
TEST(BadInputCatalogue, AFileNameThatIsNotUtf8BuildsAndReports) {
  fs::path dir = fs::temp_directory_path() / ("toonc_latin1_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string preset = (dir / "caf\xE9\x1b.json").string();
  write_bytes(preset, R"({"name": "latin"})");
  test::MeasuredRun built = test::run_measured({"build", preset, "-o", (dir / "out").string()});
  EXPECT_EQ(built.exit_code, 0) << built.err;
  EXPECT_TRUE(fs::exists(dir / "out/latin/manifest.json"));
  auto manifest = nlohmann::json::parse(test::read_text((dir / "out/latin/manifest.json").string()));
  EXPECT_EQ(manifest["preset"]["source"], "caf\\xe9\\x1b.json") << manifest["preset"].dump();
  test::MeasuredRun json = test::run_measured({"--json", "check", preset});
  EXPECT_EQ(json.exit_code, 0) << json.err;
  EXPECT_EQ(json.err, "");
  nlohmann::json report;
  ASSERT_NO_THROW(report = nlohmann::json::parse(json.out)) << json.out;
  EXPECT_EQ(report["presets"][0]["preset"], (dir / "caf\\xe9\\x1b.json").string());
  write_bytes(preset, R"({"name": 5})");
  test::MeasuredRun bad = test::run_measured({"check", preset});
  EXPECT_EQ(bad.exit_code, 3);
  EXPECT_NE(bad.err.find((dir / "caf\\xe9\\x1b.json").string() + ":1:10: error: `name` must be a string"), std::string::npos) << bad.err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace toonc
