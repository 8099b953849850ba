// `toonc cost PRESET [--scene SCENE] [--bake]`: per emitted GLSL/HLSL stage, its SPIR-V cost
// after spirv-opt -O, beside the same preset with everything on and the hand-written study.
#include <iostream>
#include <nlohmann/json.hpp>

#include "pipeline/cost_report.h"
#include "command_registry.h"
#include "exit_codes.h"
#include "preset/preset_reader.h"
#include "preset_runs.h"
#include "scene/scene_model.h"

namespace toonc::cli {
namespace {

struct CostArgs {
  std::string preset;
  std::string scene;
  bool bake = false;
};

nlohmann::ordered_json rows_json(const std::vector<StageCostRow>& rows) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const auto& r : rows)
    a.push_back({{"stage", r.label}, {"code_instructions", r.cost.code_instructions},
                 {"module_instructions", r.cost.module_instructions}, {"arithmetic", r.cost.arithmetic},
                 {"texture_samples", r.cost.texture_samples}, {"branches", r.cost.branches},
                 {"uniforms", r.uniforms}, {"samplers", r.samplers}});
  return a;
}

// With --json the diagnostics go into the report on stdout, never to stderr.
int report_failure(const GlobalOptions& global, int code, const Diagnostics& diags) {
  if (global.json) std::cout << error_report(code, "", diags) << "\n";
  else std::cerr << diags.format();
  return code;
}

int run_cost(const CostArgs& args, const GlobalOptions& global) {
  BuildOptions options;
  options.targets = {Target::Glsl, Target::Hlsl};
  options.measure_cost = true;
  options.plan.bake = args.bake;
  Diagnostics diags;
  if (!args.scene.empty()) {
    auto scene = read_scene_file(args.scene, diags);
    if (!scene) return report_failure(global, kBadPreset, diags);
    options.plan.scene = *scene;
  }
  BuildResult mine = compile_preset_file(args.preset, options);
  if (!mine.preset_ok || !mine.shaders_ok)
    return report_failure(global, mine.preset_ok ? kValidationFailed : kBadPreset, mine.diagnostics);
  // The comparison: every feature on, the default scene, uniforms kept.
  BuildOptions full_options = options;
  full_options.plan = PlanOptions{};
  BuildResult full = compile_style(everything_on(mine.style), args.preset, full_options);
  StageCostRow study = handwritten_study_cost();
  auto mine_rows = stage_costs(mine), full_rows = stage_costs(full);
  if (global.json) {
    nlohmann::ordered_json j = {{"preset", rows_json(mine_rows)}, {"everything_on", rows_json(full_rows)},
                                {"handwritten_study", rows_json({study})}, {"notes", mine.plan.notes}};
    std::cout << dump_report(j) << "\n";
  } else {
    std::cout << cost_table(mine_rows, full_rows, study);
    for (const auto& n : mine.plan.notes) std::cout << "note: " << n << "\n";
  }
  return kOk;
}

CommandRegistrar cost_command(40, [](CLI::App& app, const GlobalOptions& global) -> CommandRun {
  auto args = std::make_shared<CostArgs>();
  auto* cmd = app.add_subcommand("cost", "Show what each emitted GLSL/HLSL stage costs (SPIR-V after spirv-opt -O)");
  cmd->add_option("preset", args->preset, "Preset file (JSON)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--scene", args->scene, "Scene description (JSON)")->check(CLI::ExistingFile);
  cmd->add_flag("--bake", args->bake, "Measure the baked variant");
  return [args, &global] { return run_cost(*args, global); };
});

}  // namespace
}  // namespace toonc::cli
