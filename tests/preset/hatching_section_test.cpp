// The preset's `hatching` section: values, positioned errors, and texture paths (resolved against
// the preset's folder, refused outside it unless allowed, checked before anything is written).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "image/image.h"
#include "pipeline/pipeline.h"
#include "preset/preset_reader.h"
#include "test_support.h"

namespace toonc {
namespace {

namespace fs = std::filesystem;

std::optional<StyleModel> read(const std::string& text, Diagnostics& d, const std::string& path = "look.json",
                               PresetReadOptions options = {}) {
  return read_preset_text(text, path, d, options);
}

TEST(HatchingSection, ReadsEveryField) {
  Diagnostics d;
  auto s = read(R"({"name": "h", "hatching": {"space": "object", "scale": 0.5, "rotation_degrees": -30,
      "source": {"kind": "procedural", "pattern": "dots"}, "tone": "continuous", "tone_start": 0.4,
      "shadow_color": "#102030", "opacity": 0.8, "light_shade_opacity": 0.2, "max_density": 0.7,
      "edge_softness": 0.1}})", d);
  ASSERT_TRUE(s) << d.format();
  const HatchStyle& h = s->hatching;
  EXPECT_TRUE(h.enabled);
  EXPECT_EQ(h.space, HatchSpace::Object);
  EXPECT_EQ(h.source.kind, HatchSourceKind::Procedural);
  EXPECT_EQ(h.source.pattern, HatchPattern::Dots);
  EXPECT_EQ(h.tone, HatchTone::Continuous);
  EXPECT_DOUBLE_EQ(h.tone_start, 0.4);
  EXPECT_DOUBLE_EQ(h.rotation_degrees, -30);
  EXPECT_NEAR(h.shadow_color[2], 0x30 / 255.0, 1e-12);
  EXPECT_EQ(h.passes, HatchPasses::Layered);  // the default
  Diagnostics f;
  auto folded = read(R"({"name": "h", "hatching": {"passes": "folded"}})", f);
  ASSERT_TRUE(folded) << f.format();
  EXPECT_EQ(folded->hatching.passes, HatchPasses::Folded);
  Diagnostics off;
  auto absent = read(R"({"name": "h"})", off);
  ASSERT_TRUE(absent);
  EXPECT_FALSE(absent->hatching.enabled);
}

TEST(HatchingSection, ErrorsArePositioned) {
  Diagnostics d;
  auto s = read("{\"name\": \"h\",\n \"hatching\": {\"scale\": -1, \"tone\": \"banded\", \"tone_start\": 0.3,\n"
                "  \"source\": {\"kind\": \"procedural\", \"texture\": \"x.png\", \"patern\": \"lines\"},\n"
                "  \"passes\": \"one_pass\"}}", d);
  EXPECT_FALSE(s);
  std::string all = d.format();
  EXPECT_NE(all.find("look.json:2:24: error: `scale` is -1, outside its range [0, 100]"), std::string::npos) << all;
  EXPECT_NE(all.find("look.json:2:46: error: `tone_start` applies only when `tone` is \"continuous\""), std::string::npos) << all;
  EXPECT_NE(all.find("look.json:3:36: error: `texture` is used only by the texture kinds"), std::string::npos) << all;
  EXPECT_NE(all.find("unknown field `patern` in `hatching/source`; did you mean `pattern`?"), std::string::npos) << all;
  EXPECT_NE(all.find("look.json:4:13: error: `passes` is `one_pass`; expected one of `layered`, `folded`"),
            std::string::npos) << all;
  Diagnostics p2;
  EXPECT_FALSE(read(R"({"name": "h", "hatching": {"source": {"texture_size": 100}}})", p2));
  EXPECT_NE(p2.format().find("must be a power of two"), std::string::npos);
}

class HatchTexturePath : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("toonc-hatch-path-" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "looks" / "ink");
    ImageRGBA8 img(64, 64);
    for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = uint8_t(i * 7);
    ASSERT_TRUE(write_png((root_ / "looks" / "ink" / "mine.png").string(), img, nullptr));
    ASSERT_TRUE(write_png((root_ / "outside.png").string(), img, nullptr));
    ImageRGBA8 tiny(4, 4);
    ASSERT_TRUE(write_png((root_ / "looks" / "tiny.png").string(), tiny, nullptr));
    std::ofstream((root_ / "looks" / "broken.png").string()) << "not a png";
  }
  void TearDown() override { fs::remove_all(root_); }

  std::string preset(const std::string& texture) {
    return R"({"name": "h", "hatching": {"source": {"kind": "threshold_texture", "texture": ")" + texture + "\"}}}";
  }
  std::string preset_path() const { return (root_ / "looks" / "look.json").string(); }
  fs::path root_;
};

TEST_F(HatchTexturePath, ResolvesAgainstThePresetFolderAndShipsTheBytes) {
  BuildResult r = compile_preset_text(preset("ink/mine.png"), preset_path(), BuildOptions{});
  ASSERT_TRUE(r.preset_ok && r.shaders_ok) << r.diagnostics.format();
  EXPECT_FALSE(r.style.hatching.source.generated);
  std::string original;
  std::ifstream in((root_ / "looks" / "ink" / "mine.png").string(), std::ios::binary);
  original.assign(std::istreambuf_iterator<char>(in), {});
  bool shipped = false;
  for (const auto& b : r.binaries)
    if (b.path == "textures/hatch_pattern.png") shipped = std::string(b.bytes.begin(), b.bytes.end()) == original;
  EXPECT_TRUE(shipped);
}

TEST_F(HatchTexturePath, RefusesPathsLeavingThePresetFolderUnlessAllowed) {
  for (std::string path : {std::string("../outside.png"), std::string("ink/../../outside.png"),
                           (root_ / "outside.png").string()}) {
    Diagnostics d;
    EXPECT_FALSE(read(preset(path), d, preset_path())) << path;
    EXPECT_NE(d.format().find("look.json:1:79: error: texture path \"" + path + "\" leaves the preset's folder"),
              std::string::npos)
        << d.format();
    Diagnostics allowed;
    PresetReadOptions o;
    o.allow_outside_paths = true;
    EXPECT_TRUE(read(preset(path), allowed, preset_path(), o)) << allowed.format();
  }
}

TEST_F(HatchTexturePath, ChecksTheFileBeforeUsingIt) {
  struct Case {
    const char* path;
    const char* message;
  } cases[] = {{"missing.png", "does not exist"}, {"broken.png", "does not decode as PNG"},
               {"tiny.png", "is 4x4; a hatch texture needs sides from 8 to 4096"}, {"look.txt", "is not a .png file"}};
  for (const auto& c : cases) {
    Diagnostics d;
    EXPECT_FALSE(read(preset(c.path), d, preset_path())) << c.path;
    EXPECT_NE(d.format().find(c.message), std::string::npos) << d.format();
  }
  // The CLI: exit 3, nothing written.
  std::ofstream((root_ / "looks" / "look.json").string()) << preset("missing.png");
  fs::path out = root_ / "out";
  EXPECT_EQ(test::run_cli("build " + preset_path() + " -o " + out.string()), 3);
  EXPECT_FALSE(fs::exists(out / "h"));
}

TEST_F(HatchTexturePath, CliBuildAndTexturesHonourTheFlag) {
  std::ofstream((root_ / "looks" / "look.json").string()) << preset("../outside.png");
  fs::path out = root_ / "out";
  std::string err;
  EXPECT_EQ(test::run_cli("build " + preset_path() + " -o " + out.string(), nullptr, &err), 3);
  EXPECT_NE(err.find("leaves the preset's folder"), std::string::npos) << err;
  EXPECT_EQ(test::run_cli("textures " + preset_path() + " -o " + out.string()), 3);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(test::run_cli("build --allow-outside-paths " + preset_path() + " -o " + out.string()), 0);
  EXPECT_TRUE(fs::exists(out / "h" / "textures" / "hatch_pattern.png"));
  EXPECT_TRUE(fs::exists(out / "h" / "godot" / "hatch.gdshader"));
  fs::path tex = root_ / "tex";
  EXPECT_EQ(test::run_cli("textures --allow-outside-paths " + preset_path() + " -o " + tex.string()), 0);
  EXPECT_TRUE(fs::exists(tex / "h" / "textures" / "hatch_pattern.png"));
  EXPECT_EQ(fs::file_size(tex / "h" / "textures" / "hatch_pattern.png"), fs::file_size(root_ / "outside.png"));
}

}  // namespace
}  // namespace toonc
