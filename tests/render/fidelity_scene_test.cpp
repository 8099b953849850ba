// Stiff cases of issue 16, classes 3 to 7: the reference against the camera's near and far
// planes, bad scene and light values (positioned in scene files, usage errors on the CLI),
// --diff / --reference-out with edge presets, and --tess ranges per mesh.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "compare/compare.h"
#include "image/image.h"
#include "reference/reference.h"
#include "render/scene.h"
#include "render_test_util.h"
#include "test_support.h"

namespace toonc {
namespace {

std::string out_path(const std::string& name) { return testing::test_output_dir() + "/" + name; }

std::string write_scene(const std::string& name, const std::string& text) {
  std::string path = out_path(name);
  std::ofstream(path) << text;
  return path;
}

std::string study() { return test::source_path("style_presets/study.json"); }

// ---- class 4: near and far planes ----

StyleModel plain_style() {
  StyleModel s;
  s.diffuse.mode = BandMode::Step;
  s.outline.enabled = true;
  s.outline.unit = OutlineUnit::Model;
  s.outline.width = 0.04;
  return s;
}

TEST(NearFar, ReferenceRefusesASphereCrossingTheNearPlane) {
  render::Scene scene = render::make_sphere_scene(16);
  scene.camera.eye = {0, 0, 1.05};  // 0.05 from the surface, near 0.1
  reference::ReferenceImage ref;
  std::string error;
  EXPECT_FALSE(reference::render_reference(plain_style(), scene, {}, &ref, &error));
  EXPECT_NE(error.find("near plane"), std::string::npos) << error;
  // The outline hull counts: radius 1.04 at 1.12 from the eye reaches 0.08 < near 0.1.
  scene.camera.eye = {0, 0, 1.12};
  EXPECT_FALSE(reference::render_reference(plain_style(), scene, {}, &ref, &error));
  scene.camera.eye = {0, 0, 1.2};
  EXPECT_TRUE(reference::render_reference(plain_style(), scene, {}, &ref, &error)) << error;
}

TEST(NearFar, ReferenceRefusesASphereBeyondTheFarPlane) {
  render::Scene scene = render::make_sphere_scene(16);
  scene.camera.far_z = 3.5;  // the sphere spans 3..5 from the eye
  reference::ReferenceImage ref;
  std::string error;
  EXPECT_FALSE(reference::render_reference(plain_style(), scene, {}, &ref, &error));
  EXPECT_NE(error.find("far plane"), std::string::npos) << error;
  scene.camera.far_z = 6;
  EXPECT_TRUE(reference::render_reference(plain_style(), scene, {}, &ref, &error)) << error;
}

TEST(NearFar, CompareOnAClippedSceneExitsTwo) {
  std::string out, err;
  EXPECT_EQ(test::run_cli("render " + study() + " -o " + out_path("nearfar.png") + " --size 16 --eye 0 0 1.05 --compare",
                          &out, &err),
            2)
      << out << err;
  EXPECT_NE(err.find("near plane"), std::string::npos) << err;
}

// ---- class 5: bad scene and light values ----

// Each bad value: the scene file's error is positioned at the value; the matching flag (where
// there is one) is a usage error.
struct BadValue {
  const char* name;
  const char* scene;      // a scene file
  const char* line_col;   // where the error must point
  const char* message;    // part of the message
};

class BadSceneValue : public ::testing::TestWithParam<BadValue> {};

TEST_P(BadSceneValue, IsAPositionedError) {
  const BadValue& b = GetParam();
  render::Scene scene;
  std::string error;
  EXPECT_FALSE(render::parse_scene_json(b.scene, "bad.json", render::make_sphere_scene(8), &scene, &error));
  EXPECT_NE(error.find(std::string("bad.json:") + b.line_col + ": error: "), std::string::npos) << error;
  EXPECT_NE(error.find(b.message), std::string::npos) << error;
  // The CLI: exit 3 with the same positioned message.
  std::string path = write_scene(std::string("bad-") + b.name + ".json", b.scene), out, err;
  EXPECT_EQ(test::run_cli("render " + study() + " -o " + out_path("bad.png") + " --scene " + path, &out, &err), 3)
      << err;
  EXPECT_NE(err.find(path + ":" + b.line_col + ": error: "), std::string::npos) << err;
}

INSTANTIATE_TEST_SUITE_P(
    StiffCases, BadSceneValue,
    ::testing::Values(
        BadValue{"range_negative", "{\"lights\": [{}, {\"type\": \"point\",\n \"range\": -5}]}", "2:11", "`range` must be greater than 0"},
        BadValue{"range_zero", "{\"lights\": [{\"type\": \"point\", \"range\": 0}]}", "1:40", "`range` must be greater than 0"},
        BadValue{"near_above_far", "{\"camera\": {\"near\": 10, \"far\": 5}}", "1:32", "`far` must be finite and greater than `near`"},
        BadValue{"near_zero", "{\"camera\": {\"near\": 0}}", "1:21", "`near` must be greater than 0"},
        BadValue{"scale_zero", "{\"objects\": [{\"scale\": 0}]}", "1:24", "`scale` must be greater than 0"},
        BadValue{"fov_too_wide", "{\"camera\": {\"fov_y\": 175}}", "1:22", "between 1 and 170"},
        BadValue{"color_overflow", "{\"lights\": [{\"color\": [1e39, 1, 1]}]}", "1:23", "between 0 and 65504"},
        BadValue{"color_negative", "{\"lights\": [{\"color\": [1, -1, 1]}]}", "1:23", "between 0 and 65504"},
        BadValue{"direction_zero", "{\"lights\": [{\"direction\": [0, 0, 0]}]}", "1:27", "non-zero"},
        BadValue{"eye_on_target", "{\"camera\": {\"eye\": [0, 0, 0]}}", "1:20", "must differ from its `target`"},
        BadValue{"icosphere_level_8", "{\"objects\": [{\"mesh\": \"icosphere\", \"tess\": 8}]}", "1:44", "between 0 and 7"},
        BadValue{"uvsphere_tess_2", "{\"objects\": [{\"tess\": 2}]}", "1:23", "between 3 and 4096"},
        BadValue{"tess_not_integer", "{\"objects\": [{\"tess\": 2.5}]}", "1:23", "must be an integer"}),
    [](const ::testing::TestParamInfo<BadValue>& info) { return std::string(info.param.name); });

// The same rules on the CLI's flags: usage errors (exit 2) naming the flag.
TEST(BadSceneValue, FlagsAreUsageErrors) {
  struct Flag {
    const char* args;
    const char* flag;
  };
  for (const Flag& f : {Flag{"--point-light 1,1,1,1,1,1,-5", "--point-light"}, Flag{"--point-light 1,1,1,1,1,1,0", "--point-light"},
                        Flag{"--light-color 1e39 1 1", "--light-color"}, Flag{"--light-color 1 -1 1", "--light-color"},
                        Flag{"--light-dir 0 0 0", "--light-dir"}, Flag{"--eye 0 0 0", "--eye"},
                        Flag{"--point-light nan,1,1,1,1,1,2", "--point-light"}}) {
    std::string out, err;
    EXPECT_EQ(test::run_cli("render " + study() + " -o " + out_path("flag.png") + " --size 8 " + f.args, &out, &err), 2)
        << f.args << ": " << err;
    EXPECT_NE(err.find(std::string("toonc: error: ") + f.flag + ": "), std::string::npos) << f.args << ": " << err;
  }
}

// ---- class 7: --tess ranges per mesh ----

TEST(TessRange, EachMeshHasItsRange) {
  EXPECT_EQ(render::tess_range(render::MeshKind::IcoSphere).min, 0);
  EXPECT_EQ(render::tess_range(render::MeshKind::IcoSphere).max, 7);
  // Level 0 is the icosahedron itself: 20 faces.
  EXPECT_EQ(render::make_mesh(render::MeshKind::IcoSphere, 0).indices.size(), 60u);
  EXPECT_TRUE(render::check_tess(render::MeshKind::IcoSphere, 0).empty());
  EXPECT_FALSE(render::check_tess(render::MeshKind::IcoSphere, 4096).empty());
  EXPECT_FALSE(render::check_tess(render::MeshKind::UvSphere, 2).empty());
  EXPECT_FALSE(render::check_tess(render::MeshKind::Cube, 0).empty());
}

TEST(TessRange, CliRefusesOutOfRangeAndReachesLevelZero) {
  std::string out, err;
  EXPECT_EQ(test::run_cli("render " + study() + " -o " + out_path("ico0.png") + " --size 16 --mesh icosphere --tess 0",
                          &out, &err),
            0)
      << err;
  EXPECT_EQ(test::run_cli("render " + study() + " -o " + out_path("ico.png") + " --size 16 --mesh icosphere --tess 4096",
                          &out, &err),
            2);
  EXPECT_NE(err.find("--tess: `tess` of mesh `icosphere` must be between 0 and 7, got 4096"), std::string::npos) << err;
  EXPECT_EQ(test::run_cli("render " + study() + " -o " + out_path("uv.png") + " --size 16 --tess 2", &out, &err), 2);
  EXPECT_EQ(test::run_cli("render " + study() + " -o " + out_path("cube.png") + " --size 16 --mesh cube --tess 300",
                          &out, &err),
            2);
  // Without --tess an icosphere gets a level in its range.
  EXPECT_EQ(test::run_cli("render " + study() + " -o " + out_path("ico5.png") + " --size 16 --mesh icosphere", &out, &err),
            0)
      << err;
}

// ---- class 6: --diff and --reference-out with an edge preset ----

// Renders study_edges with --compare and --reference-out (and --diff), checks the exit code and
// reads the picture and its reference back.
void render_edges_with_reference(const std::string& scene_args, const std::string& name, bool with_diff) {
  std::string png = out_path(name + "-gpu.png"), ref = out_path(name + "-ref.png"), diff = out_path(name + "-diff.png");
  std::filesystem::remove(ref);
  std::filesystem::remove(diff);
  std::string out, err;
  EXPECT_EQ(test::run_cli("render " + test::source_path("style_presets/study_edges.json") + " -o " + png + " " +
                              scene_args + " --compare --reference-out " + ref + (with_diff ? " --diff " + diff : ""),
                          &out, &err),
            0)
      << out << err;
  ImageRGBA8 gpu, reference;
  std::string error;
  ASSERT_TRUE(read_png(png, &gpu, &error)) << error;
  ASSERT_TRUE(read_png(ref, &reference, &error)) << error;
  if (with_diff) EXPECT_TRUE(std::filesystem::exists(diff));
  // The reference is the edge picture's (its lines are in both; the toon-only reference had
  // none): the picture matches it.
  compare::CompareReport r = compare::compare_images(gpu, reference, {});
  EXPECT_TRUE(r.pass) << r.summary();
}

// Off the sphere scene: the reference lines over the G-buffer color (this exited 1 before).
TEST(EdgeReferenceOut, OffTheSphereSceneWritesTheEdgeReference) {
  render_edges_with_reference("--scene edges --size 48", "edge-ref", true);
}

// On the sphere: the reference lines over the CPU toon reference.
TEST(EdgeReferenceOut, OnTheSphereTheReferenceHasTheLines) {
  render_edges_with_reference("--size 64", "edge-sphere", false);
}

}  // namespace
}  // namespace toonc
