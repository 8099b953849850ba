// The registry of targets: the one place that lists every backend (lib/emit/<target>/). The
// pipeline, the manifest and the CLI loop over it; adding a target is one line here.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "emit/backend.h"

namespace toonc {

// Every backend, in the order their files are emitted and listed in the manifest.
const std::vector<const Backend*>& backends();
const Backend& backend_for(Target target);
std::set<Target> all_targets();
// "godot", "glsl", "hlsl", "wgsl" -> the target; nothing for an unknown name.
std::optional<Target> target_from_name(const std::string& name);

}  // namespace toonc
