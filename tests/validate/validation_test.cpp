// Validation: every bundled preset's every shader passes glslang, spirv-val, the GLSL/HLSL
// reflection cross-check and the Godot lint; and each checker really fails on bad input.
#include <gtest/gtest.h>

#include <filesystem>

#include "pipeline/pipeline.h"
#include "test_support.h"
#include "validate/glslang_compiler.h"
#include "validate/godot_lint.h"
#include "validate/reflection.h"
#include "validate/spirv_validator.h"

namespace toonc {
namespace {

class BundledPreset : public ::testing::TestWithParam<std::string> {};

TEST_P(BundledPreset, EveryTargetValidates) {
  BuildResult r = compile_preset_file(GetParam(), BuildOptions{});
  ASSERT_TRUE(r.preset_ok) << r.diagnostics.format();
  EXPECT_TRUE(r.shaders_ok) << r.diagnostics.format();
  int godot = 0, glsl = 0, hlsl = 0, wgsl = 0;
  for (const auto& f : r.files) {
    EXPECT_TRUE(f.valid) << f.path;
    (f.language == Target::Godot ? godot : f.language == Target::Glsl ? glsl : f.language == Target::Hlsl ? hlsl : wgsl)++;
    for (const auto& s : f.stages) {
      EXPECT_TRUE(s.valid) << f.path << " " << s.stage;
      // WGSL compiles in Tint, not to SPIR-V here (tests/wgsl/wgsl_check_test.cpp).
      if (f.language != Target::Wgsl) EXPECT_FALSE(s.spirv.empty()) << f.path << " " << s.stage;
    }
  }
  EXPECT_EQ(wgsl, static_cast<int>(r.plan.passes.size()));  // one module per pass
  size_t passes = r.plan.passes.size();
  bool edges = r.plan.pass(PassKind::Edges) != nullptr;
  // Shaders, their .uid sidecars and the .tres; the edge pass adds its own .tres, the quad's
  // .tscn and the resolve for anti-aliased lines (edges_resolve.gdshader and its .uid).
  EXPECT_EQ(godot, 2 * static_cast<int>(passes) + 1 + (edges ? 4 : 0));
  // vert + frag per pass; thick edge lines add the dilation pass edges_dilate.frag.
  EXPECT_EQ(glsl, static_cast<int>(passes) * 2 + (r.plan.has(Feature::EdgesDilate) ? 1 : 0));
  EXPECT_EQ(hlsl, static_cast<int>(passes));
  // The material block reflected from SPIR-V is exactly the plan's uniform list.
  const StageResult* frag = r.find_stage(Target::Glsl, PassKind::Toon, "fragment");
  ASSERT_NE(frag, nullptr);
  const ResourceBinding* block = frag->reflection.find("ToonMaterial");
  ASSERT_NE(block, nullptr);
  EXPECT_EQ(block->binding, 1u);
  ASSERT_EQ(block->members.size(), r.plan.pass(PassKind::Toon)->uniforms.size());
}

INSTANTIATE_TEST_SUITE_P(All, BundledPreset, ::testing::ValuesIn(test::bundled_presets()),
                         [](const auto& info) { return std::filesystem::path(info.param).stem().string(); });

TEST(Glslang, ErrorsArePositionedAtTheEmittedFile) {
  auto out = compile_to_spirv("#version 450\nvoid main() {\n  float x = y;\n}\n", SourceLanguage::Glsl,
                              ShaderStage::Fragment, "main", "out/p/glsl/toon.frag");
  EXPECT_FALSE(out.ok);
  ASSERT_FALSE(out.messages.empty());
  EXPECT_EQ(out.messages[0], "out/p/glsl/toon.frag:3:1: error: 'y' : undeclared identifier ");
}

TEST(Glslang, HlslEntryPointMustExist) {
  auto out = compile_to_spirv("float4 ps() : SV_Target0 { return 1.0; }", SourceLanguage::Hlsl, ShaderStage::Fragment,
                              "missing_ps", "x.hlsl");
  EXPECT_FALSE(out.ok);
}

TEST(SpirvVal, RejectsBrokenModules) {
  auto out = compile_to_spirv("#version 450\nlayout(location=0) out vec4 c;\nvoid main() { c = vec4(1.0); }\n",
                              SourceLanguage::Glsl, ShaderStage::Fragment, "main", "ok.frag");
  ASSERT_TRUE(out.ok);
  EXPECT_TRUE(validate_spirv(out.spirv, "ok.frag").empty());
  auto broken = out.spirv;
  broken.resize(broken.size() - 3);  // cut the last instruction short
  auto msgs = validate_spirv(broken, "cut.frag");
  ASSERT_FALSE(msgs.empty());
  EXPECT_EQ(msgs[0].rfind("cut.frag: error: spirv-val: ", 0), 0u) << msgs[0];
}

TEST(Reflection, MismatchedOffsetsAreReported) {
  auto glsl = compile_to_spirv(
      "#version 450\nlayout(std140, binding = 1) uniform M { vec3 a; float b; };\n"
      "layout(location=0) out vec4 c;\nvoid main() { c = vec4(a, b); }\n",
      SourceLanguage::Glsl, ShaderStage::Fragment, "main", "m.frag");
  auto hlsl = compile_to_spirv(
      "[[vk::binding(1, 0)]] cbuffer M : register(b1) { float b; float3 a; };\n"
      "float4 ps() : SV_Target0 { return float4(a, b); }\n",
      SourceLanguage::Hlsl, ShaderStage::Fragment, "ps", "m.hlsl");
  ASSERT_TRUE(glsl.ok && hlsl.ok);
  auto diffs = compare_reflections(reflect_spirv(glsl.spirv), "glsl", reflect_spirv(hlsl.spirv), "hlsl");
  ASSERT_FALSE(diffs.empty());
  EXPECT_NE(diffs[0].find("`vec3 a` at offset 0 in glsl, `float b` at offset 0 in hlsl"), std::string::npos)
      << diffs[0];
}

TEST(Reflection, AgreeingInterfacesCompareEqual) {
  auto glsl = compile_to_spirv(
      "#version 450\nlayout(std140, binding = 1) uniform M { vec3 a; float b; };\n"
      "layout(location=0) out vec4 c;\nvoid main() { c = vec4(a, b); }\n",
      SourceLanguage::Glsl, ShaderStage::Fragment, "main", "m.frag");
  auto hlsl = compile_to_spirv(
      "[[vk::binding(1, 0)]] cbuffer M : register(b1) { float3 a; float b; };\n"
      "float4 ps() : SV_Target0 { return float4(a, b); }\n",
      SourceLanguage::Hlsl, ShaderStage::Fragment, "ps", "m.hlsl");
  ASSERT_TRUE(glsl.ok && hlsl.ok);
  EXPECT_TRUE(compare_reflections(reflect_spirv(glsl.spirv), "glsl", reflect_spirv(hlsl.spirv), "hlsl").empty());
}

TEST(GodotLint, LightBuiltinInFragmentIsAnError) {
  auto msgs = lint_godot_shader("shader_type spatial;\nvoid fragment() {\n\tALBEDO = LIGHT_COLOR;\n}\n", "t.gdshader");
  ASSERT_EQ(msgs.size(), 1u);
  EXPECT_EQ(msgs[0], "t.gdshader:3:11: error: built-in `LIGHT_COLOR` is not available in fragment()");
}

TEST(GodotLint, BuiltinInHelperFunctionIsAnError) {
  auto msgs = lint_godot_shader("shader_type spatial;\nvec3 f() {\n\treturn NORMAL;\n}\n", "t.gdshader");
  ASSERT_EQ(msgs.size(), 1u);
  EXPECT_NE(msgs[0].find("t.gdshader:3:9: error: built-in `NORMAL` used in a helper function"), std::string::npos)
      << msgs[0];
}

TEST(GodotLint, LibraryErrorsComeFromGlslangAtTheGodotLine) {
  auto msgs = lint_godot_shader(
      "shader_type spatial;\nrender_mode unshaded;\nuniform float k : hint_range(0.0, 1.0) = 0.5;\n"
      "float f(float x) {\n\treturn x * k + missing;\n}\n",
      "t.gdshader");
  ASSERT_EQ(msgs.size(), 1u) << (msgs.empty() ? "" : msgs[0]);
  EXPECT_EQ(msgs[0].rfind("t.gdshader:5:1: error: 'missing' : undeclared identifier", 0), 0u) << msgs[0];
}

TEST(GodotLint, HeaderAndRenderModes) {
  auto msgs = lint_godot_shader("shader_type sky;\nrender_mode cull_sideways;\n", "t.gdshader");
  ASSERT_EQ(msgs.size(), 2u);
  EXPECT_EQ(msgs[0], "t.gdshader:1:1: error: the first statement must be `shader_type spatial;` or `shader_type canvas_item;`");
  EXPECT_EQ(msgs[1], "t.gdshader:2:1: error: unknown render mode `cull_sideways`");
}

}  // namespace
}  // namespace toonc
