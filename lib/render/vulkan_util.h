// Vulkan pieces shared by the scene renderer (renderer.cpp) and the screen passes
// (screen_pass.cpp): the device (Renderer::Impl), a cleanup list, buffers and images with their
// memory, layout barriers, shader modules, and filling uniform blocks by reflected member name.
#pragma once

// volk (Debian's libvulkan-volk-dev) declares every Vulkan entry point as a pointer that
// volkInitialize() fills from libvulkan.so.1 at run time, so toonc does not link the loader:
// build, check, cost, schema and validate run where there is none (cmake/vulkan_loader.cmake).
#include <volk.h>

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "render/renderer.h"
#include "render/vecmath.h"
#include "validate/reflection.h"

namespace toonc::render {

// In a build with AddressSanitizer: pins every Vulkan driver the loader has opened
// (RTLD_NODELETE), so that LeakSanitizer's report at exit still names it. Mesa's lavapipe keeps a
// few bytes past vkDestroyInstance; once the loader has closed it, its frames read "<unknown
// module>" and sanitizers/lsan.supp, which names the driver, cannot match them. Elsewhere nothing.
void keep_vulkan_drivers_named_for_leak_reports();

// Runs destroy calls in reverse order of registration when it goes out of scope.
struct Cleanup {
  std::vector<std::function<void()>> steps;
  void add(std::function<void()> f) { steps.push_back(std::move(f)); }
  ~Cleanup() {
    for (auto it = steps.rbegin(); it != steps.rend(); ++it) (*it)();
  }
};

struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  void* mapped = nullptr;
  VkDeviceSize size = 0;
};

struct Image {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
};

std::string vk_error(const char* what, VkResult r);

struct Renderer::Impl {
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t queue_family = 0;
  std::string name;
  VkPhysicalDeviceMemoryProperties memory_props{};
  VkPhysicalDeviceLimits limits{};

  ~Impl() {
    if (device) vkDestroyDevice(device, nullptr);
    if (instance) vkDestroyInstance(instance, nullptr);
  }

  std::optional<uint32_t> memory_type(uint32_t bits, VkMemoryPropertyFlags want) const {
    for (uint32_t i = 0; i < memory_props.memoryTypeCount; ++i)
      if ((bits & (1u << i)) && (memory_props.memoryTypes[i].propertyFlags & want) == want) return i;
    return std::nullopt;
  }
};

// --- resource helpers: each registers its destroy calls with `cleanup` ---------------------

bool make_buffer(Renderer::Impl& vk, Cleanup& cleanup, VkDeviceSize size, VkBufferUsageFlags usage,
                 Buffer* out, RenderError* error);
bool make_image(Renderer::Impl& vk, Cleanup& cleanup, uint32_t w, uint32_t h, VkFormat format,
                VkSampleCountFlagBits samples, VkImageUsageFlags usage, VkImageAspectFlags aspect,
                Image* out, RenderError* error, uint32_t mip_levels = 1);
void image_barrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                   VkImageLayout to, VkAccessFlags src_access, VkAccessFlags dst_access,
                   VkPipelineStageFlags src_stage, VkPipelineStageFlags dst_stage, uint32_t mip_levels = 1);
bool make_shader(Renderer::Impl& vk, Cleanup& cleanup, const ShaderModuleInput& in, VkShaderModule* out,
                 RenderError* error);

// --- uniform blocks by reflected member name -----------------------------------------------

const BlockMember* find_member(const ResourceBinding& block, const std::string& name);
// Writes floats (or ints) into member `name` of a block; element `index` of an array member.
bool write_member(uint8_t* base, uint32_t block_size, const ResourceBinding& block, const std::string& name,
                  const void* data, uint32_t bytes, uint32_t index, RenderError* error);
// A mat4 as std140 column-major floats.
std::array<float, 16> mat_floats(const Mat4& m);

}  // namespace toonc::render
