#include "pipeline/targets.h"

#include "emit/glsl/glsl_writer.h"
#include "emit/godot/godot_writer.h"
#include "emit/hlsl/hlsl_writer.h"
#include "emit/wgsl/wgsl_writer.h"

namespace toonc {

const std::vector<const Backend*>& backends() {
  static const std::vector<const Backend*> all = {&godot_backend(), &glsl_backend(), &hlsl_backend(),
                                                    &wgsl_backend()};
  return all;
}

const Backend& backend_for(Target target) {
  for (const Backend* b : backends())
    if (b->target() == target) return *b;
  return *backends().front();  // unreachable: every Target has a backend (tests/emit/backend_test.cpp)
}

std::set<Target> all_targets() {
  std::set<Target> out;
  for (const Backend* b : backends()) out.insert(b->target());
  return out;
}

std::optional<Target> target_from_name(const std::string& name) {
  for (const Backend* b : backends())
    if (name == target_name(b->target())) return b->target();
  return std::nullopt;
}

}  // namespace toonc
