#include "render/vulkan_util.h"

// Vulkan create-info structs are initialized as `T x{sType}` with the rest zeroed.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

#include <dlfcn.h>
#include <link.h>

#include <algorithm>
#include <cstring>

#if defined(__SANITIZE_ADDRESS__)
#define TOONC_LEAK_CHECKED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TOONC_LEAK_CHECKED 1
#endif
#endif

namespace toonc::render {

void keep_vulkan_drivers_named_for_leak_reports() {
#ifdef TOONC_LEAK_CHECKED
  std::vector<std::string> drivers;  // collected first: dlopen may not run inside dl_iterate_phdr
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* out) {
        if (info->dlpi_name && std::strstr(info->dlpi_name, "/libvulkan_"))  // ICDs: libvulkan_lvp.so, ...
          static_cast<std::vector<std::string>*>(out)->push_back(info->dlpi_name);
        return 0;
      },
      &drivers);
  for (const auto& d : drivers) dlopen(d.c_str(), RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE);
#endif
}

std::string vk_error(const char* what, VkResult r) {
  return std::string(what) + " failed (VkResult " + std::to_string(static_cast<int>(r)) + ")";
}

bool make_buffer(Renderer::Impl& vk, Cleanup& cleanup, VkDeviceSize size, VkBufferUsageFlags usage,
                 Buffer* out, RenderError* error) {
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = std::max<VkDeviceSize>(size, 16);
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkResult r = vkCreateBuffer(vk.device, &info, nullptr, &out->buffer);
  if (r != VK_SUCCESS) {
    *error = {RenderErrorKind::VulkanFailure, vk_error("vkCreateBuffer", r)};
    return false;
  }
  VkDevice dev = vk.device;
  VkBuffer buf = out->buffer;
  cleanup.add([dev, buf] { vkDestroyBuffer(dev, buf, nullptr); });
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(vk.device, out->buffer, &req);
  auto type = vk.memory_type(req.memoryTypeBits,
                             VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  if (!type) {
    *error = {RenderErrorKind::VulkanFailure, "no host-visible coherent memory type for a buffer"};
    return false;
  }
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = *type;
  r = vkAllocateMemory(vk.device, &alloc, nullptr, &out->memory);
  if (r != VK_SUCCESS) {
    *error = {RenderErrorKind::VulkanFailure, vk_error("vkAllocateMemory", r)};
    return false;
  }
  VkDeviceMemory mem = out->memory;
  cleanup.add([dev, mem] { vkFreeMemory(dev, mem, nullptr); });
  vkBindBufferMemory(vk.device, out->buffer, out->memory, 0);
  r = vkMapMemory(vk.device, out->memory, 0, VK_WHOLE_SIZE, 0, &out->mapped);
  if (r != VK_SUCCESS) {
    *error = {RenderErrorKind::VulkanFailure, vk_error("vkMapMemory", r)};
    return false;
  }
  std::memset(out->mapped, 0, static_cast<size_t>(info.size));
  out->size = info.size;
  return true;
}

bool make_image(Renderer::Impl& vk, Cleanup& cleanup, uint32_t w, uint32_t h, VkFormat format,
                VkSampleCountFlagBits samples, VkImageUsageFlags usage, VkImageAspectFlags aspect,
                Image* out, RenderError* error, uint32_t mip_levels) {
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {w, h, 1};
  info.mipLevels = mip_levels;
  info.arrayLayers = 1;
  info.samples = samples;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkResult r = vkCreateImage(vk.device, &info, nullptr, &out->image);
  if (r != VK_SUCCESS) {
    *error = {RenderErrorKind::VulkanFailure, vk_error("vkCreateImage", r)};
    return false;
  }
  VkDevice dev = vk.device;
  VkImage img = out->image;
  cleanup.add([dev, img] { vkDestroyImage(dev, img, nullptr); });
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(vk.device, out->image, &req);
  auto type = vk.memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  if (!type) type = vk.memory_type(req.memoryTypeBits, 0);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = type.value_or(0);
  r = vkAllocateMemory(vk.device, &alloc, nullptr, &out->memory);
  if (r != VK_SUCCESS) {
    *error = {RenderErrorKind::VulkanFailure, vk_error("vkAllocateMemory (image)", r)};
    return false;
  }
  VkDeviceMemory mem = out->memory;
  cleanup.add([dev, mem] { vkFreeMemory(dev, mem, nullptr); });
  vkBindImageMemory(vk.device, out->image, out->memory, 0);
  VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view.image = out->image;
  view.viewType = VK_IMAGE_VIEW_TYPE_2D;
  view.format = format;
  view.subresourceRange = {aspect, 0, mip_levels, 0, 1};
  r = vkCreateImageView(vk.device, &view, nullptr, &out->view);
  if (r != VK_SUCCESS) {
    *error = {RenderErrorKind::VulkanFailure, vk_error("vkCreateImageView", r)};
    return false;
  }
  VkImageView v = out->view;
  cleanup.add([dev, v] { vkDestroyImageView(dev, v, nullptr); });
  return true;
}

void image_barrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                   VkImageLayout to, VkAccessFlags src_access, VkAccessFlags dst_access,
                   VkPipelineStageFlags src_stage, VkPipelineStageFlags dst_stage, uint32_t mip_levels) {
  VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  b.srcAccessMask = src_access;
  b.dstAccessMask = dst_access;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {aspect, 0, mip_levels, 0, 1};
  vkCmdPipelineBarrier(cmd, src_stage, dst_stage, 0, 0, nullptr, 0, nullptr, 1, &b);
}

bool make_shader(Renderer::Impl& vk, Cleanup& cleanup, const ShaderModuleInput& in, VkShaderModule* out,
                 RenderError* error) {
  if (in.spirv.empty()) {
    *error = {RenderErrorKind::BadInput, "a shader stage has no SPIR-V (it did not compile)"};
    return false;
  }
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = in.spirv.size() * 4;
  info.pCode = in.spirv.data();
  VkResult r = vkCreateShaderModule(vk.device, &info, nullptr, out);
  if (r != VK_SUCCESS) {
    *error = {RenderErrorKind::VulkanFailure, vk_error("vkCreateShaderModule", r)};
    return false;
  }
  VkDevice dev = vk.device;
  VkShaderModule m = *out;
  cleanup.add([dev, m] { vkDestroyShaderModule(dev, m, nullptr); });
  return true;
}

const BlockMember* find_member(const ResourceBinding& block, const std::string& name) {
  for (auto& m : block.members)
    if (m.name == name) return &m;
  return nullptr;
}

// std140 / HLSL cbuffer array stride of the element types the interface uses (vec4, ivec4,
// float arrays are padded to 16 as well).
static uint32_t array_stride(const std::string&) { return 16; }

bool write_member(uint8_t* base, uint32_t block_size, const ResourceBinding& block, const std::string& name,
                  const void* data, uint32_t bytes, uint32_t index, RenderError* error) {
  const BlockMember* m = find_member(block, name);
  if (!m) {
    *error = {RenderErrorKind::BadInput, "uniform block `" + block.name + "` has no member `" + name + "`"};
    return false;
  }
  uint32_t offset = m->offset + index * array_stride(m->type);
  if (offset + bytes > block_size) {
    *error = {RenderErrorKind::BadInput, "member `" + name + "` of `" + block.name + "` lies outside the block"};
    return false;
  }
  std::memcpy(base + offset, data, bytes);
  return true;
}

std::array<float, 16> mat_floats(const Mat4& m) {
  std::array<float, 16> f{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) f[c * 4 + r] = static_cast<float>(m.at(r, c));
  return f;
}

}  // namespace toonc::render
