// What a compiled shader stage declares: its resources (blocks with their members, textures,
// samplers, at set/binding) and its stage inputs and outputs. Plain data, filled in by
// validate/reflection.cpp (SPIRV-Cross) and read by the pipeline, the manifest and the renderer.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace toonc {

struct BlockMember {
  std::string name;
  std::string type;         // "float", "vec3", "mat4", "ivec4", ...
  uint32_t offset = 0;      // bytes from the block start
  uint32_t array_size = 0;  // 0 = not an array
};

struct ResourceBinding {
  std::string name;         // block type name for uniform buffers, variable name otherwise
  std::string kind;         // "uniform_buffer", "texture", "sampler", "combined_sampler"
  uint32_t set = 0;
  uint32_t binding = 0;
  uint32_t size = 0;        // uniform buffers: declared size in bytes
  std::vector<BlockMember> members;
};

struct InterfaceVariable {
  uint32_t location = 0;
  std::string type;
};

struct Reflection {
  std::vector<ResourceBinding> resources;   // sorted by (set, binding, kind)
  std::vector<InterfaceVariable> inputs;    // stage inputs, sorted by location
  std::vector<InterfaceVariable> outputs;   // stage outputs, sorted by location

  const ResourceBinding* find(const std::string& name) const {
    for (const auto& r : resources)
      if (r.name == name) return &r;
    return nullptr;
  }
};

}  // namespace toonc
