// `toonc smooth-normals MODEL -o OUT.gltf`: writes each vertex's averaged normal into the model's
// TEXCOORD_2/3, where Godot's glTF importer keeps it as CUSTOM0, for outlines with
// `outline.normals: "smoothed"` (docs/models.md).
#include <iostream>
#include <nlohmann/json.hpp>

#include "command_registry.h"
#include "exit_codes.h"
#include "model/model.h"

namespace toonc::cli {
namespace {

struct SmoothNormalsArgs {
  std::string model;
  std::string out;
};

int run_smooth_normals(const SmoothNormalsArgs& a, const GlobalOptions& global) {
  model::SmoothNormalsReport report;
  std::string error;
  if (!model::write_smoothed_normals_gltf(a.model, a.out, &report, &error)) {
    std::cerr << "toonc: error: " << error << "\n";
    using Failure = model::SmoothNormalsReport::Failure;
    return report.failure == Failure::Model ? kBadPreset : report.failure == Failure::OutputName ? kUsageError
                                                                                                : kInternalError;
  }
  if (global.json) {
    std::cout << nlohmann::json{{"model", a.model},
                                {"output", a.out},
                                {"meshes", report.meshes},
                                {"vertices", report.vertices},
                                {"hard_edge_positions", report.split_positions},
                                {"attribute", "TEXCOORD_2 = (x, y), TEXCOORD_3 = (z, 0); Godot: CUSTOM0.xyz"}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << "wrote " << a.out << " (" << report.meshes << " mesh(es), " << report.vertices << " vertices, "
              << report.split_positions
              << " positions with split normals; smoothed normals in TEXCOORD_2/3 = Godot CUSTOM0.xyz)\n";
  }
  return kOk;
}

CommandRegistrar smooth_normals_command(65, [](CLI::App& app, const GlobalOptions& global) -> CommandRun {
  auto a = std::make_shared<SmoothNormalsArgs>();
  auto* cmd = app.add_subcommand("smooth-normals",
                                 "Write averaged normals for outline hulls into a glTF copy of a model (TEXCOORD_2/3, "
                                 "Godot's CUSTOM0)");
  cmd->add_option("model", a->model, "Model file (anything assimp reads)")->required();
  cmd->add_option("-o,--out", a->out, "Output glTF 2 file (.gltf with a .bin beside it, or .glb)")->required();
  return [a, &global] { return run_smooth_normals(*a, global); };
});

}  // namespace
}  // namespace toonc::cli
