#include "validate/spirv_stages.h"

#include "validate/cost.h"
#include "validate/reflection.h"
#include "validate/spirv_validator.h"

namespace toonc {
namespace {

void validate_stage(const EmittedFile& f, StageResult& s, SourceLanguage language, const std::string& display) {
  CompileOutput out = compile_to_spirv(f.text, language, stage_from_name(s.stage), s.entry, display);
  s.messages = out.messages;
  if (!out.ok) return;
  s.spirv = std::move(out.spirv);
  auto val = validate_spirv(s.spirv, display + " (" + s.entry + ")");
  s.messages.insert(s.messages.end(), val.begin(), val.end());
  if (!val.empty()) return;
  s.reflection = reflect_spirv(s.spirv);
  s.valid = true;
}

// The material block each stage sees must hold exactly the plan's uniforms, in order.
void check_block_against_plan(const Plan& plan, const EmittedFile& f, StageResult& s, const std::string& display) {
  const PassPlan* pass = plan.pass(f.pass);
  const ResourceBinding* block = s.reflection.find(pass->material_block);
  if (!block) return;  // a stage that does not use the material (e.g. a pixel stage of flat color) may omit it
  bool same = block->members.size() == pass->uniforms.size();
  for (size_t i = 0; same && i < block->members.size(); ++i) same = block->members[i].name == pass->uniforms[i].name;
  if (!same) {
    s.valid = false;
    s.messages.push_back(display + ": error: block `" + pass->material_block +
                         "` does not hold the plan's uniforms in plan order");
  }
}

}  // namespace

std::vector<std::string> validate_spirv_file(EmittedFile& f, SourceLanguage language, const ValidationContext& ctx) {
  std::string display = ctx.display_root + f.path;
  std::vector<std::string> messages;
  f.valid = true;
  for (auto& s : f.stages) {
    validate_stage(f, s, language, display);
    if (s.valid) check_block_against_plan(ctx.plan, f, s, display);
    if (s.valid && ctx.measure_cost) {
      s.cost = measure_cost(s.spirv);
      s.cost_measured = true;
    }
    messages.insert(messages.end(), s.messages.begin(), s.messages.end());
    f.valid = f.valid && s.valid;
  }
  return messages;
}

}  // namespace toonc
