#include "validate/spirv_validator.h"

#include <spirv-tools/libspirv.hpp>

namespace toonc {

std::vector<std::string> validate_spirv(const std::vector<uint32_t>& spirv, const std::string& display_path) {
  std::vector<std::string> messages;
  spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_1);
  tools.SetMessageConsumer([&](spv_message_level_t, const char*, const spv_position_t& pos, const char* message) {
    messages.push_back(display_path + ": error: spirv-val: " + message + " (instruction " +
                       std::to_string(pos.index) + ")");
  });
  // Friendly names (ids printed as names) cost about a third of spirv-val's time and matter only
  // in messages: validate without them, and again with them only when the module fails.
  spvtools::ValidatorOptions fast;
  fast.SetFriendlyNames(false);
  if (tools.Validate(spirv.data(), spirv.size(), fast)) return {};
  messages.clear();
  spvtools::ValidatorOptions readable;
  if (!tools.Validate(spirv.data(), spirv.size(), readable) && messages.empty())
    messages.push_back(display_path + ": error: spirv-val failed");
  return messages;
}

}  // namespace toonc
