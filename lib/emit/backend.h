// The one interface every target implements (lib/emit/<target>/, docs/architecture.md "How to
// add a target"): whether it can generate a plan, generating it, and checking what it wrote.
// The pipeline loops over the registry (pipeline/targets.h) and never names a target itself.
#pragma once

#include <string>
#include <vector>

#include "emit/emitted_file.h"
#include "plan/plan.h"
#include "style/style_model.h"

namespace toonc {

// Why a target cannot generate a plan: one sentence, about the preset field (a JSON pointer)
// that asks for what the target lacks. The pipeline reports it as a preset error.
struct Refusal {
  std::string preset_field;  // e.g. "/edges/sources/normal"
  std::string message;
};

// What a backend's check of one file may look at: the whole build, for references between files.
struct ValidationContext {
  const Plan& plan;
  const std::vector<EmittedFile>& files;
  const std::vector<BinaryFile>& binaries;
  std::string display_root;  // prefix of the names messages give, e.g. "out/anime_cel/"
  bool measure_cost = false; // SPIR-V targets: also run spirv-opt -O and record each stage's cost
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual Target target() const = 0;

  // Empty when the target can generate `plan`; otherwise what stops it.
  virtual std::vector<Refusal> refusals(const Plan& plan) const {
    (void)plan;
    return {};
  }

  virtual std::vector<EmittedFile> generate(const StyleModel& style, const Plan& plan) const = 0;

  // Checks one file generate() wrote (filling its stages' SPIR-V, reflection and cost where the
  // target compiles to SPIR-V) and returns positioned messages, `path:line:col: severity: text`.
  virtual std::vector<std::string> validate(EmittedFile& file, const ValidationContext& ctx) const = 0;

  // Sets up, once per process, what validate() needs before its first file (glslang's built-in
  // tables). The pipeline calls it on a spare thread while the first preset is emitted, so that
  // a one-preset build does not wait for it; validate() works without it.
  virtual void prepare_validation() const {}

  // Whether this target reads a generated texture from a file beside the shaders (Godot keeps
  // the band curve as a CurveTexture inside its material instead).
  virtual bool reads_texture_file(const ResourceSpec& texture) const {
    (void)texture;
    return true;
  }
};

}  // namespace toonc
