// Godot's inspector shows a material's uniforms in declaration order, under `group_uniforms`
// headings, with the `/** ... */` comment above a uniform as its tooltip. toonc declares them in
// the preset's order (the field table's), one group per preset section; the GLSL/HLSL blocks
// keep their packing order.
#include <gtest/gtest.h>

#include "pipeline/pipeline.h"
#include "test_support.h"

namespace toonc {
namespace {

const EmittedFile* find_file(const BuildResult& r, const std::string& path) {
  for (const auto& f : r.files)
    if (f.path == path) return &f;
  return nullptr;
}

// Positions of `needles` in `text`, each expected after the previous one.
void expect_in_order(const std::string& text, const std::vector<std::string>& needles) {
  size_t at = 0;
  for (const std::string& n : needles) {
    size_t found = text.find(n, at);
    ASSERT_NE(found, std::string::npos) << "`" << n << "` missing or out of order in:\n" << text;
    at = found + n.size();
  }
}

TEST(GodotInspector, UniformsFollowThePresetGroupedBySection) {
  BuildOptions options;
  options.validate = false;
  BuildResult r = compile_preset_file(test::source_path("style_presets/anime_cel.json"), options);
  ASSERT_TRUE(r.preset_ok) << r.diagnostics.format();
  const EmittedFile* toon = find_file(r, "godot/toon.gdshader");
  ASSERT_NE(toon, nullptr);
  expect_in_order(toon->text, {"group_uniforms surface;", "uniform vec3 base_color", "uniform vec3 shade_color",
                               "group_uniforms diffuse;", "uniform float band_threshold",
                               "group_uniforms specular;", "uniform float specular_gloss",
                               "uniform float specular_threshold", "uniform float specular_strength",
                               "uniform vec3 specular_color", "group_uniforms rim;", "uniform float rim_threshold",
                               "uniform vec3 rim_color", "group_uniforms;"});
  // The block packing of the other targets is unchanged: a color, then a float.
  const EmittedFile* frag = find_file(r, "glsl/toon.frag");
  ASSERT_NE(frag, nullptr);
  expect_in_order(frag->text, {"vec3 base_color;", "float band_threshold;", "vec3 shade_color;"});
}

TEST(GodotInspector, EachUniformHasTheDocCommentGodotShows) {
  BuildOptions options;
  options.validate = false;
  BuildResult r = compile_preset_file(test::source_path("style_presets/anime_cel.json"), options);
  ASSERT_TRUE(r.preset_ok) << r.diagnostics.format();
  const std::string& text = find_file(r, "godot/toon.gdshader")->text;
  // Godot matches `/** ... */`, then only whitespace, then `uniform TYPE NAME` (scene/resources/shader.cpp).
  EXPECT_NE(text.find("/** highlight tightness; the Blinn-Phong exponent is gloss squared */\n"
                      "uniform float specular_gloss"),
            std::string::npos)
      << text;
  size_t uniforms = 0, docs = 0;
  for (size_t at = 0; (at = text.find("\nuniform ", at)) != std::string::npos; ++at) {
    ++uniforms;
    size_t line_start = text.rfind('\n', at - 1);
    std::string previous = text.substr(line_start + 1, at - line_start - 1);
    docs += previous.rfind("/** ", 0) == 0 && previous.ends_with(" */");
  }
  size_t samplers = 0;
  for (size_t at = 0; (at = text.find("\nuniform sampler2D", at)) != std::string::npos; ++at) ++samplers;
  EXPECT_EQ(docs, uniforms - samplers) << text;
}

}  // namespace
}  // namespace toonc
