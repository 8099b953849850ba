// examples/godot/: its text files parse as Godot 4 text resources, and after a build of the
// materials it uses (into a temporary copy of the project) every resource path they reference
// exists. Also the Godot text reader itself, on good and broken input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>

#include "pipeline/output_writer.h"
#include "pipeline/pipeline.h"
#include "godot_text/godot_text_resource.h"
#include "test_support.h"

namespace toonc {
namespace {

namespace fs = std::filesystem;
namespace ge = toonc::godot_engine;

// The bundled presets: style_presets/*.json except the JSON Schemas that sit beside them.
std::vector<std::string> presets() {
  std::vector<std::string> out;
  for (const auto& p : test::bundled_presets())
    if (!p.ends_with(".schema.json")) out.push_back(p);
  return out;
}

ge::TextResource parse_ok(const std::string& text, const std::string& path) {
  ge::TextResource res;
  Diagnostics d;
  EXPECT_TRUE(ge::parse_text_resource(text, path, &res, &d)) << d.format();
  return res;
}

std::string errors_of(const std::string& text, bool structure = true) {
  ge::TextResource res;
  Diagnostics d;
  if (ge::parse_text_resource(text, "x.tscn", &res, &d) && structure) ge::check_scene_or_resource(res, "x.tscn", &d);
  return d.format();
}

TEST(GodotTextResource, ReadsSectionsPropertiesAndMultiLineValues) {
  auto res = parse_ok(
      "; comment\n[gd_scene load_steps=2 format=3 uid=\"uid://abc\"]\n\n"
      "[sub_resource type=\"Curve\" id=\"Curve_1\"]\n_data = [Vector2(0, 0), 0.0, 0.0, 0, 0,\n"
      "Vector2(1, 1), 0.0, 0.0, 0, 0]\npoint_count = 2\n\n"
      "[node name=\"Root\" type=\"Node3D\"]\nmetadata/note = \"a [bracket] ; not a comment\"\n",
      "x.tscn");
  ASSERT_EQ(res.sections.size(), 3u);
  EXPECT_EQ(res.sections[0].attribute("uid")->value, "uid://abc");
  EXPECT_EQ(res.sections[1].property("point_count")->value, "2");
  EXPECT_EQ(res.sections[1].property("point_count")->line, 7);
  EXPECT_NE(res.sections[1].property("_data")->value.find("Vector2(1, 1)"), std::string::npos);
  EXPECT_EQ(res.sections[2].property("metadata/note")->value, "\"a [bracket] ; not a comment\"");
  Diagnostics d;
  EXPECT_TRUE(ge::check_scene_or_resource(res, "x.tscn", &d)) << d.format();
}

TEST(GodotTextResource, ReportsBrokenSyntaxWithPositions) {
  EXPECT_EQ(errors_of("[gd_scene format=3]\n[node name=\"A\" type=\"Node\"]\nx = [1, 2\n", false),
            "x.tscn:3:5: error: `]` never closes this bracket\n");
  EXPECT_EQ(errors_of("[gd_scene format=3]\nx = (1, 2]\n", false), "x.tscn:2:10: error: unexpected `]`, expected `)`\n");
  EXPECT_EQ(errors_of("[gd_scene format=3\n", false), "x.tscn:1:1: error: section header `[gd_scene` has no closing `]`\n");
  EXPECT_EQ(errors_of("[gd_scene format=3]\njust words\n", false),
            "x.tscn:2:1: error: expected a `[section]`, a `key = value` line or a `;` comment\n");
  EXPECT_EQ(errors_of("[gd_scene format=3]\nname = \"open\n", false), "x.tscn:2:8: error: unterminated string\n");
}

TEST(GodotTextResource, ChecksReferencesNodesAndLoadSteps) {
  std::string e = errors_of(
      "[gd_scene load_steps=3 format=3]\n"
      "[ext_resource type=\"Material\" path=\"res://m.tres\" id=\"1\"]\n"
      "[node name=\"Root\" type=\"Node3D\"]\n"
      "[node name=\"A\" type=\"MeshInstance3D\" parent=\".\"]\nmaterial_override = ExtResource(\"2\")\n"
      "[node name=\"A\" type=\"Node3D\" parent=\".\"]\n"
      "[node name=\"B\" type=\"Node3D\" parent=\"Missing\"]\nmesh = SubResource(\"Mesh_1\")\n");
  EXPECT_NE(e.find("x.tscn:5:1: error: ExtResource(\"2\") is not declared above"), std::string::npos) << e;
  EXPECT_NE(e.find("two children of \".\" are named \"A\""), std::string::npos) << e;
  EXPECT_NE(e.find("parent \"Missing\" is not a node declared above"), std::string::npos) << e;
  EXPECT_NE(e.find("SubResource(\"Mesh_1\") is not declared above"), std::string::npos) << e;
  EXPECT_NE(e.find("load_steps=3 but the file has 1 ext_resource and 0 sub_resource"), std::string::npos) << e;
}

// The project as a Godot editor would open it: a temporary copy of examples/godot/ with the
// materials built into it exactly as its README says.
class ExampleProject : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("toonc_godot_example_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    for (const auto& e : fs::directory_iterator(test::source_path("examples/godot"))) {
      if (e.is_regular_file()) fs::copy_file(e.path(), root_ / e.path().filename());
    }
    BuildOptions o;
    o.targets = {Target::Godot};
    build_ = compile_preset_file(test::source_path("style_presets/anime_cel.json"), o);
    ASSERT_TRUE(build_.preset_ok && build_.shaders_ok) << build_.diagnostics.format();
    ASSERT_EQ(write_outputs({&build_}, (root_ / "materials").string()), "");
  }
  void TearDown() override { fs::remove_all(root_); }

  // Parses a .tscn/.tres, checks its structure, and follows every ext_resource to a file that
  // exists (recursively for .tres files), collecting what was visited.
  void check_resource_file(const std::string& file, std::set<std::string>* visited) {
    if (!visited->insert(fs::path(file).lexically_normal().string()).second) return;
    std::string rel = fs::relative(file, root_).string();
    ge::TextResource res;
    Diagnostics d;
    ASSERT_TRUE(ge::parse_text_resource(test::read_text(file), rel, &res, &d)) << d.format();
    EXPECT_TRUE(ge::check_scene_or_resource(res, rel, &d)) << d.format();
    for (const auto& s : res.sections) {
      if (s.tag != "ext_resource") continue;
      std::string path = s.attribute("path")->value;
      std::string disk = ge::resolve_resource_path(path, root_.string(), file);
      ASSERT_FALSE(disk.empty()) << rel << ": " << path;
      EXPECT_TRUE(fs::is_regular_file(disk)) << rel << ":" << s.line << ": " << path << " does not exist";
      std::string type = s.attribute("type")->value;
      std::string ext = fs::path(disk).extension().string();
      if (type == "Shader") EXPECT_EQ(ext, ".gdshader") << path;
      if (type == "Material" || type == "ShaderMaterial") EXPECT_EQ(ext, ".tres") << path;
      if ((ext == ".tres" || ext == ".tscn") && fs::is_regular_file(disk)) check_resource_file(disk, visited);
    }
  }

  fs::path root_;
  BuildResult build_;
};

TEST_F(ExampleProject, ProjectFileIsWellFormedAndPointsAtTheScene) {
  ge::TextResource res = parse_ok(test::read_text((root_ / "project.godot").string()), "project.godot");
  Diagnostics d;
  EXPECT_TRUE(ge::check_project_file(res, "project.godot", &d)) << d.format();
  const ge::TextProperty* main = nullptr;
  for (const auto& s : res.sections)
    if (s.tag == "application") main = s.property("run/main_scene");
  ASSERT_NE(main, nullptr);
  EXPECT_EQ(main->value, "\"res://main.tscn\"");
  EXPECT_TRUE(fs::is_regular_file(root_ / "main.tscn"));
}

TEST_F(ExampleProject, SceneAndEveryResourceItReferencesLoad) {
  std::set<std::string> visited;
  check_resource_file((root_ / "main.tscn").string(), &visited);
  // main.tscn -> toon_material.tres -> toon.gdshader + outline.gdshader
  EXPECT_TRUE(visited.count((root_ / "materials/anime_cel/godot/toon_material.tres").lexically_normal().string()));
  ge::TextResource scene = parse_ok(test::read_text((root_ / "main.tscn").string()), "main.tscn");
  std::set<std::string> types;
  int with_material = 0;
  for (const auto& s : scene.sections) {
    if (s.tag != "node") continue;
    types.insert(s.attribute("type")->value);
    if (s.property("surface_material_override/0")) ++with_material;
  }
  for (const char* t : {"MeshInstance3D", "DirectionalLight3D", "Camera3D"}) EXPECT_TRUE(types.count(t)) << t;
  EXPECT_EQ(with_material, 3);  // sphere, cube, plane
  std::set<std::string> meshes;
  for (const auto& s : scene.sections)
    if (s.tag == "sub_resource") meshes.insert(s.attribute("type")->value);
  for (const char* m : {"SphereMesh", "BoxMesh", "PlaneMesh"}) EXPECT_TRUE(meshes.count(m)) << m;
}

TEST_F(ExampleProject, EveryBuiltMaterialOfEveryPresetIsWellFormed) {
  // The .tres toonc writes for each bundled preset, not only the one the scene uses.
  BuildOptions o;
  o.targets = {Target::Godot};
  for (const auto& p : presets()) {
    BuildResult r = compile_preset_file(p, o);
    ASSERT_TRUE(r.preset_ok) << r.diagnostics.format();
    for (const auto& f : r.files) {
      if (f.kind != "material") continue;
      ge::TextResource res;
      Diagnostics d;
      std::string name = r.style.name + "/" + f.path;
      ASSERT_TRUE(ge::parse_text_resource(f.text, name, &res, &d)) << d.format();
      EXPECT_TRUE(ge::check_scene_or_resource(res, name, &d)) << d.format();
      for (const auto& s : res.sections) {
        if (s.tag != "ext_resource") continue;
        std::string path = s.attribute("path")->value;
        bool emitted = false;
        std::string target = (fs::path(f.path).parent_path() / path).lexically_normal().string();
        for (const auto& g : r.files)
          if (g.path == target) emitted = true;
        for (const auto& b : r.binaries)  // textures (the hatch pattern) are written beside godot/
          if (b.path == target) emitted = true;
        EXPECT_TRUE(emitted) << name << " references " << path << ", which the build does not write";
      }
    }
  }
}

}  // namespace
}  // namespace toonc
