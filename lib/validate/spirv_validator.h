// spirv-val (SPIRV-Tools), in process, for the Vulkan 1.1 environment.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace toonc {

// Empty when valid; otherwise spirv-val's messages, prefixed with `display_path`.
std::vector<std::string> validate_spirv(const std::vector<uint32_t>& spirv, const std::string& display_path);

}  // namespace toonc
