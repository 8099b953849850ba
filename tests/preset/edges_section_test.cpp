// The preset's `edges` section: values, defaults, and each refusal with its position.
#include <gtest/gtest.h>

#include "pipeline/pipeline.h"
#include "preset/preset_reader.h"

namespace toonc {
namespace {

struct ReadResult {
  std::optional<StyleModel> model;
  Diagnostics diags;
  std::string text() const { return diags.format(); }
};

ReadResult read(const std::string& json) {
  ReadResult r;
  r.model = read_preset_text(json, "p.json", r.diags);
  return r;
}

TEST(EdgesSection, ReadsEverySourceAndTheLine) {
  auto r = read(R"({"name": "e", "edges": {"kernel": "roberts", "combine": "sum", "grazing_mask": true,
    "sources": {"color": {"grayscale": "lightness", "weight": 0.5, "tolerance": 0.2, "min_magnitude": 0.7},
                "normal": {"mode": "gray"}, "depth": {"scale_with_depth": false, "min_magnitude": 3}},
    "line": {"color": "#ff0000", "opacity": 0.5, "thickness_px": 4}}})");
  ASSERT_TRUE(r.model) << r.text();
  const EdgeStyle& e = r.model->edges;
  EXPECT_TRUE(e.enabled);
  EXPECT_EQ(e.kernel, EdgeKernel::Roberts);
  EXPECT_EQ(e.combine, EdgeCombine::Sum);
  EXPECT_TRUE(e.grazing_mask);
  EXPECT_TRUE(e.color.enabled && e.normal.enabled && e.depth.enabled);
  EXPECT_EQ(e.color.grayscale, EdgeGray::Lightness);
  EXPECT_DOUBLE_EQ(e.color.weight, 0.5);
  EXPECT_DOUBLE_EQ(e.color.tolerance, 0.2);
  EXPECT_DOUBLE_EQ(e.color.min_magnitude, 0.7);
  EXPECT_EQ(e.normal.mode, EdgeNormalMode::Gray);
  EXPECT_DOUBLE_EQ(e.normal.min_magnitude, 1.0);  // the normal source's default
  EXPECT_FALSE(e.depth.scale_with_depth);
  EXPECT_DOUBLE_EQ(e.depth.min_magnitude, 3);
  EXPECT_EQ(e.line_color, (Color{1, 0, 0}));
  EXPECT_DOUBLE_EQ(e.opacity, 0.5);
  EXPECT_EQ(e.thickness_px, 4);
}

TEST(EdgesSection, AbsentMeansOffAndASourceCanBeSwitchedOff) {
  auto none = read(R"({"name": "e"})");
  ASSERT_TRUE(none.model);
  EXPECT_FALSE(none.model->edges.enabled);
  auto off = read(R"({"name": "e", "edges": {"sources": {"color": {"enabled": false}, "depth": {}}}})");
  ASSERT_TRUE(off.model) << off.text();
  EXPECT_FALSE(off.model->edges.color.enabled);
  EXPECT_TRUE(off.model->edges.depth.enabled);
}

TEST(EdgesSection, RefusesNonsenseWithPositions) {
  EXPECT_EQ(read(R"({"name": "e", "edges": {}})").text(),
            "p.json:1:24: error: `edges` needs `sources`: an object with at least one of `color`, `normal`, `depth`\n");
  EXPECT_EQ(read(R"({"name": "e", "edges": {"sources": {}}})").text(),
            "p.json:1:36: error: `edges` is enabled but every source is off: enable `color`, `normal` or `depth`, or "
            "set `edges.enabled` to false\n");
  EXPECT_EQ(read(R"({"name": "e", "edges": {"sources": {"color": {"grayscale": "luma"}}}})").text(),
            "p.json:1:60: error: `grayscale` is `luma`; expected one of `lightness`, `average`, `bt601`, `bt709`\n");
  EXPECT_EQ(read(R"({"name": "e", "edges": {"sources": {"depth": {}}, "line": {"thickness_px": 17}}})").text(),
            "p.json:1:76: error: `thickness_px` is 17, outside its range [1, 16]\n");
  EXPECT_EQ(read(R"({"name": "e", "edges": {"grazing_mask": true, "sources": {"color": {}}}})").text(),
            "p.json:1:25: error: `grazing_mask` weakens depth edges on surfaces seen edge-on; it needs the depth "
            "source (`sources.depth`)\n");
  EXPECT_EQ(read(R"({"name": "e", "edges": {"sources": {"normals": {}}}})").text(),
            "p.json:1:36: error: `edges` is enabled but every source is off: enable `color`, `normal` or `depth`, or "
            "set `edges.enabled` to false\n"
            "p.json:1:37: error: unknown field `normals` in `edges/sources`; did you mean `normal`?\n");
  EXPECT_NE(read(R"({"name": "e", "edges": {"sources": {"depth": {"weight": 0}}}})").text().find("`weight` 0 draws"),
            std::string::npos);
}

TEST(EdgesSection, TheNormalSourceNeedsANormalBufferAndGodotsForwardPlus) {
  const std::string preset = R"({"name": "e", "edges": {"sources": {"normal": {}}}})";
  BuildOptions options;
  options.validate = false;
  options.plan.scene.godot_renderer = GodotRenderer::Mobile;
  BuildResult godot = compile_preset_text(preset, "p.json", options);
  EXPECT_FALSE(godot.preset_ok);
  EXPECT_NE(godot.diagnostics.format().find("exists only in the Forward+ renderer"), std::string::npos);
  options.targets = {Target::Glsl, Target::Hlsl};  // not a Godot build: the Godot renderer does not matter
  EXPECT_TRUE(compile_preset_text(preset, "p.json", options).preset_ok);
  options.plan.scene.normal_buffer = false;
  BuildResult no_buffer = compile_preset_text(preset, "p.json", options);
  EXPECT_FALSE(no_buffer.preset_ok);
  EXPECT_NE(no_buffer.diagnostics.format().find("normal_buffer: false"), std::string::npos);
  options.plan.scene.depth_buffer = false;
  EXPECT_FALSE(compile_preset_text(R"({"name": "e", "edges": {"sources": {"depth": {}}}})", "p.json", options).preset_ok);
  EXPECT_TRUE(compile_preset_text(R"({"name": "e", "edges": {"sources": {"color": {}}}})", "p.json", options).preset_ok);
}

}  // namespace
}  // namespace toonc
