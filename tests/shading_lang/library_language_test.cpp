// The shading library as a checked language (lib/shading_lang): what the subset accepts, the
// positioned errors for what it refuses, and how each writer prints the tree.
#include <gtest/gtest.h>

#include "shading_lang/library_parser.h"
#include "shading_lang/library_writer.h"

namespace toonc::shading {
namespace {

std::vector<Global> globals() {
  return {{"band_threshold", {Scalar::Float, 1, 0}},
          {"shade_color", {Scalar::Float, 3, 0}},
          {"light_count", {Scalar::Int, 4, 0}},
          {"light_position", {Scalar::Float, 4, 4}}};
}

Library parse(const std::string& text) {
  LibrarySource s;
  s.file = "templates/common/test.glsl";
  s.text = text;
  return parse_library(s, globals());
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const LibraryError& e) {
    return e.what();
  }
  return "(accepted)";
}

std::string print(const std::string& text, Language language) {
  WriterOptions o;
  o.language = language;
  if (language == Language::Wgsl)
    o.global_spelling = [](const std::string& name, const void*) { return "material." + name; };
  return write_library(parse(text), o);
}

const char* kSample =
    "// Comment kept.\n"
    "\n"
    "// Two lines.\n"
    "vec3 tone(float d, vec2 uv) {\n"
    "\tfloat lit = clamp(d, 0.0, 1.0);\n"
    "\t// Inside.\n"
    "\tlit *= step(band_threshold, d);\n"
    "\tvec2 w = max(uv, 0.5) +\n"
    "\t\tvec2(fract(uv.x), inversesqrt(2.0));\n"
    "\treturn mix(shade_color, vec3(lit), lit > 0.5 ? 1.0 : 0.0) * w.x;\n"
    "}\n"
    "\n"
    "void light_at(int i, inout vec3 sum, out vec3 L) {\n"
    "\tif (light_count.x < 1) return;\n"
    "\tL = light_position[i].xyz;\n"
    "\tsum += L;\n"
    "}\n"
    "\n"
    "vec3 total(vec3 radiance) {\n"
    "\tvec3 sum = vec3(0.0, 0.0, 0.0);\n"
    "\tvec3 L;\n"
    "\tfor (int i = 0; i < 4; ++i) {\n"
    "\t\tlight_at(i, sum, L);\n"
    "\t}\n"
    "\tradiance *= 2.0;\n"
    "\treturn sum * radiance;\n"
    "}";

TEST(LibraryLanguage, GlslWriterPrintsTheLibraryAsWritten) {
  EXPECT_EQ(print(kSample, Language::Glsl), kSample);
}

TEST(LibraryLanguage, HlslWriterRenamesTypesAndIntrinsicsAndCastsSplats) {
  std::string hlsl = print(kSample, Language::Hlsl);
  EXPECT_NE(hlsl.find("float3 tone(float d, float2 uv) {"), std::string::npos) << hlsl;
  EXPECT_NE(hlsl.find("\tfloat2 w = max(uv, 0.5) +\n\t\tfloat2(frac(uv.x), rsqrt(2.0));"), std::string::npos) << hlsl;
  EXPECT_NE(hlsl.find("return lerp(shade_color, ((float3)(lit)), lit > 0.5 ? 1.0 : 0.0) * w.x;"), std::string::npos) << hlsl;
  EXPECT_NE(hlsl.find("void light_at(int i, inout float3 sum, out float3 L) {"), std::string::npos) << hlsl;
  EXPECT_NE(hlsl.find("// Comment kept.\n\n// Two lines."), std::string::npos) << hlsl;
}

TEST(LibraryLanguage, WgslWriterPrintsWgsl) {
  std::string wgsl = print(kSample, Language::Wgsl);
  EXPECT_NE(wgsl.find("fn tone(d: f32, uv: vec2f) -> vec3f {"), std::string::npos) << wgsl;
  EXPECT_NE(wgsl.find("\tvar lit: f32 = clamp(d, 0.0, 1.0);"), std::string::npos) << wgsl;  // assigned later: var
  EXPECT_NE(wgsl.find("\tlet w: vec2f = max(uv, vec2f(0.5)) +\n\t\tvec2f(fract(uv.x), inverseSqrt(2.0));"), std::string::npos)
      << wgsl;  // never assigned: let; the scalar splatted for max
  EXPECT_NE(wgsl.find("lit *= step(material.band_threshold, d);"), std::string::npos) << wgsl;
  EXPECT_NE(wgsl.find("return mix(material.shade_color, vec3f(lit), select(0.0, 1.0, lit > 0.5)) * w.x;"), std::string::npos)
      << wgsl;
  EXPECT_NE(wgsl.find("fn light_at(i: i32, sum: ptr<function, vec3f>, L: ptr<function, vec3f>) {"), std::string::npos) << wgsl;
  EXPECT_NE(wgsl.find("\tif (material.light_count.x < 1) { return; }"), std::string::npos) << wgsl;
  EXPECT_NE(wgsl.find("\t*L = material.light_position[i].xyz;\n\t*sum += *L;"), std::string::npos) << wgsl;
  EXPECT_NE(wgsl.find("for (var i: i32 = 0; i < 4; i++) {\n\t\tlight_at(i, &sum, &L);"), std::string::npos) << wgsl;
  EXPECT_NE(wgsl.find("fn total(radiance_in: vec3f) -> vec3f {\n\tvar radiance = radiance_in;"), std::string::npos) << wgsl;
  EXPECT_NE(wgsl.find("\tvar L: vec3f;"), std::string::npos) << wgsl;
}

TEST(LibraryLanguage, ConstructsOutsideTheSubsetArePositionedErrors) {
  EXPECT_EQ(error_of("float f(float x) {\n\treturn mod(x, 2.0);\n}"),
            "templates/common/test.glsl:2:9: error: `mod`: `mod` differs between GLSL, HLSL and WGSL for negative "
            "values: write x - y * floor(x / y)");
  EXPECT_EQ(error_of("float f(float x) {\n\tmat3 m;\n\treturn x;\n}"),
            "templates/common/test.glsl:2:2: error: `mat3`: matrix types are outside the subset (skeletons do the matrix math)");
  EXPECT_EQ(error_of("float f(float x) {\n\twhile (x > 0.0) x -= 1.0;\n\treturn x;\n}"),
            "templates/common/test.glsl:2:2: error: `while`: only `for` loops are in the subset");
  EXPECT_EQ(error_of("float f(float x) {\n\treturn x * 2;\n}"),
            "templates/common/test.glsl:2:11: error: `*` between float and int (no implicit conversion: write "
            "float(i) or 2.0)");
  EXPECT_EQ(error_of("float f(float x) {\n\treturn textureLod(s, vec2(x, x), 0.0).r;\n}"),
            "templates/common/test.glsl:2:9: error: `textureLod`: textures are read by skeleton hooks "
            "(lib/shading_lang/library_symbols.cpp), not the library");
  EXPECT_EQ(error_of("float f(float x) {\n\treturn undefined_helper(x);\n}"),
            "templates/common/test.glsl:2:9: error: `undefined_helper` is not a library function defined above, a "
            "skeleton hook (lib/shading_lang/library_symbols.cpp) or an intrinsic of the subset");
  EXPECT_EQ(error_of("float f(float x) {\n\tfloat y = x % 2.0;\n\treturn y;\n}"),
            "templates/common/test.glsl:2:14: error: `%` is outside the subset");
  EXPECT_EQ(error_of("float f(float x) {\n\treturn x.xy.z;\n}"),
            "templates/common/test.glsl:2:11: error: a swizzle of float");
  EXPECT_EQ(error_of("float f(float x) {\n\tif (x > 0.0) {\n\t\treturn x;\n\t}\n}"),
            "templates/common/test.glsl:1:7: error: `f` must end in a return statement (WGSL requires one on every path)");
  EXPECT_EQ(error_of("float f(float target) {\n\treturn target;\n}"),
            "templates/common/test.glsl:1:15: error: `target` is reserved in WGSL or HLSL: the library cannot use it as a name");
  EXPECT_EQ(error_of("vec2 f(vec2 v) {\n\tv.xy = v;\n\treturn v;\n}"),
            "templates/common/test.glsl:2:2: error: assigning to a multi-component swizzle is outside the subset (WGSL has none)");
  EXPECT_EQ(error_of("float f(float x) {\n\treturn x; // trailing\n}"),
            "templates/common/test.glsl:2:12: error: a comment after code on the same line is outside the subset: put it on "
            "its own line above");
}

// A struct of the library (ToonSurface): declared once, its members read and assigned, passed in
// and out; each writer spells it, and a member's comment stays at its column.
const char* kStruct =
    "struct Surface {\n"
    "\tvec3 albedo;     // the base map\n"
    "\t// Own-line comment.\n"
    "\tfloat shift;     // added to N.L\n"
    "};\n"
    "\n"
    "Surface make(vec2 uv) {\n"
    "\tSurface s;\n"
    "\ts.albedo = shade_color * uv.x;\n"
    "\ts.shift = band_threshold;\n"
    "\treturn s;\n"
    "}\n"
    "\n"
    "float lit(Surface s, float d) {\n"
    "\treturn d + s.shift + s.albedo.g;\n"
    "}\n";

TEST(LibraryLanguage, StructsArePrintedInEveryTarget) {
  EXPECT_EQ(print(kStruct, Language::Glsl), std::string(kStruct).substr(0, std::string(kStruct).size() - 1));
  std::string hlsl = print(kStruct, Language::Hlsl);
  EXPECT_NE(hlsl.find("struct Surface {\n\tfloat3 albedo;   // the base map\n\t// Own-line comment.\n"
                      "\tfloat shift;     // added to N.L\n};"),
            std::string::npos)
      << hlsl;
  EXPECT_NE(hlsl.find("float lit(Surface s, float d) {"), std::string::npos) << hlsl;
  std::string wgsl = print(kStruct, Language::Wgsl);
  EXPECT_NE(wgsl.find("struct Surface {\n\talbedo: vec3f,   // the base map\n\t// Own-line comment.\n"
                      "\tshift: f32,      // added to N.L\n}\n"),
            std::string::npos)
      << wgsl;
  EXPECT_NE(wgsl.find("fn make(uv: vec2f) -> Surface {\n\tvar s: Surface;\n\ts.albedo = material.shade_color * uv.x;"),
            std::string::npos)
      << wgsl;
  EXPECT_NE(wgsl.find("fn lit(s: Surface, d: f32) -> f32 {\n\treturn d + s.shift + s.albedo.g;"), std::string::npos) << wgsl;
}

TEST(LibraryLanguage, StructMisuseIsAPositionedError) {
  std::string decl = "struct Surface {\n\tvec3 albedo;\n};\n";
  EXPECT_EQ(error_of(decl + "float f(Surface s) {\n\treturn s.alpha;\n}"),
            "templates/common/test.glsl:5:11: error: `alpha` is not a member of Surface");
  EXPECT_EQ(error_of(decl + "float f(Surface s) {\n\treturn s * 2.0;\n}"),
            "templates/common/test.glsl:5:11: error: `*` between Surface and float");
  EXPECT_EQ(error_of("struct Surface {\n\tvec3 albedo;\n\tvec3 albedo;\n};\n"),
            "templates/common/test.glsl:3:7: error: member `albedo` is declared twice");
  EXPECT_EQ(error_of("struct Surface {\n\tfloat w[2];\n};\n"),
            "templates/common/test.glsl:2:9: error: expected `;`, found `[`");
  EXPECT_EQ(error_of("float f(float x) {\n\treturn cross(x, x);\n}"),
            "templates/common/test.glsl:2:15: error: `cross` of float (vec3 only)");
}

TEST(LibraryLanguage, HooksAreDeclaredInOneTable) {
  const HookSpec* fetch = find_hook("edge_fetch_color");
  ASSERT_NE(fetch, nullptr);
  EXPECT_STREQ(fetch->return_type, "vec3");
  // A hook called with the wrong argument is a type error like any call.
  EXPECT_EQ(error_of("vec3 f(vec2 q) {\n\treturn edge_fetch_color(q);\n}"),
            "templates/common/test.glsl:2:26: error: argument 1 of `edge_fetch_color` is vec2, expected ivec2");
  EXPECT_EQ(error_of("vec3 f(ivec2 q) {\n\treturn edge_fetch_color(q);\n}"), "(accepted)");
}

// The position names the template's own line when the text was rendered from it.
TEST(LibraryLanguage, ErrorsNameTheTemplateLineThroughTheOriginMap) {
  LibrarySource s;
  s.file = "templates/common/t.glsl";
  s.original = "{{#a}}\nfloat skipped() {}\n{{/a}}\nfloat f() {\n\treturn atan(1.0, 2.0);\n}\n";
  s.text = "float f() {\n\treturn atan(1.0, 2.0);\n}\n";
  size_t start = s.original.find("float f");
  for (size_t i = 0; i < s.text.size(); ++i) s.origin.push_back(start + i);
  try {
    parse_library(s, {});
    FAIL() << "accepted";
  } catch (const LibraryError& e) {
    EXPECT_EQ(std::string(e.what()).substr(0, 33), "templates/common/t.glsl:5:9: erro");
  }
}

}  // namespace
}  // namespace toonc::shading
