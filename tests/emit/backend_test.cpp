// The target registry (pipeline/targets.h) and the resources of the plan (plan/resources.h):
// every target has one backend, a target's refusal stops the build as a preset error, and
// every resource a pass binds has its own binding number, the same in every preset.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "pipeline/pipeline.h"
#include "pipeline/targets.h"
#include "test_support.h"

namespace toonc {
namespace {

TEST(Backends, EveryTargetHasExactlyOneBackendAndItsName) {
  std::set<Target> seen;
  for (const Backend* b : backends()) EXPECT_TRUE(seen.insert(b->target()).second) << target_name(b->target());
  for (Target t : kAllTargets) {
    EXPECT_TRUE(seen.count(t)) << target_name(t);
    EXPECT_EQ(&backend_for(t), &backend_for(*target_from_name(target_name(t))));
  }
  EXPECT_FALSE(target_from_name("metal").has_value());
}

TEST(Backends, ARefusalIsAPresetErrorOnlyForThatTarget) {
  const std::string preset = R"({"name": "e", "edges": {"sources": {"normal": {}}}})";
  BuildOptions options;
  options.validate = false;
  options.plan.scene.godot_renderer = GodotRenderer::Compatibility;
  BuildResult godot = compile_preset_text(preset, "p.json", options);
  EXPECT_FALSE(godot.preset_ok);
  EXPECT_TRUE(godot.files.empty());  // nothing emitted for any target
  ASSERT_EQ(backend_for(Target::Godot).refusals(godot.plan).size(), 1u);
  EXPECT_EQ(backend_for(Target::Godot).refusals(godot.plan)[0].preset_field, "/edges/sources/normal");
  EXPECT_TRUE(backend_for(Target::Glsl).refusals(godot.plan).empty());
}

TEST(Resources, BindingsAreUniquePerPassAndTheSameInEveryPreset) {
  std::map<std::string, int> binding_of;  // "shadow_map" -> 4, in every pass of every preset
  for (const auto& preset : test::bundled_presets()) {
    BuildOptions options;
    options.validate = false;
    BuildResult r = compile_preset_file(preset, options);
    ASSERT_TRUE(r.preset_ok) << preset;
    for (const PassPlan& pass : r.plan.passes) {
      std::set<int> used;
      for (const ResourceSpec& res : pass.resources) {
        for (int b : {res.binding, res.sampler_binding, res.block_binding}) {
          if (b < 0) continue;
          EXPECT_TRUE(used.insert(b).second) << preset << " " << pass_name(pass.kind) << ": binding " << b << " twice";
        }
        std::string key = res.is_block() ? std::string(res.id == ResourceId::Frame ? "Frame" : "material") : res.name;
        auto [it, fresh] = binding_of.emplace(key, res.binding);
        EXPECT_EQ(it->second, res.binding) << key << " moved in " << preset;
      }
      EXPECT_EQ(pass.uses(ResourceId::Material), !r.plan.baked);
    }
  }
  EXPECT_EQ(binding_of["Frame"], 0);
  EXPECT_EQ(binding_of["material"], 1);
}

}  // namespace
}  // namespace toonc
