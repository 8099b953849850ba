// The commands and options for build systems and CI (issue 15): --depfile, `outputs`,
// --folder-name, `check --against`, `validate`, --diagnostics-format sarif, usage errors,
// --progress, and running without the Vulkan loader.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "test_support.h"

namespace toonc {
namespace {

namespace fs = std::filesystem;
using test::run_cli;

class CiCommands : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("toonc_ci_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    fs::create_directories((dir_ / name).parent_path());
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return (dir_ / name).string();
  }
  std::string d(const std::string& relative) const { return (dir_ / relative).string(); }
  // A preset that samples its own hatch PNG (made by `toonc textures` from a generated one).
  std::string preset_with_texture() {
    EXPECT_EQ(run_cli("textures " + test::source_path("style_presets/comic_ink.json") + " -o " + d("tex")), 0);
    fs::create_directories(dir_ / "looks/ink");
    fs::copy_file(dir_ / "tex/comic_ink/textures/hatch_pattern.png", dir_ / "looks/ink/paper.png");
    return write("looks/inked.json",
                 R"({"name": "inked", "hatching": {"source": {"kind": "threshold_texture", "texture": "ink/paper.png"}}})");
  }
  static std::set<std::string> files_under(const fs::path& root) {
    std::set<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(root))
      if (e.is_regular_file()) out.insert(e.path().string());
    return out;
  }
  fs::path dir_;
};

TEST_F(CiCommands, DepfileNamesEveryOutputAndEveryInputInMakeSyntax) {
  std::string preset = preset_with_texture();
  std::string scene = test::source_path("examples/scenes/sunlit_outdoor.json");
  ASSERT_EQ(run_cli("build " + preset + " --scene " + scene + " -o " + d("out") + " --depfile " + d("look.d")), 0);
  std::string dep = test::read_text(d("look.d"));
  size_t colon = dep.find(": \\\n");  // the last target, then the inputs
  ASSERT_NE(colon, std::string::npos) << dep;
  std::string targets = dep.substr(0, colon), inputs = dep.substr(colon);
  for (const auto& f : files_under(dir_ / "out/inked")) EXPECT_NE(targets.find(f), std::string::npos) << f << "\n" << dep;
  EXPECT_NE(inputs.find(preset), std::string::npos) << dep;
  EXPECT_NE(inputs.find(d("looks/ink/paper.png")), std::string::npos) << dep;
  EXPECT_NE(inputs.find(scene), std::string::npos) << dep;
}

TEST_F(CiCommands, DepfileEscapesSpacesTheWayMakeAndNinjaRead) {
  std::string preset = write("my looks/flat.json", R"({"name": "flat"})");
  ASSERT_EQ(run_cli("build '" + preset + "' --target glsl -o " + d("out") + " --depfile " + d("flat.d")), 0);
  std::string dep = test::read_text(d("flat.d"));
  EXPECT_NE(dep.find("my\\ looks/flat.json"), std::string::npos) << dep;
}

TEST_F(CiCommands, OutputsListsExactlyTheFilesBuildWrites) {
  for (const char* preset : {"style_presets/study_hatch.json", "style_presets/study_edges.json"}) {
    std::string p = test::source_path(preset), out;
    fs::remove_all(dir_ / "o");
    ASSERT_EQ(run_cli("outputs " + p + " -o " + d("o"), &out), 0);
    EXPECT_FALSE(fs::exists(dir_ / "o")) << "outputs must not build";
    ASSERT_EQ(run_cli("build " + p + " -o " + d("o")), 0);
    std::set<std::string> listed;
    std::istringstream in(out);
    for (std::string line; std::getline(in, line);) listed.insert(line);
    std::set<std::string> written = files_under(dir_ / "o");
    // The output root's lock (docs/cli.md) belongs to no preset and stays: deleting a flock file
    // while another build waits on it would let two builds in at once.
    EXPECT_EQ(written.erase(d("o/.toonc.lock")), 1u);
    EXPECT_EQ(listed, written) << preset;
  }
}

TEST_F(CiCommands, OutputsUpdateRewritesTheListOnlyWhenItChanges) {
  std::string preset = write("p.json", R"({"name": "p"})");
  ASSERT_EQ(run_cli("outputs " + preset + " -o " + d("o") + " --update " + d("list")), 0);
  auto first = fs::last_write_time(d("list"));
  ASSERT_EQ(run_cli("outputs " + preset + " -o " + d("o") + " --update " + d("list")), 0);
  EXPECT_EQ(fs::last_write_time(d("list")), first);
  write("p.json", R"({"name": "p", "hatching": {}})");
  ASSERT_EQ(run_cli("outputs " + preset + " -o " + d("o") + " --update " + d("list")), 0);
  EXPECT_NE(test::read_text(d("list")).find("hatch"), std::string::npos);
}

TEST_F(CiCommands, FolderNameFileNamesTheFolderAfterThePresetFile) {
  std::string preset = write("hero-look.json", R"({"name": "not_the_folder"})");
  ASSERT_EQ(run_cli("build " + preset + " --target glsl --folder-name file -o " + d("o")), 0);
  EXPECT_TRUE(fs::exists(dir_ / "o/hero-look/glsl/toon.frag"));
  EXPECT_FALSE(fs::exists(dir_ / "o/not_the_folder"));
  std::string bad = write("..json", R"({"name": "x"})"), err;
  EXPECT_EQ(run_cli("build " + bad + " --folder-name file -o " + d("o"), nullptr, &err), 3);
  EXPECT_NE(err.find("cannot name an output folder"), std::string::npos) << err;
}

TEST_F(CiCommands, CheckAgainstNamesStaleHandEditedMissingAndExtraFiles) {
  std::string preset = write("look.json", R"({"name": "look", "rim": {"strength": 0.5}})");
  std::string committed = d("committed");
  ASSERT_EQ(run_cli("build " + preset + " -o " + committed), 0);
  std::string out, err;
  EXPECT_EQ(run_cli("check " + preset + " --against " + committed, &out, &err), 0) << err;

  // Hand-edited: the inputs (manifest) are unchanged, one emitted file is not.
  std::string frag = committed + "/look/glsl/toon.frag";
  std::string text = test::read_text(frag);
  size_t line3 = text.find('\n', text.find('\n') + 1) + 1;
  std::ofstream(frag, std::ios::binary) << text.substr(0, line3) + "// tweaked by hand\n" + text.substr(line3);
  fs::remove(committed + "/look/hlsl/toon.hlsl");
  write("committed/look/notes.txt", "mine");
  EXPECT_EQ(run_cli("check " + preset + " --against " + committed, &out, &err), 7);
  EXPECT_NE(err.find(frag + ":3:4: error: hand-edited"), std::string::npos) << err;  // after the shared `// `
  EXPECT_NE(err.find("committed `// tweaked by hand`"), std::string::npos) << err;
  EXPECT_NE(err.find(committed + "/look/hlsl/toon.hlsl: error: missing"), std::string::npos) << err;
  EXPECT_NE(err.find(committed + "/look/notes.txt: error: extra"), std::string::npos) << err;

  // Stale: the preset changed since the commit.
  ASSERT_EQ(run_cli("build " + preset + " -o " + committed), 0);
  write("look.json", R"({"name": "look", "rim": {"strength": 0.25}})");
  EXPECT_EQ(run_cli("check " + preset + " --against " + committed, &out, &err), 7);
  EXPECT_NE(err.find("/look/manifest.json:"), std::string::npos) << err;
  EXPECT_NE(err.find("error: stale"), std::string::npos) << err;
  EXPECT_EQ(err.find("hand-edited"), std::string::npos) << err;

  // A folder toonc built for a preset that is no longer given.
  ASSERT_EQ(run_cli("build " + preset + " -o " + committed), 0);
  fs::create_directories(committed + "/gone");
  write("committed/gone/manifest.json", "{}");
  EXPECT_EQ(run_cli("check " + preset + " --against " + committed, &out, &err), 7);
  EXPECT_NE(err.find(committed + "/gone: error: extra"), std::string::npos) << err;
}

TEST_F(CiCommands, ValidateChecksEditedFilesThroughTheSameValidators) {
  std::string preset = test::source_path("style_presets/anime_cel.json"), out, err;
  ASSERT_EQ(run_cli("build " + preset + " -o " + d("o")), 0);
  std::string root = d("o/anime_cel");
  EXPECT_EQ(run_cli("validate " + root + "/glsl/toon.frag " + root + "/glsl/toon.vert " + root + "/hlsl/toon.hlsl " +
                        root + "/godot/toon.gdshader",
                    &out, &err),
            0)
      << err;
  EXPECT_NE(out.find("ok " + root + "/hlsl/toon.hlsl"), std::string::npos) << out;

  // A broken line in each language is found at its own line.
  for (const char* file : {"glsl/toon.frag", "hlsl/toon.hlsl", "godot/toon.gdshader"}) {
    std::string path = root + "/" + file;
    std::string text = test::read_text(path);
    std::ofstream(path, std::ios::binary) << text + "\nthis is not shader code;\n";
    int broken_line = 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
    EXPECT_EQ(run_cli("validate " + path, &out, &err), 4) << file;
    EXPECT_NE(err.find(path + ":" + std::to_string(broken_line) + ":"), std::string::npos) << file << "\n" << err;
  }
  // Entry points given by hand: a name that is not in the file fails.
  std::string hlsl = write("mine.hlsl", "float4 shade(float4 p : SV_Position) : SV_Target0 { return p; }\n");
  EXPECT_EQ(run_cli("validate " + hlsl, &out, &err), 4);
  EXPECT_NE(err.find("no entry point found"), std::string::npos) << err;
  EXPECT_EQ(run_cli("validate " + hlsl + " --entry shade:pixel", &out, &err), 0) << err;
  EXPECT_EQ(run_cli("validate " + hlsl + " --entry shade:sideways", &out, &err), 2);
  std::string txt = write("notes.txt", "x");
  EXPECT_EQ(run_cli("validate " + txt, &out, &err), 2);
  // A shader given to `check` is pointed at `validate`, not read as JSON.
  EXPECT_EQ(run_cli("check " + root + "/glsl/toon.vert", &out, &err), 3);
  EXPECT_NE(err.find("this is a shader file, not a preset; check it with `toonc validate"), std::string::npos) << err;
}

// The real Godot 4.6 engine (scripts/install-godot-check.sh, which scripts/test.sh runs).
TEST_F(CiCommands, ValidateGodotRunsTheRealEngine) {
  std::string out, err;
  ASSERT_EQ(run_cli("build " + test::source_path("style_presets/flat_minimal.json") + " --target godot -o " + d("o")), 0);
  std::string good = d("o/flat_minimal/godot/toon.gdshader");
  fs::copy_file(good, d("edited.gdshader"));
  // Fine for toonc's lint (outside the stage functions' checks), wrong for Godot: a float set from a vec3.
  std::string text = test::read_text(good);
  size_t at = text.find("\tALBEDO = ");
  ASSERT_NE(at, std::string::npos) << text;
  int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  text.insert(at + 1, "float not_a_vec = vec3(1.0); ");
  std::ofstream(d("edited.gdshader"), std::ios::binary) << text;
  EXPECT_EQ(run_cli("validate --godot " + good + " " + d("edited.gdshader"), &out, &err), 4) << err;
  EXPECT_NE(out.find("ok " + good + " (and Godot 4.6)"), std::string::npos) << out << err;
  EXPECT_NE(err.find(d("edited.gdshader") + ":" + std::to_string(line) + ":"), std::string::npos) << err;
}

TEST_F(CiCommands, SarifReportsEachDiagnosticWithRuleAndRegion) {
  std::string bad = write("bad.json", "{\n  \"name\": \"bad\",\n  \"base_colour\": \"#ffffff\"\n}\n"), out;
  EXPECT_EQ(run_cli("--diagnostics-format sarif check " + bad, &out), 3);
  auto log = nlohmann::json::parse(out);
  EXPECT_EQ(log["version"], "2.1.0");
  const auto& run = log["runs"][0];
  EXPECT_EQ(run["tool"]["driver"]["name"], "toonc");
  EXPECT_EQ(run["invocations"][0]["exitCode"], 3);
  ASSERT_FALSE(run["results"].empty());
  const auto& result = run["results"][0];
  EXPECT_EQ(result["ruleId"], "preset");
  EXPECT_EQ(result["level"], "error");
  const auto& region = result["locations"][0]["physicalLocation"]["region"];
  EXPECT_EQ(region["startLine"], 3);
  EXPECT_EQ(region["startColumn"], 3);
  EXPECT_EQ(region["endColumn"], 3 + std::string("\"base_colour\"").size()) << region;
  EXPECT_EQ(run["tool"]["driver"]["rules"][int(result["ruleIndex"])]["id"], "preset");
}

TEST_F(CiCommands, JsonDiagnosticsCarryEndPositionAndRule) {
  std::string bad = write("bad.json", "{\n  \"name\": \"bad\",\n  \"rim\": {\"spread\": 7}\n}\n"), out;
  EXPECT_EQ(run_cli("--diagnostics-format json check " + bad, &out), 3);  // the same as --json
  auto report = nlohmann::json::parse(out);
  const auto& diag = report["presets"][0]["diagnostics"][0];
  EXPECT_EQ(diag["rule"], "preset");
  EXPECT_EQ(diag["end_line"], diag["line"]);
  EXPECT_GT(int(diag["end_col"]), int(diag["col"]));
}

TEST_F(CiCommands, UnknownOptionSaysSoWithASuggestion) {
  std::string preset = test::source_path("style_presets/study.json"), out, err;
  EXPECT_EQ(run_cli("check --tagret glsl " + preset, &out, &err), 2);
  EXPECT_NE(err.find("unknown option `--tagret` for `check`; did you mean `--target`?"), std::string::npos) << err;
  EXPECT_EQ(err.find("File does not exist"), std::string::npos) << err;
  // With --json the usage error is a JSON report too.
  EXPECT_EQ(run_cli("--json check --tagret glsl " + preset, &out, &err), 2);
  auto report = nlohmann::json::parse(out);
  EXPECT_FALSE(report["ok"].get<bool>());
  EXPECT_TRUE(report["usage_error"].get<bool>());
  EXPECT_NE(report["error"].get<std::string>().find("--target"), std::string::npos);
  EXPECT_EQ(run_cli("--json check " + d("missing.json"), &out, &err), 2);
  EXPECT_EQ(nlohmann::json::parse(out)["exit_code"], 2);
  EXPECT_EQ(run_cli("--diagnostics-format sarif check --tagret glsl " + preset, &out, &err), 2);
  auto log = nlohmann::json::parse(out);
  EXPECT_FALSE(log["runs"][0]["invocations"][0]["executionSuccessful"].get<bool>());
}

TEST_F(CiCommands, HelpListsEveryCommand) {
  std::string out;
  ASSERT_EQ(run_cli("--help", &out), 0);
  for (const char* command : {"build", "outputs", "watch", "check", "validate", "textures", "schema", "cost", "render",
                              "godot-check", "bench", "sheet"})
    EXPECT_NE(out.find("\n  " + std::string(command) + " "), std::string::npos) << command << "\n" << out;
}

TEST_F(CiCommands, ProgressOnRequestOrOnATerminalOnly) {
  std::string a = test::source_path("style_presets/study.json"), b = test::source_path("style_presets/flat_minimal.json");
  std::string out, err;
  ASSERT_EQ(run_cli("--progress check --target glsl " + a + " " + b, &out, &err), 0);
  EXPECT_NE(err.find("[1/2] " + a + "\n"), std::string::npos) << err;
  EXPECT_NE(err.find("[2/2] " + b + "\n"), std::string::npos) << err;
  ASSERT_EQ(run_cli("check --target glsl " + a + " " + b, &out, &err), 0);  // stderr is a file here
  EXPECT_EQ(err.find("[1/2]"), std::string::npos) << err;
}

// The binary does not link the Vulkan loader: it is opened at run time, by `render` only.
TEST_F(CiCommands, CompilingNeedsNoVulkanLoader) {
  std::string needed = d("needed.txt");
  ASSERT_EQ(std::system(("readelf -d " + std::string(TOONC_CLI_PATH) + " > " + needed).c_str()), 0);
  std::string dynamic = test::read_text(needed);
  EXPECT_NE(dynamic.find("(NEEDED)"), std::string::npos) << dynamic;
  EXPECT_EQ(dynamic.find("libvulkan"), std::string::npos) << dynamic;

  // Hide the loader for real (a private mount namespace with the library covered by /dev/null).
  std::string loader = fs::canonical("/usr/lib/x86_64-linux-gnu/libvulkan.so.1").string();
  std::string probe = "unshare -rm true 2>/dev/null";
  if (std::system(probe.c_str()) != 0) GTEST_SKIP() << "no user+mount namespaces here (unshare -rm); the NEEDED check above passed";
  std::string preset = test::source_path("style_presets/study.json");
  std::string hidden = "unshare -rm sh -c 'mount --bind /dev/null " + loader + " && " + TOONC_CLI_PATH + " ";
  auto in_hidden = [&](const std::string& args) {
    int status = std::system((hidden + args + " >" + d("h.out") + " 2>" + d("h.err") + "'").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  EXPECT_EQ(in_hidden("check " + preset), 0) << test::read_text(d("h.err"));
  EXPECT_EQ(in_hidden("build " + preset + " -o " + d("o")), 0) << test::read_text(d("h.err"));
  EXPECT_EQ(in_hidden("cost " + preset), 0) << test::read_text(d("h.err"));
  EXPECT_EQ(in_hidden("schema"), 0);
  EXPECT_EQ(in_hidden("validate " + d("o/study/glsl/toon.frag")), 0) << test::read_text(d("h.err"));
  EXPECT_EQ(in_hidden("render " + preset + " -o " + d("r.png")), 5);
  EXPECT_NE(test::read_text(d("h.err")).find("no Vulkan loader"), std::string::npos) << test::read_text(d("h.err"));
}

}  // namespace
}  // namespace toonc
