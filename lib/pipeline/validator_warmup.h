// glslang builds its built-in symbol tables on the first compile of each language, once per
// process: ~100 ms for GLSL 450/Vulkan and ~30 ms for HLSL, most of a one-preset build. With a
// core to spare (-j 2 or more) a batch builds them as one more piece of its first parallel_for,
// beside the presets being emitted (cli/preset_runs.cpp): on a worker of its own rather than an
// extra thread, so the tables get a whole core while the other workers emit, and no core sits
// idle waiting on glslang's lock. Only glslang's process-wide tables are shared, so the output
// is the same.
#pragma once

#include <set>

#include "emit/backend.h"

namespace toonc {

// Prepares each of `targets`' validators (Backend::prepare_validation), in the registry's order.
void prepare_validators(const std::set<Target>& targets);

}  // namespace toonc
