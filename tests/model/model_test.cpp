// Real models nobody here wrote (Debian's assimp-testmodels: the textured Collada duck, Blender's
// Suzanne, the glTF boxes, an OBJ cube with vertex colors): loading into the vertex layout, the
// GPU renders of them against the CPU mesh reference, GLSL against HLSL, bad model files, and
// smoothed outline normals (the `smooth-normals` command and the closed hull on the cube).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "compare/render_check.h"
#include "model/model.h"
#include "render/preset_input.h"
#include "render/render_test_util.h"
#include "test_support.h"

namespace toonc {
namespace {

namespace fs = std::filesystem;

// A file of the assimp-testmodels package; a missing package is a failure that says how to get
// it, never a skip.
std::string test_model(const std::string& relative) {
  const std::string path = "/usr/share/assimp/models/" + relative;
  if (!fs::exists(path))
    ADD_FAILURE() << "missing " << path
                  << ": the Debian package assimp-testmodels is not installed (bash scripts/install-deps.sh)";
  return path;
}

std::string out_path(const std::string& name) { return testing::test_output_dir() + "/" + name; }

model::Model load(const std::string& relative) {
  model::Model m;
  std::string error;
  EXPECT_TRUE(model::load_model(test_model(relative), &m, &error)) << error;
  return m;
}

double max_radius(const render::Mesh& mesh) {
  double r = 0;
  for (const auto& v : mesh.vertices)
    r = std::max(r, std::sqrt(double(v.position[0]) * v.position[0] + double(v.position[1]) * v.position[1] +
                              double(v.position[2]) * v.position[2]));
  return r;
}

void expect_unit(const float* v, const char* what) {
  double len = std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2]);
  EXPECT_NEAR(len, 1.0, 1e-3) << what;
}

TEST(ModelLoad, TexturedColladaDuck) {
  model::Model duck = load("Collada/duck.dae");
  EXPECT_GT(duck.info.triangles, 4000u) << model::describe(duck);
  EXPECT_TRUE(duck.info.had_uvs);
  EXPECT_FALSE(duck.info.had_tangents);  // Collada gives none: generated
  EXPECT_NEAR(max_radius(duck.mesh), 1.0, 1e-4);  // fitted into the unit sphere
  ASSERT_FALSE(duck.base_texture.image.empty()) << duck.base_texture.problem;
  EXPECT_EQ(fs::path(duck.base_texture.resolved).filename(), "duckCM.tga");
  EXPECT_EQ(duck.base_texture.image.width, 512);
  for (const auto& v : duck.mesh.vertices) {
    expect_unit(v.normal, "normal");
    expect_unit(v.tangent, "tangent");
    expect_unit(v.smooth_normal, "smooth normal");
    ASSERT_TRUE(v.tangent[3] == 1 || v.tangent[3] == -1);
    // tangent perpendicular to the normal
    EXPECT_NEAR(v.normal[0] * v.tangent[0] + v.normal[1] * v.tangent[1] + v.normal[2] * v.tangent[2], 0, 1e-3);
  }
  std::set<std::pair<float, float>> uvs;
  for (const auto& v : duck.mesh.vertices) uvs.insert({v.uv[0], v.uv[1]});
  EXPECT_GT(uvs.size(), 1000u);  // real texture coordinates, not a constant
}

TEST(ModelLoad, BlenderSuzanneAndGltfBoxes) {
  model::Model suzanne = load("BLEND/Suzanne_248.blend");
  EXPECT_GE(suzanne.info.triangles, 968u) << model::describe(suzanne);
  model::Model box = load("glTF2/BoxTextured-glTF/BoxTextured.gltf");
  EXPECT_EQ(box.info.triangles, 12u) << model::describe(box);
  EXPECT_TRUE(box.info.had_uvs);
  ASSERT_FALSE(box.base_texture.image.empty()) << box.base_texture.problem;
  EXPECT_EQ(fs::path(box.base_texture.resolved).filename(), "CesiumLogoFlat.png");
  // The box's hard edges: at a corner the three face normals differ and the smoothed normal is
  // their average, the diagonal.
  for (const auto& v : box.mesh.vertices)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(std::fabs(v.smooth_normal[k]), 1 / std::sqrt(3.0), 1e-4);
}

TEST(ModelLoad, ObjVertexColors) {
  model::Model cube = load("OBJ/cube_with_vertexcolors.obj");
  EXPECT_TRUE(cube.mesh.has_colors) << model::describe(cube);
  bool colored = false;
  for (const auto& v : cube.mesh.vertices) colored |= v.color[0] != v.color[1] || v.color[1] != v.color[2];
  EXPECT_TRUE(colored);
}

TEST(ModelLoad, BadFilesAreClearErrorsNamingTheFile) {
  model::Model m;
  std::string error;
  EXPECT_FALSE(model::load_model("no/such/model.dae", &m, &error));
  EXPECT_NE(error.find("no/such/model.dae: cannot load model"), std::string::npos) << error;
  const std::string broken = out_path("broken.gltf");
  std::ofstream(broken) << "{ \"asset\": { \"version\": \"2.0\" }, \"meshes\": [ { \"primitives\": 7 } ] ";
  EXPECT_FALSE(model::load_model(broken, &m, &error));
  EXPECT_NE(error.find(broken + ": cannot load model"), std::string::npos) << error;

  std::string out, err;
  int code = test::run_cli("render " + test::source_path("style_presets/study.json") + " -o " + out_path("x.png") +
                               " --size 16 --model " + broken,
                           &out, &err);
  EXPECT_EQ(code, 3) << err;
  EXPECT_NE(err.find(broken + ": cannot load model"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out_path("x.png")));
}

// ---- renders ----------------------------------------------------------------------------------

BuildResult build_preset(const std::string& preset_json_or_path) {
  BuildOptions options;
  options.targets = {Target::Glsl, Target::Hlsl};
  BuildResult build = preset_json_or_path.front() == '{'
                          ? compile_preset_text(preset_json_or_path, "inline.json", options)
                          : compile_preset_file(preset_json_or_path, options);
  EXPECT_TRUE(build.shaders_ok) << build.diagnostics.format();
  return build;
}

render::Scene model_scene(const std::string& relative, int size) {
  render::Scene scene = render::make_sphere_scene(size);
  scene.camera.eye = {1.6, 1.2, 3.4};
  auto m = std::make_shared<model::Model>(load(relative));
  scene.objects[0].model = std::shared_ptr<const render::Mesh>(m, &m->mesh);
  scene.objects[0].model_path = relative;
  return scene;
}

struct ModelCase {
  const char* file;
  const char* preset;
};

class ModelRender : public ::testing::TestWithParam<ModelCase> {};

// "duck_anime_cel": the test's name and its renders' file names.
std::string model_case_name(const ModelCase& c) {
  return fs::path(c.file).stem().string() + "_" + fs::path(c.preset).stem().string();
}

// Both languages against the mesh reference (written to `name`-glsl.png and -reference.png),
// then against each other: within 1/255, the issue's bar for the two languages on one model.
void expect_glsl_and_hlsl_match_the_reference(const BuildResult& build, const render::Scene& scene,
                                              const std::string& name, compare::RenderCheck checks[2]) {
  std::string why;
  render::Renderer* renderer = testing::shared_renderer(&why);
  ASSERT_NE(renderer, nullptr) << why;
  int i = 0;
  for (Target t : {Target::Glsl, Target::Hlsl}) {
    render::RenderError error;
    ASSERT_TRUE(compare::check_against_reference(*renderer, build, t, scene, {}, {}, compare::kProbeTolerance,
                                                 &checks[i], &error))
        << error.message;
    const std::string base = out_path(name + "-" + target_name(t));
    write_png(base + ".png", checks[i].gpu.image, nullptr);
    write_png(base + "-reference.png", checks[i].reference.srgb, nullptr);
    EXPECT_TRUE(checks[i].report.pass) << name << " " << target_name(t) << ": " << checks[i].report.summary();
    EXPECT_GT(checks[i].report.psnr, 30.0) << checks[i].report.summary();
    std::printf("%s %s: %s; reference %.0f ms\n", name.c_str(), target_name(t), checks[i].report.summary().c_str(),
                checks[i].reference.ms);
    ++i;
  }
  compare::CompareReport r = compare::compare_images(checks[1].gpu.image, checks[0].gpu.image, {});
  EXPECT_LE(r.max_abs, 1) << "GLSL and HLSL renders of " << name << " differ: " << r.summary();
  std::printf("%s glsl vs hlsl: %s\n", name.c_str(), r.summary().c_str());
  // The model covers a real part of the picture (not an empty frame that trivially matches).
  size_t surface = 0;
  for (const auto& p : checks[0].reference.info) surface += p.region == reference::Region::Surface;
  EXPECT_GT(surface, size_t(scene.width) * scene.height / 10);
}

TEST_P(ModelRender, GlslAndHlslMatchTheMeshReferenceAndEachOther) {
  const ModelCase& c = GetParam();
  BuildResult build = build_preset(test::source_path(c.preset));
  compare::RenderCheck checks[2];
  expect_glsl_and_hlsl_match_the_reference(build, model_scene(c.file, 80), model_case_name(c), checks);
}

// Toon presets, and the hatch layer (layered and folded, with received shadows) on the mesh
// reference: the ink at each fragment the toon pass kept, from its interpolated normal.
INSTANTIATE_TEST_SUITE_P(AssimpTestModels, ModelRender,
                         ::testing::Values(ModelCase{"Collada/duck.dae", "style_presets/anime_cel.json"},
                                           ModelCase{"BLEND/Suzanne_248.blend", "style_presets/study_step.json"},
                                           ModelCase{"glTF2/BoxTextured-glTF/BoxTextured.gltf",
                                                     "style_presets/pastel_soft.json"},
                                           ModelCase{"Collada/duck.dae", "style_presets/comic_ink.json"},
                                           ModelCase{"BLEND/Suzanne_248.blend", "style_presets/study_hatch.json"},
                                           ModelCase{"BLEND/Suzanne_248.blend",
                                                     "tests/golden/inputs/hatch_folded.json"}),
                         [](const ::testing::TestParamInfo<ModelCase>& info) { return model_case_name(info.param); });

// The comparison sees the ink: Suzanne drawn with hatch_layered against the reference of the
// same preset without its hatching layer fails.
TEST(ModelHatch, AReferenceWithoutTheInkFailsTheComparison) {
  std::string why;
  render::Renderer* renderer = testing::shared_renderer(&why);
  ASSERT_NE(renderer, nullptr) << why;
  const BuildResult build = build_preset(test::source_path("tests/golden/inputs/hatch_layered.json"));
  const render::Scene scene = model_scene("BLEND/Suzanne_248.blend", 80);
  render::RenderInput input;
  std::string error;
  ASSERT_TRUE(render::make_render_input(build, Target::Glsl, &input, &error)) << error;
  compare::RenderCheck check;
  render::RenderError render_error;
  ASSERT_TRUE(renderer->render(scene, input, {}, &check.gpu, &render_error)) << render_error.message;
  StyleModel no_ink = build.style;
  no_ink.hatching.enabled = false;
  ASSERT_TRUE(compare::check_output_against_reference(no_ink, scene, {}, {}, compare::kProbeTolerance, &check,
                                                      &render_error))
      << render_error.message;
  EXPECT_FALSE(check.report.pass) << check.report.summary();
  std::printf("Suzanne hatch_layered against a reference without ink: %s\n", check.report.summary().c_str());
}

// ---- texture maps on models ---------------------------------------------------------------------

// painted_cel (style_presets/painted_cel.json: base, shade and control maps, a shading shift and
// a specular mask; 64-texel maps without mipmaps, docs/shading-model.md "Maps" says why) written
// into its own folder with its textures and the ridged normal map of tests/golden/inputs.
// `base`, when given, replaces its base map: a model's own texture as the preset's base map
// (`--model` leaves the base map to the preset, docs/models.md); `maps_patch` is merged into its
// `maps` section (RFC 7386).
std::string painted_cel_in(const std::string& folder, const ImageRGBA8* base,
                           const nlohmann::json& maps_patch = nlohmann::json::object()) {
  const fs::path dir = out_path(folder);
  fs::create_directories(dir / "textures");
  for (const char* name :
       {"style_presets/textures/painted_cel_base.png", "style_presets/textures/painted_cel_shade.png",
        "style_presets/textures/painted_cel_control.png", "tests/golden/inputs/textures/ridges_normal.png"})
    fs::copy_file(test::source_path(name), dir / "textures" / fs::path(name).filename(),
                  fs::copy_options::overwrite_existing);
  std::ifstream in(test::source_path("style_presets/painted_cel.json"));
  nlohmann::json preset = nlohmann::json::parse(in);
  preset.erase("$schema");
  if (base) {
    EXPECT_TRUE(write_png((dir / "textures" / "own_base.png").string(), *base, nullptr));
    preset["maps"]["base"]["texture"] = "textures/own_base.png";
  }
  preset["maps"].merge_patch(maps_patch);
  const fs::path path = dir / "painted_cel.json";
  std::ofstream(path) << preset.dump(2);
  return path.string();
}

enum class MapsLook { PaintedCel, OwnTexture, NormalMap };

struct ModelMapsCase {
  const char* file;
  MapsLook look;
};

std::string maps_case_name(const ModelMapsCase& c) {
  const char* look[] = {"painted_cel", "own_texture", "normal_map"};
  return fs::path(c.file).stem().string() + "_" + look[int(c.look)];
}

class ModelMapsRender : public ::testing::TestWithParam<ModelMapsCase> {};

// The mesh reference samples the maps as the shaders do: uv, tangent (with its handedness) and
// color interpolated perspective-correctly, the level of detail from the quad on the fragment's
// own triangle. PaintedCel: painted_cel's maps on the model's uv layout; OwnTexture: the model's
// own base texture (the duck's 512 px TGA, the box's PNG, minified); NormalMap: painted_cel with
// a ridged normal map at strength 0.6 on the model's tangents (generated for both: neither file
// has any; flipping their w in the reference fails this comparison: PSNR 27 and 22 dB).
TEST_P(ModelMapsRender, GlslAndHlslMatchTheMeshReferenceAndEachOther) {
  const ModelMapsCase& c = GetParam();
  const std::string name = maps_case_name(c);
  model::Model m = load(c.file);
  ASSERT_FALSE(m.base_texture.image.empty()) << m.base_texture.problem;
  const nlohmann::json normal_map = {
      {"normal", {{"texture", "textures/ridges_normal.png"}, {"strength", 0.6}, {"mipmaps", false}}}};
  const ImageRGBA8* base = c.look == MapsLook::OwnTexture ? &m.base_texture.image : nullptr;
  BuildResult build =
      build_preset(painted_cel_in(name, base, c.look == MapsLook::NormalMap ? normal_map : nlohmann::json::object()));
  compare::RenderCheck checks[2];
  expect_glsl_and_hlsl_match_the_reference(build, model_scene(c.file, 80), "maps-" + name, checks);
}

constexpr const char* kDuck = "Collada/duck.dae";
constexpr const char* kBox = "glTF2/BoxTextured-glTF/BoxTextured.gltf";

INSTANTIATE_TEST_SUITE_P(AssimpTestModels, ModelMapsRender,
                         ::testing::Values(ModelMapsCase{kDuck, MapsLook::PaintedCel},
                                           ModelMapsCase{kDuck, MapsLook::OwnTexture},
                                           ModelMapsCase{kDuck, MapsLook::NormalMap},
                                           ModelMapsCase{kBox, MapsLook::OwnTexture},
                                           ModelMapsCase{kBox, MapsLook::NormalMap}),
                         [](const ::testing::TestParamInfo<ModelMapsCase>& info) {
                           return maps_case_name(info.param);
                         });

// The comparison can fail: the duck drawn with its own texture against references whose base map
// is shifted by a tenth of the texture, or is another image.
TEST(ModelMaps, AWrongBaseMapFailsTheComparison) {
  std::string why;
  render::Renderer* renderer = testing::shared_renderer(&why);
  ASSERT_NE(renderer, nullptr) << why;
  model::Model duck = load("Collada/duck.dae");
  const ImageRGBA8& own = duck.base_texture.image;
  ASSERT_FALSE(own.empty()) << duck.base_texture.problem;
  const render::Scene scene = model_scene("Collada/duck.dae", 80);
  render::RenderInput input;
  std::string error;
  const BuildResult right = build_preset(painted_cel_in("wrong_map_right", &own));
  ASSERT_TRUE(render::make_render_input(right, Target::Glsl, &input, &error)) << error;
  compare::RenderCheck gpu;
  render::RenderError render_error;
  ASSERT_TRUE(renderer->render(scene, input, {}, &gpu.gpu, &render_error)) << render_error.message;
  const std::pair<const char*, BuildResult> wrong[] = {
      {"offset", build_preset(painted_cel_in("wrong_map_offset", &own, {{"base", {{"offset_u", 0.1}}}}))},
      {"other image", build_preset(painted_cel_in("wrong_map_other", nullptr))}};
  for (const auto& [what, build] : wrong) {
    compare::RenderCheck check = gpu;
    ASSERT_TRUE(compare::check_output_against_reference(build.style, scene, {}, {}, compare::kProbeTolerance, &check,
                                                        &render_error))
        << render_error.message;
    EXPECT_FALSE(check.report.pass) << what << ": " << check.report.summary();
    std::printf("duck against a reference with the base map's %s: %s\n", what, check.report.summary().c_str());
  }
}

// maps.alpha "cutout" on the glTF box and the duck: a checker of holes in the base map's alpha
// (rows 8..23 of 32). The toon and the outline pass each discard by their own uv, and what a hole
// shows (the hull's inside, the background) matches in both languages; the cut really changes
// the picture.
TEST(ModelMaps, AlphaCutoutMatchesTheMeshReference) {
  ImageRGBA8 holes(32, 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      uint8_t* p = holes.at(x, y);
      const bool hole = y >= 8 && y < 24 && (x / 4 + y / 4) % 2 == 0;
      p[0] = 200, p[1] = 180, p[2] = 160, p[3] = hole ? 0 : 255;
    }
  const nlohmann::json cut = {{"alpha", {{"mode", "cutout"}}}};
  for (const char* file : {"glTF2/BoxTextured-glTF/BoxTextured.gltf", "Collada/duck.dae"}) {
    const std::string name = "cutout-" + fs::path(file).stem().string();
    const render::Scene scene = model_scene(file, 80);
    compare::RenderCheck checks[2], opaque[2];
    expect_glsl_and_hlsl_match_the_reference(build_preset(painted_cel_in(name, &holes, cut)), scene, name, checks);
    expect_glsl_and_hlsl_match_the_reference(build_preset(painted_cel_in(name + "-opaque", &holes)), scene,
                                             name + "-opaque", opaque);
    compare::CompareReport change = compare::compare_images(checks[0].gpu.image, opaque[0].gpu.image, {});
    EXPECT_FALSE(change.pass) << file << ": the cutout changed nothing: " << change.summary();
  }
}

// The commands: `render --model --compare` on the mesh reference, `sheet --model` one more cell.
TEST(ModelCli, RenderCompareAndSheetOnTheDuck) {
  const std::string duck = test_model("Collada/duck.dae");
  std::string out, err;
  EXPECT_EQ(test::run_cli("--json render " + test::source_path("style_presets/flat_minimal.json") + " --model " + duck +
                              " --size 48 --eye 1.6 1.2 3.4 --compare -o " + out_path("duck_cli.png"),
                          &out, &err),
            0)
      << err << out;
  auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["model"]["triangles"], 4212);
  EXPECT_TRUE(j["compare"]["pass"].get<bool>());
  ASSERT_EQ(test::run_cli("sheet " + test::source_path("style_presets/flat_minimal.json") + " --size 32 --aa 1 --model " +
                              duck + " -o " + out_path("sheet_model.png"),
                          &out, &err),
            0)
      << err;
  ImageRGBA8 sheet;
  std::string error;
  ASSERT_TRUE(read_png(out_path("sheet_model.png"), &sheet, &error)) << error;
  EXPECT_GE(sheet.width, 3 * 32);  // sphere, cube, duck
  EXPECT_EQ(test::run_cli("render " + test::source_path("style_presets/flat_minimal.json") + " --model " + duck +
                              " --scene objects -o " + out_path("x.png"),
                          &out, &err),
            2);  // --model replaces the sphere scene's sphere only
}

// `render --model --compare` with a preset that reads texture maps, in both languages.
TEST(ModelCli, RenderCompareWithMapsOnTheDuck) {
  const std::string duck = test_model("Collada/duck.dae");
  for (const char* target : {"glsl", "hlsl"}) {
    std::string out, err;
    const std::string preset = test::source_path("style_presets/painted_cel.json");
    const std::string png = out_path(std::string("duck_maps_cli-") + target + ".png");
    const std::string args = std::string(" --target ") + target + " --model " + duck +
                             " --size 80 --eye 1.6 1.2 3.4 --compare -o " + png;
    EXPECT_EQ(test::run_cli("--json render " + preset + args, &out, &err), 0)
        << target << ": " << err << out;
    auto j = nlohmann::json::parse(out, nullptr, false);
    ASSERT_FALSE(j.is_discarded()) << out;
    EXPECT_TRUE(j["compare"]["pass"].get<bool>()) << target << ": " << j["compare"].dump();
  }
}

// Mean red minus mean blue over the pixels that are not the background: the duck's yellow
// texture shows as a large positive value, flat_minimal's grey as about 0.
double red_over_blue(const ImageRGBA8& img) {
  const uint8_t* bg = img.at(0, 0);
  double sum = 0;
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const uint8_t* p = img.at(x, y);
      if (std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) < 6) continue;
      sum += double(p[0]) - double(p[2]);
      ++n;
    }
  return n ? sum / n : 0;
}

// `render --model` draws the model's own base texture as the base map (the reference samples the
// same), and --preset-base-map keeps the preset's colors instead; the sheet's model cell too.
TEST(ModelCli, TheModelIsDrawnInItsOwnTexture) {
  const std::string duck = test_model("Collada/duck.dae");
  const std::string preset = test::source_path("style_presets/flat_minimal.json");
  const std::string args = " --model " + duck + " --size 64 --eye 1.6 1.2 3.4 --compare -o ";
  std::string out, err, error;
  ASSERT_EQ(test::run_cli("render " + preset + args + out_path("duck_own.png"), &out, &err), 0) << err << out;
  ASSERT_EQ(test::run_cli("render " + preset + args + out_path("duck_preset.png") + " --preset-base-map", &out, &err), 0)
      << err << out;
  ImageRGBA8 own, plain;
  ASSERT_TRUE(read_png(out_path("duck_own.png"), &own, &error)) << error;
  ASSERT_TRUE(read_png(out_path("duck_preset.png"), &plain, &error)) << error;
  EXPECT_GT(red_over_blue(own), 60) << "the duck's yellow texture is not drawn";
  EXPECT_LT(std::abs(red_over_blue(plain)), 20) << "--preset-base-map still drew the model's texture";
  ASSERT_EQ(test::run_cli("sheet " + preset + " --size 48 --aa 1 --model " + duck + " -o " + out_path("sheet_own.png"),
                          &out, &err),
            0)
      << err;
  ImageRGBA8 sheet;
  ASSERT_TRUE(read_png(out_path("sheet_own.png"), &sheet, &error)) << error;
  ImageRGBA8 duck_cell(48, 48);  // the third cell: sphere, cube, then the model
  const int cell_x = sheet.width - 48 - 2, cell_y = sheet.height - 48 - 2;
  for (int y = 0; y < 48; ++y) std::copy(sheet.at(cell_x, cell_y + y), sheet.at(cell_x, cell_y + y) + 48 * 4, duck_cell.at(0, y));
  EXPECT_GT(red_over_blue(duck_cell), 60) << "the sheet's duck cell does not show the duck's texture";
}

// ---- smoothed outline normals -----------------------------------------------------------------

std::string outline_preset(const char* normals) {
  return std::string(R"({"name": "hull", "base_color": "#c0c0c0", "shade_color": "#606060",
    "diffuse": {"mode": "step", "threshold": 0.5},
    "outline": {"unit": "pixels", "width": 3, "color": "#ff0000", "normals": ")") +
         normals + R"("}})";
}

// Background pixels that touch (8-neighbourhood) a pixel of the object itself: holes between the
// object and its hull, which a closed hull never leaves.
int background_touching_object(const ImageRGBA8& img, const uint8_t background[3]) {
  auto is = [&](int x, int y, const uint8_t c[3]) {
    const uint8_t* p = img.at(x, y);
    return std::abs(p[0] - c[0]) <= 2 && std::abs(p[1] - c[1]) <= 2 && std::abs(p[2] - c[2]) <= 2;
  };
  const uint8_t red[3] = {255, 0, 0};
  auto object = [&](int x, int y) { return !is(x, y, background) && !is(x, y, red) && img.at(x, y)[0] < 250; };
  int count = 0;
  for (int y = 1; y + 1 < img.height; ++y)
    for (int x = 1; x + 1 < img.width; ++x) {
      if (!is(x, y, background)) continue;
      bool touches = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) touches |= object(x + dx, y + dy);
      count += touches;
    }
  return count;
}

ImageRGBA8 render_cube(const char* normals, Target target) {
  std::string why;
  render::Renderer* renderer = testing::shared_renderer(&why);
  if (!renderer) throw std::runtime_error(why);
  BuildResult build = build_preset(outline_preset(normals));
  render::Scene scene = render::make_sphere_scene(96);
  scene.objects[0].mesh = render::MeshKind::Cube;
  scene.objects[0].tess = 2;
  scene.objects[0].rotate_y_degrees = 35;
  scene.camera.eye = {0, 1.8, 3.6};
  render::RenderInput input;
  std::string error;
  if (!render::make_render_input(build, target, &input, &error)) throw std::runtime_error(error);
  render::RenderOutput out;
  render::RenderError rerr;
  if (!renderer->render(scene, input, {}, &out, &rerr)) throw std::runtime_error(rerr.message);
  return out.image;
}

TEST(SmoothedOutline, CubeHullHasNoGapsAlongItsEdges) {
  const render::Vec3 bg = render::Scene{}.background;
  const uint8_t background[3] = {render::linear_to_srgb8(float(bg.x)), render::linear_to_srgb8(float(bg.y)),
                                 render::linear_to_srgb8(float(bg.z))};
  for (Target t : {Target::Glsl, Target::Hlsl}) {
    ImageRGBA8 mesh = render_cube("mesh", t), smoothed = render_cube("smoothed", t);
    write_png(out_path(std::string("cube_hull_mesh-") + target_name(t) + ".png"), mesh, nullptr);
    write_png(out_path(std::string("cube_hull_smoothed-") + target_name(t) + ".png"), smoothed, nullptr);
    // The mesh's own normals split the hull at the cube's edges (the test can fail)...
    EXPECT_GT(background_touching_object(mesh, background), 0) << target_name(t);
    // ...the averaged ones do not.
    EXPECT_EQ(background_touching_object(smoothed, background), 0) << target_name(t);
  }
}

TEST(SmoothedOutline, CubeMatchesTheMeshReference) {
  std::string why;
  render::Renderer* renderer = testing::shared_renderer(&why);
  ASSERT_NE(renderer, nullptr) << why;
  BuildResult build = build_preset(outline_preset("smoothed"));
  render::Scene scene = render::make_sphere_scene(96);
  scene.objects[0].mesh = render::MeshKind::Cube;
  scene.objects[0].tess = 2;
  scene.objects[0].rotate_y_degrees = 35;
  scene.camera.eye = {0, 1.8, 3.6};
  compare::RenderCheck check;
  render::RenderError error;
  ASSERT_TRUE(compare::check_against_reference(*renderer, build, Target::Glsl, scene, {}, {},
                                               compare::kProbeTolerance, &check, &error))
      << error.message;
  EXPECT_TRUE(check.report.pass) << check.report.summary();
}

// The emitted outline shaders read the smoothed normal from location 5 (GLSL/HLSL) and CUSTOM0
// (Godot) only when asked; "mesh" is byte-identical to a preset without the field.
TEST(SmoothedOutline, EmittedShadersReadTheAttribute) {
  BuildOptions options;
  options.targets = {Target::Godot, Target::Glsl, Target::Hlsl};
  auto text = [](const BuildResult& b, const std::string& suffix) {
    for (const auto& f : b.files)
      if (f.path.size() >= suffix.size() && f.path.compare(f.path.size() - suffix.size(), suffix.size(), suffix) == 0)
        return f.text;
    return std::string();
  };
  std::string absent = outline_preset("mesh");
  absent.replace(absent.find(", \"normals\": \"mesh\""), std::string(", \"normals\": \"mesh\"").size(), "");
  BuildResult none = compile_preset_text(absent, "inline.json", options);
  BuildResult mesh = compile_preset_text(outline_preset("mesh"), "inline.json", options);
  BuildResult smoothed = compile_preset_text(outline_preset("smoothed"), "inline.json", options);
  ASSERT_TRUE(none.shaders_ok && mesh.shaders_ok && smoothed.shaders_ok) << smoothed.diagnostics.format();
  for (const char* file : {"outline.vert", "outline.hlsl", "outline.gdshader"}) {
    EXPECT_EQ(text(none, file), text(mesh, file)) << file;
    EXPECT_EQ(text(none, file).find("smooth"), std::string::npos) << file;
  }
  EXPECT_NE(text(smoothed, "outline.vert").find("layout(location = 5) in vec3 smooth_normal;"), std::string::npos);
  EXPECT_NE(text(smoothed, "outline.hlsl").find("[[vk::location(5)]] float3 smooth_normal"), std::string::npos);
  EXPECT_NE(text(smoothed, "outline.gdshader").find("outline_smoothed_normal(CUSTOM0.xyz, NORMAL)"), std::string::npos);
}

// `toonc smooth-normals`: the glTF it writes carries TEXCOORD_2/3 (what Godot keeps as CUSTOM0),
// and reading it back gives the averaged normals, the same at every vertex of one position.
TEST(SmoothNormalsCommand, WritesTexcoord2And3ThatReadBackAsTheAveragedNormals) {
  const std::string out = out_path("box_smoothed.gltf");
  fs::remove(out);
  std::string stdout_text, err;
  ASSERT_EQ(test::run_cli("--json smooth-normals " + test_model("glTF2/BoxTextured-glTF/BoxTextured.gltf") + " -o " + out,
                          &stdout_text, &err),
            0)
      << err;
  auto report = nlohmann::json::parse(stdout_text);
  EXPECT_EQ(report["hard_edge_positions"], 8);  // the box's eight corners
  std::ifstream in(out);
  auto gltf = nlohmann::json::parse(in);
  for (const auto& mesh : gltf["meshes"])
    for (const auto& prim : mesh["primitives"])
      for (const char* attribute : {"TEXCOORD_0", "TEXCOORD_1", "TEXCOORD_2", "TEXCOORD_3"})
        EXPECT_TRUE(prim["attributes"].contains(attribute)) << attribute << " in " << prim["attributes"].dump();
  model::Model back;
  std::string error;
  ASSERT_TRUE(model::load_model(out, &back, &error)) << error;
  EXPECT_TRUE(back.info.smooth_normals_from_file) << model::describe(back);
  for (const auto& v : back.mesh.vertices) {
    expect_unit(v.smooth_normal, "smooth normal read back");
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(std::fabs(v.smooth_normal[k]), 1 / std::sqrt(3.0), 1e-4);
      // pointing outward, like the corner it sits on
      EXPECT_GT(v.smooth_normal[k] * v.position[k], 0);
    }
  }
  // Not a glTF name: a usage error; a model that does not load: exit 3 naming it.
  EXPECT_EQ(test::run_cli("smooth-normals " + test_model("Collada/duck.dae") + " -o " + out_path("duck.obj"), &stdout_text,
                          &err),
            2);
  EXPECT_EQ(test::run_cli("smooth-normals no_such.dae -o " + out, &stdout_text, &err), 3);
  EXPECT_NE(err.find("no_such.dae: cannot load model"), std::string::npos) << err;
}

}  // namespace
}  // namespace toonc
