// The preset's `maps` section: values, sampler state, positioned errors for bad maps and
// channels, and the checked bytes shipped to textures/ (docs/preset.md#maps).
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

class MapsSection : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("toonc-maps-" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "tex");
    ImageRGBA8 img(16, 8);
    for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = uint8_t(i * 13);
    ASSERT_TRUE(write_png((root_ / "tex" / "albedo.png").string(), img, nullptr));
    std::ofstream((root_ / "tex" / "broken.png").string()) << "not a png";
    fs::copy_file(test::source_path("tests/golden/inputs/textures/gray_alpha.png"), root_ / "tex" / "gray_alpha.png");
  }
  void TearDown() override { fs::remove_all(root_); }

  std::string preset_path() const { return (root_ / "look.json").string(); }
  std::optional<StyleModel> read(const std::string& text, Diagnostics& d) {
    return read_preset_text(text, preset_path(), d, {});
  }
  // A preset whose `maps` member is `maps` (on one line, so columns are predictable).
  static std::string with_maps(const std::string& maps) {
    return R"({"name": "m", "specular": {}, "rim": {}, "maps": )" + maps + "}";
  }
  fs::path root_;
};

TEST_F(MapsSection, ReadsMapsSamplerStateAndControls) {
  Diagnostics d;
  auto s = read(with_maps(R"({"base": {"texture": "tex/albedo.png", "filter": "nearest", "mipmaps": false,
    "repeat": false, "scale_u": 2, "offset_v": 0.5},
    "control": {"texture": "tex/albedo.png", "shading_shift": "r", "shading_shift_strength": 0.3,
                "specular_mask": "vertex.g", "rim_mask": "a"},
    "alpha": {"mode": "cutout", "threshold": 0.25}})"), d);
  ASSERT_TRUE(s) << d.format();
  const MapsStyle& m = s->maps;
  EXPECT_TRUE(m.base.present);
  EXPECT_EQ(m.base.width, 16);
  EXPECT_EQ(m.base.height, 8);
  EXPECT_EQ(m.base.filter, MapFilter::Nearest);
  EXPECT_FALSE(m.base.mipmaps);
  EXPECT_FALSE(m.base.repeat);
  EXPECT_EQ(m.base.scale_u, 2);
  EXPECT_EQ(m.base.offset_v, 0.5);
  EXPECT_TRUE(m.base.has_uv_transform());
  EXPECT_EQ(m.shading_shift, ControlSource::MapR);
  EXPECT_EQ(m.shading_shift_strength, 0.3);
  EXPECT_EQ(m.specular_mask, ControlSource::VertexG);
  EXPECT_EQ(m.rim_mask, ControlSource::MapA);
  EXPECT_EQ(m.alpha, AlphaMode::Cutout);
  EXPECT_EQ(m.alpha_threshold, 0.25);
  EXPECT_FALSE(m.shade.present);
}

TEST_F(MapsSection, BadMapsArePositionedErrors) {
  struct Case {
    std::string maps;
    std::string message;  // with its position
  } cases[] = {
      {R"({"base": {"texture": "tex/missing.png"}})", "look.json:1:71: error: texture \"tex/missing.png\" does not exist"},
      {R"({"base": {"texture": "tex/broken.png"}})", "look.json:1:71: error: texture \"tex/broken.png\" does not decode as PNG"},
      {R"({"base": {}})", "look.json:1:59: error: a map needs `texture`"},
      {R"({"control": {"texture": "tex/albedo.png", "shading_shift": "red"}})",
       "look.json:1:109: error: `shading_shift` is `red`; expected one of `none`, `r`, `g`, `b`, `a`, `vertex.r`"},
      {R"({"normal": {"texture": "tex/gray_alpha.png"}})",
       "look.json:1:73: error: normal map \"tex/gray_alpha.png\" has no color channels"},
      {R"({"control": {"rim_mask": "b"}})", "look.json:1:75: error: `rim_mask` reads the control map, but `control` has no `texture`"},
      {R"({"alpha": {"mode": "cutout"}})", "look.json:1:69: error: `mode` \"cutout\" cuts by the base map's alpha"},
      {R"({"base": {"texture": "../x.png"}})", "look.json:1:71: error: texture path \"../x.png\" leaves the preset's folder"},
      {R"({"emission": {"texture": "tex/albedo.png", "strength": 20}})", "`strength` is 20, outside its range [0, 16]"},
  };
  for (const auto& c : cases) {
    Diagnostics d;
    EXPECT_FALSE(read(with_maps(c.maps), d)) << c.maps;
    EXPECT_NE(d.format().find(c.message), std::string::npos) << c.maps << "\n" << d.format();
  }
}

TEST_F(MapsSection, BadMapWritesNothing) {
  std::ofstream(preset_path()) << with_maps(R"({"normal": {"texture": "tex/gray_alpha.png"}})");
  fs::path out = root_ / "out";
  std::string err;
  EXPECT_EQ(test::run_cli("build " + preset_path() + " -o " + out.string(), nullptr, &err), 3);
  EXPECT_NE(err.find("look.json:1:73: error: normal map"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out / "m"));
}

TEST_F(MapsSection, BuildShipsTheCheckedBytes) {
  std::ofstream(preset_path()) << with_maps(R"({"base": {"texture": "tex/albedo.png"}})");
  fs::path out = root_ / "out";
  ASSERT_EQ(test::run_cli("build " + preset_path() + " -o " + out.string()), 0);
  fs::path shipped = out / "m" / "textures" / "base_map.png";
  ASSERT_TRUE(fs::exists(shipped));
  std::ifstream a((root_ / "tex" / "albedo.png").string(), std::ios::binary), b(shipped.string(), std::ios::binary);
  std::string original((std::istreambuf_iterator<char>(a)), {}), copy((std::istreambuf_iterator<char>(b)), {});
  EXPECT_EQ(original, copy);
  // No preset string reaches shader code: the path appears in no emitted shader.
  for (const auto& e : fs::recursive_directory_iterator(out / "m")) {
    if (!e.is_regular_file() || e.path().extension() == ".png") continue;
    std::ifstream f(e.path().string(), std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(f)), {});
    if (e.path().filename() != "manifest.json") EXPECT_EQ(text.find("albedo.png"), std::string::npos) << e.path();
  }
}

}  // namespace
}  // namespace toonc
