#include "build_speed_options.h"

#include "concurrency/parallel_for.h"

namespace toonc::cli {

void add_build_speed_options(CLI::App* cmd, BuildSpeedArgs& args, bool build) {
  cmd->add_option("-j,--jobs", args.jobs, "Presets and shader stages compiled at once (default: the number of cores)")
      ->check(CLI::Range(1, 1024));
  cmd->add_flag("--cost", args.cost, "Also measure each stage's cost (spirv-opt -O) into the manifest's `cost`");
  if (build)
    cmd->add_flag("--force", args.force, "Compile every preset even when its folder is up to date");
}

void apply_build_speed_options(const BuildSpeedArgs& args, bool write, BuildOptions& options) {
  set_default_jobs(args.jobs > 0 ? args.jobs : default_jobs());
  options.measure_cost = args.cost;
  options.textures = write;  // `check` writes nothing, so it makes no generated texture's bytes
}

IncrementalBuild::IncrementalBuild(const std::string& out_dir, bool write, bool force)
    : out_dir_(out_dir), write_(write), force_(force) {
  // An existing DIR is locked before its manifests are read; a missing one is made (and
  // locked) only when there is something to write, so a failed build leaves no trace.
  if (write_) lock_ = OutputLock::acquire(out_dir_, false, &error_);
}

std::function<bool(const BuildResult&)> IncrementalBuild::up_to_date_check() {
  if (!write_ || force_ || !lock_) return {};
  return [this](const BuildResult& probe) {
    std::lock_guard<std::mutex> guard(mutex_);  // two presets of one name share a folder
    std::string why = repair_preset_folder(*lock_, probe.folder, &summary_);
    return why.empty() && preset_up_to_date(*lock_, probe.folder, probe.inputs_fingerprint);
  };
}

std::string IncrementalBuild::write(const std::vector<PresetRun>& runs) {
  std::vector<const BuildResult*> results;
  for (const auto& r : runs)
    if (!r.up_to_date) results.push_back(&r.result);
  if (results.empty()) return "";
  return write_outputs(results, out_dir_, &summary_, lock_.get());
}

}  // namespace toonc::cli
