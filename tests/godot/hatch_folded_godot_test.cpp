// hatching.passes "folded" in the real Godot 4.6 (`toonc godot-check`, the Compatibility renderer
// of the web export): the toon shader with the ink folded into light() compiles without errors or
// warnings, Godot sees the hatch uniforms in the toon material, and there is no hatch shader.
// Needs the harness (scripts/install-godot-check.sh); fails, not skips, without it.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "test_support.h"

namespace toonc {
namespace {

using nlohmann::json;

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
