// hatching.passes "folded" in the real Godot 4.6 (`toonc godot-check`, the Compatibility renderer
// of the web export): the toon shader with the ink folded into light() compiles without errors or
// warnings, Godot sees the hatch uniforms in the toon material, and there is no hatch shader.
// The engine test needs the harness (scripts/install-godot-check.sh) and fails, not skips, without
// it; the screenshot-plan test needs no browser.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "godot_engine/godot_preset_check.h"
#include "image/image.h"
#include "pipeline/pipeline.h"
#include "test_support.h"

namespace toonc {
namespace {

namespace fs = std::filesystem;
namespace ge = toonc::godot_engine;
using nlohmann::json;

// The screenshot job of a folded toon shader sets `hatch_pattern` to the build's PNG (the bytes
// of textures/hatch_pattern.png), so Godot's image shows the ink; a procedural source sets none.
TEST(GodotEngineParser, FoldedScreenshotBindsTheHatchPattern) {
  fs::path work = fs::temp_directory_path() / ("toonc_godot_folded_" + std::to_string(::getpid()));
  fs::remove_all(work);
  BuildOptions o;
  o.targets = {Target::Godot};
  BuildResult textured = compile_preset_file(test::source_path("tests/golden/inputs/hatch_folded.json"), o);
  BuildResult procedural = compile_preset_file(test::source_path("examples/hatching/folded.json"), o);
  ASSERT_TRUE(textured.shaders_ok && procedural.shaders_ok) << textured.diagnostics.format();
  ge::PresetCheckOptions opt;
  opt.work_dir = work.string();
  opt.screenshot_dir = (work / "shots").string();
  ge::PlannedCheck planned;
  ASSERT_EQ(ge::plan_godot_check({&textured, &procedural}, opt, &planned), "");
  std::map<std::string, std::string> pattern;  // screenshot job -> its hatch_pattern parameter
  for (const auto& j : planned.jobs)
    if (!j.screenshot.empty())
      for (const auto& [k, v] : j.params)
        if (k == "hatch_pattern") pattern[j.display_path] = v;
  ASSERT_EQ(pattern.size(), 1u);
  const std::string& v = pattern["hatch_folded/godot/toon.gdshader"];
  ASSERT_EQ(v.substr(0, 1), "@");
  ImageRGBA8 img;
  std::string error;
  ASSERT_TRUE(read_png(v.substr(1), &img, &error)) << error;
  EXPECT_EQ(img.width, 64);  // the golden's texture_size
  std::string bytes;
  for (const auto& b : textured.binaries)
    if (b.path == "textures/hatch_pattern.png") bytes.assign(b.bytes.begin(), b.bytes.end());
  EXPECT_EQ(test::read_text(v.substr(1)), bytes);
  fs::remove_all(work);
}

TEST(GodotEngine, FoldedHatchCompilesInTheToonShader) {
  // Object-space procedural dots with specular and ambient (the example), and a screen-space
  // threshold texture in two bands with received shadows (the golden input): one boot.
  std::string args = "godot-check --json --timeout 200 " + test::source_path("examples/hatching/folded.json") + " " +
                     test::source_path("tests/golden/inputs/hatch_folded.json");
  std::string out, err;
  int code = test::run_cli(args, &out, &err);
  ASSERT_NE(code, 5) << "the Godot check is not installed: run `bash scripts/install-godot-check.sh`\n" << err << out;
  EXPECT_EQ(code, 0) << out.substr(0, 20000) << err;
  json report = json::parse(out, nullptr, false);
  ASSERT_FALSE(report.is_discarded()) << out << err;
  ASSERT_EQ(report["presets"].size(), 2u);
  for (const auto& p : report["presets"]) {
    bool toon = false;
    for (const auto& f : p["files"]) {
      EXPECT_TRUE(f["ok"].get<bool>()) << f.dump(2);
      EXPECT_TRUE(!f.contains("warnings") || f["warnings"].empty()) << f.dump(2);
      std::string path = f["path"];
      EXPECT_EQ(path.find("hatch.gdshader"), std::string::npos) << path;  // folded: no hatch next_pass
      if (f["pass"] != "toon") continue;
      toon = true;
      std::set<std::string> names;
      for (const auto& u : f["uniforms"]) names.insert(u["name"].get<std::string>());
      for (const char* n : {"hatch_color", "hatch_opacity", "hatch_light_shade_opacity", "hatch_scale"})
        EXPECT_TRUE(names.count(n)) << p["name"] << ": Godot does not see " << n;
    }
    EXPECT_TRUE(toon) << p["name"];
  }
}

}  // namespace
}  // namespace toonc
