// The GLSL-subset to HLSL translation of the shading library.
#include <gtest/gtest.h>

#include "emit/hlsl/subset_to_hlsl.h"

namespace toonc {
namespace {

TEST(SubsetToHlsl, RenamesTypesAndIntrinsics) {
  EXPECT_EQ(subset_to_hlsl("vec3 f(vec2 a, ivec4 b) { return mix(vec3(a, 1.0), vec3(fract(a.x), 0.0, inversesqrt(2.0)), 0.5); }", "t"),
            "float3 f(float2 a, int4 b) { return lerp(float3(a, 1.0), float3(frac(a.x), 0.0, rsqrt(2.0)), 0.5); }");
}

TEST(SubsetToHlsl, SplatConstructorsBecomeCasts) {
  EXPECT_EQ(subset_to_hlsl("vec3 v = vec3(max(a, b));", "t"), "float3 v = ((float3)(max(a, b)));");
  EXPECT_EQ(subset_to_hlsl("vec2(vec3(x).xy, 1.0)", "t"), "float2(((float3)(x)).xy, 1.0)");
}

TEST(SubsetToHlsl, GlobalConstsBecomeStatic) {
  EXPECT_EQ(subset_to_hlsl("const float k = 1.0;\nvoid f() { const float j = 2.0; }", "t"),
            "static const float k = 1.0;\nvoid f() { const float j = 2.0; }");
}

TEST(SubsetToHlsl, CommentsAndIdentifierPartsAreLeftAlone) {
  EXPECT_EQ(subset_to_hlsl("// mix vec3 here\nfloat mixer = my_vec3;", "t"), "// mix vec3 here\nfloat mixer = my_vec3;");
}

TEST(SubsetToHlsl, RefusesWhatItCannotTranslate) {
  for (const char* src : {"mat3 m;", "float x = mod(a, b);", "float y = atan(a, b);", "texture(s, uv)", "uniform float u;"}) {
    EXPECT_THROW(subset_to_hlsl(src, "lib.glsl"), std::runtime_error) << src;
  }
  try {
    subset_to_hlsl("float a;\nfloat x = mod(a, 2.0);", "lib.glsl");
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "lib.glsl:2: `mod` is outside the GLSL subset that translates to HLSL");
  }
}

}  // namespace
}  // namespace toonc
