#include "emit/hatch_context.h"

#include "plan/plan_hatch.h"

namespace toonc {
namespace {

// Bands mode: each band passed adds an equal step of light, 1 in the top band. The bands are the
// toon pass's (the hatch pass, or the folded toon pass, reads the same thresholds).
std::string hatch_band_lines(const Plan& plan) {
  int bands = 0;
  for (const auto& u : plan.pass(PassKind::Toon)->uniforms)
    if (u.feature == "diffuse.bands" && u.type == UniformType::Float) ++bands;  // one threshold per band
  std::string out;
  for (int i = 1; i <= bands; ++i)
    out += "\tlit += toon_hard_step(band_" + std::to_string(i) + "_threshold, d) * " +
           (bands == 1 ? std::string("1.0") : "(1.0 / " + std::to_string(bands) + ".0)") + ";\n";
  if (!out.empty()) out.pop_back();  // the template line supplies the last newline
  return out;
}

}  // namespace

void add_hatch_values(const Plan& plan, TemplateContext& ctx) {
  ctx.values["hatch_band_lines"] = plan.has(Feature::HatchingBanded) && plan.has(Feature::DiffuseBands) ? hatch_band_lines(plan) : "";
}

}  // namespace toonc
