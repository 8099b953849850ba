// The edge pass's emitted files: an unused source leaves no code and no texture in any target,
// one-pixel lines have no dilation pass, the Godot files are structured as Godot reads them,
// and the lint and the scene check still catch mistakes.
#include <gtest/gtest.h>

#include <regex>

#include "pipeline/pipeline.h"
#include "validate/godot_lint.h"
#include "validate/godot_scene_check.h"

namespace toonc {
namespace {

BuildResult build(const std::string& edges_json, bool validate = true) {
  BuildOptions options;
  options.validate = validate;
  return compile_preset_text(R"({"name": "e", "edges": )" + edges_json + "}", "e.json", options);
}

std::string all_code(const BuildResult& r) {
  static const std::regex comment(R"(//[^\n]*)");
  std::string out;
  for (const auto& f : r.files) out += std::regex_replace(f.text, comment, "") + "\n";
  return out;
}

bool has_file(const BuildResult& r, const std::string& path) {
  for (const auto& f : r.files)
    if (f.path == path) return true;
  return false;
}

TEST(EdgesEmit, EverySourceOnValidatesInAllTargets) {
  BuildResult r = build(R"({"sources": {"color": {}, "normal": {}, "depth": {}}, "grazing_mask": true,
                            "line": {"thickness_px": 3}})");
  ASSERT_TRUE(r.shaders_ok) << r.diagnostics.format();
  for (const char* p : {"glsl/edges.vert", "glsl/edges.frag", "glsl/edges_dilate.frag", "hlsl/edges.hlsl",
                        "godot/edges.gdshader", "godot/edges_material.tres", "godot/edges_quad.tscn"})
    EXPECT_TRUE(has_file(r, p)) << p;
  const StageResult* dilate = nullptr;
  for (const auto& f : r.files)
    for (const auto& s : f.stages)
      if (s.entry == "edges_dilate_ps") dilate = &s;
  ASSERT_NE(dilate, nullptr);
  EXPECT_TRUE(dilate->valid);
  EXPECT_NE(dilate->reflection.find("edge_mask"), nullptr);
}

TEST(EdgesEmit, AnUnusedSourceLeavesNoCodeNoUniformAndNoTexture) {
  std::string code = all_code(build(R"({"sources": {"color": {}}})"));
  for (const char* gone : {"scene_normal", "scene_depth", "normal_roughness_texture", "depth_texture",
                           "hint_normal_roughness_texture", "hint_depth_texture", "edge_normal_", "edge_depth_",
                           "edge_fetch_normal", "edge_fetch_ndc_depth", "edge_thickness_px", "edge_dilate",
                           "edge_mask;", "edge_mask :", "edge_facing"})
    EXPECT_EQ(code.find(gone), std::string::npos) << gone;
  EXPECT_NE(code.find("edge_color_min_magnitude"), std::string::npos);

  std::string depth_only = all_code(build(R"({"sources": {"depth": {"scale_with_depth": false}}})"));
  for (const char* gone : {"scene_color_gray", "edge_gray", "edge_color_", "scene_normal", "edge_fetch_normal"})
    EXPECT_EQ(depth_only.find(gone), std::string::npos) << gone;
  EXPECT_NE(depth_only.find("scene_depth"), std::string::npos);

  // The grazing mask reads the normal buffer even without the normal source.
  std::string grazing = all_code(build(R"({"sources": {"depth": {}}, "grazing_mask": true})"));
  EXPECT_NE(grazing.find("scene_normal"), std::string::npos);
  EXPECT_NE(grazing.find("hint_normal_roughness_texture"), std::string::npos);
  EXPECT_EQ(grazing.find("edge_normal_weight"), std::string::npos);
}

TEST(EdgesEmit, OnePixelLinesHaveNoDilationPassAndOnlyTheChosenKernelAndGray) {
  BuildResult r = build(R"({"sources": {"color": {"grayscale": "bt601"}}})");
  EXPECT_FALSE(has_file(r, "glsl/edges_dilate.frag"));
  std::string code = all_code(r);
  EXPECT_EQ(code.find("edges_dilate_ps"), std::string::npos);
  EXPECT_EQ(code.find("edge_roberts"), std::string::npos);
  EXPECT_NE(code.find("0.587"), std::string::npos);
  EXPECT_EQ(code.find("0.7152"), std::string::npos);
  std::string roberts = all_code(build(R"({"kernel": "roberts", "sources": {"normal": {"mode": "gray"}}})"));
  EXPECT_EQ(roberts.find("edge_sobel"), std::string::npos);
  EXPECT_NE(roberts.find("edge_roberts"), std::string::npos);
}

TEST(EdgesEmit, NoEdgesSectionMeansNoEdgeFiles) {
  BuildOptions options;
  BuildResult r = compile_preset_text(R"({"name": "plain"})", "p.json", options);
  for (const auto& f : r.files) EXPECT_EQ(f.path.find("edges"), std::string::npos) << f.path;
  BuildResult off = build(R"({"enabled": false, "sources": {"color": {}}})");
  for (const auto& f : off.files) EXPECT_EQ(f.path.find("edges"), std::string::npos) << f.path;
}

TEST(EdgesEmit, GodotShaderIsAFullScreenQuadWithTheScreenHints) {
  BuildResult r = build(R"({"sources": {"color": {}, "normal": {}, "depth": {}}})");
  std::string shader;
  for (const auto& f : r.files)
    if (f.path == "godot/edges.gdshader") shader = f.text;
  EXPECT_NE(shader.find("POSITION = vec4(VERTEX.xy, 1.0, 1.0);"), std::string::npos);
  EXPECT_NE(shader.find("render_mode unshaded"), std::string::npos);
  EXPECT_NE(shader.find("hint_screen_texture, filter_nearest, repeat_disable"), std::string::npos);
  EXPECT_NE(shader.find("hint_depth_texture"), std::string::npos);
  EXPECT_NE(shader.find("hint_normal_roughness_texture"), std::string::npos);
  EXPECT_NE(shader.find("Forward+"), std::string::npos);
  EXPECT_TRUE(lint_godot_shader(shader, "edges.gdshader").empty());
}

TEST(EdgesEmit, TheLintCatchesScreenHintMistakes) {
  auto unknown = lint_godot_shader("shader_type spatial;\nuniform sampler2D s : hint_screen_textur;\n", "t.gdshader");
  ASSERT_EQ(unknown.size(), 1u);
  EXPECT_NE(unknown[0].find("t.gdshader:2:23: error: unknown uniform hint `hint_screen_textur`"), std::string::npos)
      << unknown[0];
  auto wrong_type = lint_godot_shader("shader_type spatial;\nuniform vec4 d : hint_depth_texture;\n", "t.gdshader");
  ASSERT_FALSE(wrong_type.empty());
  EXPECT_NE(wrong_type[0].find("`hint_depth_texture` needs a sampler2D uniform, not vec4"), std::string::npos);
  auto fine = lint_godot_shader(
      "shader_type spatial;\nuniform sampler2D n : hint_normal_roughness_texture, filter_nearest, repeat_disable;\n"
      "float f(ivec2 q) {\n#if CURRENT_RENDERER == RENDERER_COMPATIBILITY\n\treturn 0.0;\n#else\n"
      "\treturn texelFetch(n, q, 0).x;\n#endif\n}\n",
      "t.gdshader");
  EXPECT_TRUE(fine.empty()) << fine[0];
}

TEST(EdgesEmit, TheSceneCheckCatchesBrokenScenes) {
  BuildResult r = build(R"({"sources": {"color": {}}})", false);
  const EmittedFile* tscn = nullptr;
  for (const auto& f : r.files)
    if (f.path == "godot/edges_quad.tscn") tscn = &f;
  ASSERT_NE(tscn, nullptr);
  EXPECT_TRUE(check_godot_scene(*tscn, r.files, "q.tscn").empty());
  EmittedFile broken = *tscn;
  broken.text = std::regex_replace(broken.text, std::regex("SubResource\\(\"QuadMesh_edges\"\\)"), "SubResource(\"Quad\")");
  broken.text = std::regex_replace(broken.text, std::regex("load_steps=3"), "load_steps=2");
  broken.text += "[node name=\"Second\" type=\"Node3D\"]\n";
  auto msgs = check_godot_scene(broken, r.files, "q.tscn");
  ASSERT_EQ(msgs.size(), 3u);
  EXPECT_NE(msgs[0].find("SubResource(\"Quad\") is not declared above"), std::string::npos) << msgs[0];
  EXPECT_NE(msgs[1].find("a second root node"), std::string::npos) << msgs[1];
  EXPECT_NE(msgs[2].find("load_steps=2 but the file has"), std::string::npos) << msgs[2];
  EmittedFile missing = *tscn;
  std::vector<EmittedFile> without_tres;
  for (const auto& f : r.files)
    if (f.path != "godot/edges_material.tres") without_tres.push_back(f);
  EXPECT_NE(check_godot_scene(missing, without_tres, "q.tscn")[0].find("is not emitted"), std::string::npos);
}


TEST(EdgesEmit, TheEdgeLibraryTranslatesToHlsl) {
  BuildResult r = build(R"({"kernel": "sobel", "sources": {"color": {}, "normal": {}, "depth": {}},
                            "grazing_mask": true, "line": {"thickness_px": 4}})");
  std::string hlsl;
  for (const auto& f : r.files)
    if (f.path == "hlsl/edges.hlsl") hlsl = f.text;
  ASSERT_FALSE(hlsl.empty());
  std::string code = std::regex_replace(hlsl, std::regex(R"(//[^\n]*)"), "");
  EXPECT_NE(code.find("int2 edge_clamp(int2 q, int2 size)"), std::string::npos);
  EXPECT_NE(code.find("step(float2(tolerance, tolerance), abs(response))"), std::string::npos);
  EXPECT_NE(code.find("for (int j = -reach; j <= reach; j++)"), std::string::npos);
  for (const char* glsl_only : {"ivec2", "vec2(", "vec3(", "vec4(", "mix(", "fract(", "texelFetch"})
    EXPECT_EQ(code.find(glsl_only), std::string::npos) << glsl_only;
}

}  // namespace
}  // namespace toonc
