// Texture maps rendered on lavapipe from the emitted GLSL and HLSL, against the CPU reference
// (lib/reference/map_reference.cpp, written from docs/shading-model.md "Maps"): every map and
// control at once on the uv sphere and on a torus (the mesh reference), GLSL and HLSL within 1/255
// of each other; an alpha cutout that really cuts the toon and the outline pass; and the
// renderer's refusal of vertex-color controls on a mesh without colors. 96 px images, as the
// preset renders.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "compare/render_check.h"
#include "image/image.h"
#include "render/preset_input.h"
#include "reference/map_reference.h"
#include "render_test_util.h"
#include "test_support.h"

namespace toonc {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

render::Scene sphere() {
  render::Scene s = render::make_sphere_scene(96);
  s.objects[0].tess = 128;
  s.objects[0].rotate_y_degrees = 30;  // the maps turn with the object; the reference follows
  return s;
}

// A torus: the mesh reference, which reads the maps with the mesh's own uv, tangents and vertex
// colors. Seen from off its symmetry plane: from the default eye the shadow the torus casts into
// its own hole ends along one pixel row, where the reference's shadow ray and lavapipe's biased
// shadow map disagree over the whole row (19 pixels at 96 px, with or without maps; none
// without received shadows).
render::Scene torus() {
  render::Scene s = sphere();
  s.objects[0].mesh = render::MeshKind::Torus;
  s.objects[0].tess = 64;
  s.camera.eye = {0.6, 1.4, 3.2};
  return s;
}

// With received shadows (`after`): the shading shift and the normal map light points past the
// sphere's geometric terminator, where the sphere shadows itself (the shadow ray; on the GPU, a
// surface turned away from the light, by its interpolated normal: received_shadow).
// Every map with linear filtering (nearest texel edges would be a sub-pixel lottery) and no
// mipmaps: how lavapipe picks a mip level (near the sphere's poles above all) is not what the
// reference models within the tolerance (docs/shading-model.md, "Maps").
json every_map() {
  return json::parse(R"({
    "name": "every_map",
    "base_color": "#ffffff", "shade_color": "#b8aed0", "ambient_color": "#101018",
    "diffuse": {"mode": "step", "threshold": 0.4, "feather_px": 1},
    "specular": {"gloss": 8, "threshold": 0.5, "feather_px": 1},
    "rim": {"threshold": 0.3, "feather_px": 1},
    "outline": {"unit": "pixels", "width": 1.5},
    "shadows": {"received": "after"},
    "maps": {
      "base": {"texture": "textures/base.png", "mipmaps": false},
      "shade": {"texture": "textures/shade.png", "mipmaps": false},
      "normal": {"texture": "textures/ridges_normal.png", "strength": 0.6, "mipmaps": false},
      "control": {"texture": "textures/control.png", "shading_shift": "r", "shading_shift_strength": 0.4,
                  "specular_mask": "g", "rim_mask": "vertex.g", "mipmaps": false},
      "emission": {"texture": "textures/glow_band.png", "strength": 0.4, "mipmaps": false}
    }
  })");
}

BuildResult build(const json& preset, const std::string& path) {
  BuildOptions o;
  o.targets = {Target::Glsl, Target::Hlsl};
  BuildResult r = compile_preset_text(preset.dump(), path, o);
  EXPECT_TRUE(r.preset_ok && r.shaders_ok) << r.diagnostics.format();
  return r;
}

std::string beside_test_textures() { return test::source_path("tests/golden/inputs/every_map.json"); }

// GLSL and HLSL of `b` on `scene` against the reference (written as `name`-*.png), and against
// each other within 1/255; the GLSL check is left in *glsl.
void expect_maps_match(const BuildResult& b, const render::Scene& scene, const std::string& name,
                       compare::RenderCheck* glsl) {
  std::string why;
  render::Renderer* renderer = testing::shared_renderer(&why);
  ASSERT_NE(renderer, nullptr) << why;
  compare::RenderCheck hlsl;
  render::RenderError error;
  ASSERT_TRUE(compare::check_against_reference(*renderer, b, Target::Glsl, scene, {}, {}, compare::kProbeTolerance,
                                               glsl, &error))
      << error.message;
  ASSERT_TRUE(compare::check_against_reference(*renderer, b, Target::Hlsl, scene, {}, {}, compare::kProbeTolerance,
                                               &hlsl, &error))
      << error.message;
  std::string base = testing::test_output_dir() + "/" + name;
  write_png(base + "-glsl.png", glsl->gpu.image, nullptr);
  write_png(base + "-reference.png", glsl->reference.srgb, nullptr);
  write_png(base + "-diff.png", compare::diff_image(glsl->gpu.image, glsl->reference.srgb, {}), nullptr);
  EXPECT_TRUE(glsl->report.pass) << glsl->report.summary();
  EXPECT_GT(glsl->report.psnr, 30.0) << glsl->report.summary();
  EXPECT_TRUE(hlsl.report.pass) << hlsl.report.summary();
  compare::CompareReport parity = compare::compare_images(hlsl.gpu.image, glsl->gpu.image, {});
  EXPECT_LE(parity.max_abs, 1) << parity.summary();
  std::printf("%s: glsl vs reference %s; hlsl vs reference %s; glsl vs hlsl max %d\n", name.c_str(),
              glsl->report.summary().c_str(), hlsl.report.summary().c_str(), parity.max_abs);
}

TEST(MapsRender, EveryMapMatchesTheReferenceAndGlslMatchesHlsl) {
  std::string why;
  render::Renderer* renderer = testing::shared_renderer(&why);
  ASSERT_NE(renderer, nullptr) << why;
  compare::RenderCheck glsl;
  expect_maps_match(build(every_map(), beside_test_textures()), sphere(), "every_map", &glsl);
  render::RenderError error;

  // The maps change the picture: the same preset without them is far from it.
  json flat = every_map();
  flat.erase("maps");
  compare::RenderCheck plain;
  ASSERT_TRUE(compare::check_against_reference(*renderer, build(flat, beside_test_textures()), Target::Glsl, sphere(),
                                               {}, {}, compare::kProbeTolerance, &plain, &error));
  EXPECT_GT(compare::compare_images(plain.gpu.image, glsl.gpu.image, {}).max_abs, 40);
}

// The same maps on the torus: uv, tangent and the vertex color the rim mask reads come from the
// mesh's vertex layout.
TEST(MapsRender, EveryMapOnTheTorusMatchesTheMeshReference) {
  compare::RenderCheck glsl;
  expect_maps_match(build(every_map(), beside_test_textures()), torus(), "every_map_torus", &glsl);
}

// The maps_all golden on the torus: nearest filtering with a uv transform, a vertex-color rim
// mask, an alpha cutout, with its mipmaps off: with them (measured from this eye, unrotated),
// the glow band's emission map at the levels lavapipe picks differs from the reference's
// trilinear blend by up to 10 levels on 0.61 % of the pixels, and with the emission map's alone
// off it passes (docs/shading-model.md "Maps": compared presets keep mipmaps off).
TEST(MapsRender, MapsAllOnTheTorusMatchesTheMeshReference) {
  std::ifstream in(test::source_path("tests/golden/inputs/maps_all.json"));
  json preset = json::parse(in);
  for (auto& [name, map] : preset["maps"].items())
    if (map.contains("texture")) map["mipmaps"] = false;
  compare::RenderCheck glsl;
  expect_maps_match(build(preset, beside_test_textures()), torus(), "maps_all_torus", &glsl);
}

TEST(MapsRender, AlphaCutoutCutsTheToonAndTheOutline) {
  std::string why;
  render::Renderer* renderer = testing::shared_renderer(&why);
  ASSERT_NE(renderer, nullptr) << why;
  fs::path dir = fs::temp_directory_path() / ("toonc-cutout-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // Opaque except a transparent cap: v < 0.35 (the sphere's top) has alpha 0.
  ImageRGBA8 img(32, 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      uint8_t* p = img.at(x, y);
      p[0] = 200, p[1] = 180, p[2] = 160, p[3] = (y + 0.5) / 32 < 0.35 ? 0 : 255;
    }
  ASSERT_TRUE(write_png((dir / "holes.png").string(), img, nullptr));
  json p = json::parse(R"({"name": "cut", "outline": {"unit": "pixels", "width": 3, "color": "#000000"},
    "maps": {"base": {"texture": "holes.png", "mipmaps": false}, "alpha": {"mode": "cutout"}}})");
  BuildResult cut = build(p, (dir / "cut.json").string());
  p["maps"].erase("alpha");
  BuildResult opaque = build(p, (dir / "cut.json").string());
  render::Scene scene = sphere();
  auto draw = [&](const BuildResult& b) {
    render::RenderInput input;
    std::string error;
    EXPECT_TRUE(make_render_input(b, Target::Glsl, &input, &error)) << error;
    render::RenderOutput out;
    render::RenderError render_error;
    EXPECT_TRUE(renderer->render(scene, input, {}, &out, &render_error)) << render_error.message;
    return out.image;
  };
  ImageRGBA8 a = draw(cut), b = draw(opaque);
  ASSERT_FALSE(a.empty());
  auto background = [&](const uint8_t* px) {
    return std::abs(px[0] - int(render::linear_to_srgb8(float(scene.background.x)))) <= 1;
  };
  // The sphere's top, in the image's upper middle: drawn when opaque, background when cut.
  int cut_pixels = 0, opaque_drawn = 0;
  for (int y = 8; y < 30; ++y) {
    cut_pixels += background(a.at(48, y)) ? 1 : 0;
    opaque_drawn += background(b.at(48, y)) ? 0 : 1;
  }
  EXPECT_GT(cut_pixels, 5);
  EXPECT_GT(opaque_drawn, 5);
  // No ink line is left around the hole: the outline pass cut the same pixels, so no black
  // pixel lies in the cut region's column above the remaining surface.
  for (int y = 0; y < 24; ++y) {
    const uint8_t* px = a.at(48, y);
    EXPECT_FALSE(px[0] < 10 && px[1] < 10 && px[2] < 10) << "outline pixel at (48, " << y << ")";
  }
  fs::remove_all(dir);
}

// The reference's texture filtering, pinned to docs/shading-model.md "Maps": sRGB decoded per
// texel before the bilinear weights, repeat wrapping, and the uv sphere's layout.
TEST(MapsReference, FiltersLikeVulkan) {
  TextureMap map;
  map.present = true;
  map.mipmaps = false;
  ImageRGBA8 img(2, 1);
  uint8_t texels[8] = {0, 0, 0, 255, 255, 255, 255, 255};
  std::copy(texels, texels + 8, img.pixels.begin());
  reference::MapImage m{true, true, &map, {img}};
  // Halfway between the two texel centres: the mean of the decoded values, not of the bytes.
  auto mid = reference::sample_map(m, 0.5, 0.5, 0);
  EXPECT_NEAR(mid[0], 0.5, 1e-12);
  // At u = 0 (a texel edge) repeat addressing blends texel 0 with texel 1 across the seam.
  EXPECT_NEAR(reference::sample_map(m, 0.0, 0.5, 0)[0], 0.5, 1e-12);
  map.repeat = false;
  EXPECT_NEAR(reference::sample_map(m, 0.0, 0.5, 0)[0], 0.0, 1e-12);
  m.srgb = false;
  map.repeat = true;
  EXPECT_NEAR(reference::sample_map(m, 0.25, 0.5, 0)[0], 0.0, 1e-12);  // a texel centre
  // The uv sphere: +X at u = 0, -Z (a quarter turn counter-clockwise seen from +Y) at u = 0.25.
  auto a = reference::sphere_uv({1, 0, 0}), b = reference::sphere_uv({0, 0, -1}), top = reference::sphere_uv({0, 1, 0});
  EXPECT_NEAR(a[0], 0.0, 1e-12);
  EXPECT_NEAR(a[1], 0.5, 1e-12);
  EXPECT_NEAR(b[0], 0.25, 1e-12);
  EXPECT_NEAR(top[1], 0.0, 1e-12);
  // ... and the procedural mesh agrees with it at a vertex.
  render::Mesh mesh = render::make_uv_sphere(1.0, 8, 4);
  const render::Vertex& v = mesh.vertices[size_t(1 * 9 + 2)];  // ring 1, segment 2
  auto uv = reference::sphere_uv({v.normal[0], v.normal[1], v.normal[2]});
  EXPECT_NEAR(uv[0], v.uv[0], 1e-6);
  EXPECT_NEAR(uv[1], v.uv[1], 1e-6);
  render::Vec3 t = reference::sphere_tangent({v.normal[0], v.normal[1], v.normal[2]});
  EXPECT_NEAR(t.x, v.tangent[0], 1e-6);
  EXPECT_NEAR(t.z, v.tangent[2], 1e-6);
}

TEST(MapsRender, VertexColorControlsNeedMeshColors) {
  render::PassInput toon;
  toon.reads_vertex_colors = true;
  render::Mesh mesh = render::make_mesh(render::MeshKind::Cube, 1);
  render::RenderError error;
  EXPECT_TRUE(render::check_vertex_colors(toon, mesh, &error));  // procedural meshes paint theirs
  mesh.has_colors = false;
  EXPECT_FALSE(render::check_vertex_colors(toon, mesh, &error));
  EXPECT_EQ(error.kind, render::RenderErrorKind::BadInput);
  EXPECT_NE(error.message.find("mesh `cube` has none"), std::string::npos) << error.message;
  toon.reads_vertex_colors = false;
  EXPECT_TRUE(render::check_vertex_colors(toon, mesh, &error));
}

}  // namespace
}  // namespace toonc
