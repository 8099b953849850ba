// Reflection: the resources a SPIR-V module declares, read with SPIRV-Cross. Used to check
// that the GLSL and HLSL versions of a shader agree, to fill uniform blocks by name in the
// renderer, and to list bindings in the manifest.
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

  const ResourceBinding* find(const std::string& name) const;
};

Reflection reflect_spirv(const std::vector<uint32_t>& spirv);

// Differences between two reflections ("binding 1 `ToonMaterial` member `rim_color`: offset 16
// in glsl, 32 in hlsl"); empty when they agree on names, kinds, sets, bindings, member names,
// types, offsets and array sizes, and stage interface locations and types.
std::vector<std::string> compare_reflections(const Reflection& a, const char* a_name,
                                             const Reflection& b, const char* b_name);

}  // namespace toonc
