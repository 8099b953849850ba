// The WGSL target checked by a real WGSL compiler: Tint, in Chromium's WebGPU (headless, on
// SwiftShader), through tools/godot-check/wgsl-check. Needs Chromium and the harness that
// scripts/install-godot-check.sh installs; without them (or without WebGPU) the tests fail.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "pipeline/pipeline.h"
#include "test_support.h"
#include "wgsl_check/wgsl_check.h"

namespace toonc {
namespace {
namespace fs = std::filesystem;
namespace ge = toonc::godot_engine;

ge::EngineLocation engine_or_fail() {
  std::vector<std::string> dirs = {(fs::path(TOONC_CLI_PATH).parent_path() / "godot-check").string()};
  for (const auto& d : ge::harness_search_dirs("")) dirs.push_back(d);
  ge::EngineLocation engine;
  std::string missing;
  EXPECT_TRUE(ge::locate_engine(dirs, &engine, &missing))
      << missing << "\nthe WGSL check is not installed: run `bash scripts/install-godot-check.sh`";
  return engine;
}

std::string temp_dir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("toonc_wgsl_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

TEST(WgslCheck, ParsesTheHarnessOutputIntoPositionedDiagnostics) {
  std::vector<wgsl_check::WgslJob> jobs = {{"/w/a/wgsl/toon.wgsl", "a/wgsl/toon.wgsl"},
                                           {"/w/a/wgsl/outline.wgsl", "a/wgsl/outline.wgsl"}};
  std::string out =
      "{\"boot\":{\"ok\":true,\"adapter\":\"google swiftshader\",\"ms\":900}}\n"
      "{\"file\":\"/w/a/wgsl/toon.wgsl\",\"ok\":false,\"messages\":[{\"type\":\"error\",\"line\":12,\"col\":5,"
      "\"message\":\"unresolved value 'x'\"},{\"type\":\"warning\",\"line\":3,\"col\":1,\"message\":\"w\"}],"
      "\"pipeline_errors\":[]}\n"
      "{\"file\":\"/w/a/wgsl/outline.wgsl\",\"ok\":true,\"messages\":[],\"pipeline_errors\":[]}\n";
  wgsl_check::WgslRun run = wgsl_check::parse_wgsl_output(out, jobs);
  EXPECT_TRUE(run.booted);
  EXPECT_EQ(run.adapter, "google swiftshader");
  EXPECT_EQ(run.answered.size(), 2u);
  ASSERT_EQ(run.diagnostics.all().size(), 2u);
  EXPECT_EQ(format_diagnostic(run.diagnostics.all()[0]), "a/wgsl/toon.wgsl:12:5: error: tint: unresolved value 'x'");
  EXPECT_EQ(run.diagnostics.all()[1].severity, Severity::Error);  // a warning fails the check too
  EXPECT_FALSE(run.ok());

  wgsl_check::WgslRun no_gpu = wgsl_check::parse_wgsl_output(
      "{\"boot\":{\"ok\":false,\"error\":\"WebGPU unavailable: no adapter\"}}\n", jobs);
  EXPECT_FALSE(no_gpu.ok());
  EXPECT_TRUE(no_gpu.environment_missing);
  EXPECT_EQ(no_gpu.error, "WebGPU unavailable: no adapter");
}

// Every bundled preset's WGSL, the maps golden input's and the baked variant of one compile in Tint with no error and
// no warning, and every entry-point pair makes a WebGPU render pipeline.
TEST(WgslCheck, EveryBundledPresetCompilesInTintWithoutWarnings) {
  ge::EngineLocation engine = engine_or_fail();
  ASSERT_FALSE(engine.node.empty());
  BuildOptions o;
  o.targets = {Target::Wgsl};
  std::vector<BuildResult> results;
  for (const auto& p : test::bundled_presets()) {
    results.push_back(compile_preset_file(p, o));
    ASSERT_TRUE(results.back().preset_ok && results.back().shaders_ok) << results.back().diagnostics.format();
  }
  // Every map and control at once (normal map, vertex colors, cutout in all three passes).
  results.push_back(compile_preset_file(test::source_path("tests/golden/inputs/maps_all.json"), o));
  ASSERT_TRUE(results.back().preset_ok && results.back().shaders_ok) << results.back().diagnostics.format();
  // A smoothed outline (vertex input 5) on both width units.
  for (const char* unit : {"pixels", "model"}) {
    std::string dir = temp_dir(std::string("smoothed_") + unit);
    std::string path = dir + "/smoothed_" + unit + ".json";
    std::ofstream(path) << "{\"name\": \"smoothed_" << unit << "\", \"outline\": {\"unit\": \"" << unit
                        << "\", \"width\": 0.02, \"normals\": \"smoothed\"}}\n";
    results.push_back(compile_preset_file(path, o));
    ASSERT_TRUE(results.back().preset_ok && results.back().shaders_ok) << results.back().diagnostics.format();
    bool smoothed = false;
    for (const auto& f : results.back().files) smoothed = smoothed || f.text.find("@location(5) smooth_normal") != std::string::npos;
    EXPECT_TRUE(smoothed) << unit;
  }
  BuildOptions baked = o;
  baked.plan.bake = true;
  results.push_back(compile_preset_file(test::source_path("style_presets/study_hatch.json"), baked));
  results.back().style.name = "study_hatch_baked";
  std::vector<const BuildResult*> all;
  size_t modules = 0;
  for (const auto& r : results) {
    all.push_back(&r);
    for (const auto& f : r.files) modules += f.language == Target::Wgsl;
  }
  std::string work = temp_dir("presets");
  wgsl_check::WgslRun run = wgsl_check::check_wgsl_shaders(all, engine, work, 0);
  EXPECT_TRUE(run.booted) << run.error;
  EXPECT_TRUE(run.error.empty()) << run.error;
  EXPECT_EQ(run.answered.size(), modules);
  EXPECT_FALSE(run.diagnostics.has_errors()) << run.diagnostics.format();
  EXPECT_TRUE(run.diagnostics.all().empty()) << run.diagnostics.format();  // no info either
  fs::remove_all(work);
}

// A broken module: Tint's error comes back at the emitted file's own line and column.
TEST(WgslCheck, BrokenModuleIsReportedAtItsLineAndColumn) {
  ge::EngineLocation engine = engine_or_fail();
  BuildOptions o;
  o.targets = {Target::Wgsl};
  BuildResult r = compile_preset_file(test::source_path("style_presets/study_step.json"), o);
  ASSERT_TRUE(r.preset_ok && r.shaders_ok) << r.diagnostics.format();
  r.style.name = "broken";
  EmittedFile* toon = nullptr;
  for (auto& f : r.files)
    if (f.language == Target::Wgsl && f.pass == PassKind::Toon) toon = &f;
  ASSERT_NE(toon, nullptr);
  size_t at = toon->text.find("\treturn color;");
  ASSERT_NE(at, std::string::npos) << toon->text;
  int line = 1 + static_cast<int>(std::count(toon->text.begin(), toon->text.begin() + at, '\n'));
  toon->text.replace(at, 7, "\treturn no_such_function() + ");
  std::string work = temp_dir("broken");
  wgsl_check::WgslRun run = wgsl_check::check_wgsl_shaders({&r}, engine, work, 0);
  ASSERT_TRUE(run.booted) << run.error;
  ASSERT_FALSE(run.diagnostics.all().empty());
  const Diagnostic& d = run.diagnostics.all()[0];
  EXPECT_EQ(d.file, "broken/wgsl/toon.wgsl");
  EXPECT_EQ(d.pos.line, line) << format_diagnostic(d);
  EXPECT_EQ(d.pos.col, 9) << format_diagnostic(d);
  EXPECT_NE(d.message.find("no_such_function"), std::string::npos) << d.message;
  fs::remove_all(work);
}

// Without WebGPU the check fails loudly: the browser is started without it and the run says so.
TEST(WgslCheck, NoWebGpuIsAFailureNotASkip) {
  ge::EngineLocation engine = engine_or_fail();
  std::string work = temp_dir("nogpu");
  std::string file = work + "/m.wgsl";
  std::ofstream(file) << "fn f() {}\n";
  // --without-webgpu (tools/godot-check/lib/wgsl_check.js) launches Chromium without WebGPU.
  godot_engine::HarnessProcess p = godot_engine::run_harness_process(
      engine, {engine.harness_dir + "/wgsl-check", "--json", "--without-webgpu", file}, work + "/out", work + "/err", 60);
  EXPECT_EQ(p.exit_status, 3);
  std::string out = test::read_text(work + "/out");
  wgsl_check::WgslRun run = wgsl_check::parse_wgsl_output(out, {{file, "m.wgsl"}});
  EXPECT_FALSE(run.ok());
  EXPECT_TRUE(run.environment_missing);
  EXPECT_NE(run.error.find("WebGPU unavailable"), std::string::npos) << out;
  fs::remove_all(work);
}

}  // namespace
}  // namespace toonc
