#include "render/screen_pass.h"

// Vulkan create-info structs are initialized as `T x{sType}` with the rest zeroed.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

#include <chrono>
#include <cmath>
#include <cstring>

#include "render/vulkan_util.h"

namespace toonc::render {
namespace {

VkFormat vk_format(ScreenTextureFormat f) {
  switch (f) {
    case ScreenTextureFormat::Rgba32Float: return VK_FORMAT_R32G32B32A32_SFLOAT;
    case ScreenTextureFormat::Rgba8Unorm: return VK_FORMAT_R8G8B8A8_UNORM;
    case ScreenTextureFormat::Depth32Float: return VK_FORMAT_D32_SFLOAT;
  }
  return VK_FORMAT_R32G32B32A32_SFLOAT;
}

// The texel bytes to upload: floats as they are, RGBA8 rounded from [0, 1].
std::vector<uint8_t> texel_bytes(const ScreenTexture& t) {
  if (t.format != ScreenTextureFormat::Rgba8Unorm) {
    std::vector<uint8_t> out(t.texels->size() * 4);
    std::memcpy(out.data(), t.texels->data(), out.size());
    return out;
  }
  std::vector<uint8_t> out(t.texels->size());
  for (size_t i = 0; i < out.size(); ++i)
    out[i] = uint8_t(std::lround(std::clamp((*t.texels)[i], 0.0f, 1.0f) * 255.0f));
  return out;
}

struct Uploaded {
  Image image;
  Buffer staging;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
  VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
};

bool check(VkResult r, const char* what, RenderError* error) {
  if (r == VK_SUCCESS) return true;
  *error = {RenderErrorKind::VulkanFailure, vk_error(what, r)};
  return false;
}

}  // namespace

bool run_screen_pass(Renderer& renderer, const ScreenPass& pass, std::vector<float>* rgba, double* gpu_ms,
                     RenderError* error) {
  Renderer::Impl& vk = renderer.impl();
  VkDevice dev = vk.device;
  Cleanup cleanup;
  *error = {};
  const uint32_t W = uint32_t(pass.width), H = uint32_t(pass.height);
  if (pass.width < 1 || pass.height < 1) {
    *error = {RenderErrorKind::BadInput, "a screen pass needs a size of at least 1 x 1"};
    return false;
  }
  const size_t pixels = size_t(W) * H;

  // The union of both stages' resources.
  std::map<uint32_t, std::pair<ResourceBinding, VkShaderStageFlags>> bindings;
  for (auto [refl, stage] : {std::pair{&pass.vertex.reflection, VK_SHADER_STAGE_VERTEX_BIT},
                             std::pair{&pass.fragment.reflection, VK_SHADER_STAGE_FRAGMENT_BIT}}) {
    for (const ResourceBinding& r : refl->resources) {
      if (r.set != 0 || (r.kind != "uniform_buffer" && r.kind != "texture")) {
        *error = {RenderErrorKind::BadInput, "screen pass resource `" + r.name + "` (" + r.kind + ", set " +
                                                 std::to_string(r.set) + ") is not a set-0 block or texture"};
        return false;
      }
      auto& slot = bindings[r.binding];
      if (slot.second == 0) slot.first = r;
      if (slot.first.members.size() < r.members.size()) slot.first = r;
      slot.second |= stage;
    }
  }

  // Textures and blocks by name.
  std::map<uint32_t, Uploaded> textures;
  std::map<uint32_t, Buffer> blocks;
  for (auto& [binding, use] : bindings) {
    const ResourceBinding& r = use.first;
    if (r.kind == "uniform_buffer") {
      Buffer& b = blocks[binding];
      if (!make_buffer(vk, cleanup, r.size, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, &b, error)) return false;
      if (!pass.fill_block || !pass.fill_block(r, static_cast<uint8_t*>(b.mapped), error)) {
        if (!*error) *error = {RenderErrorKind::BadInput, "no values for uniform block `" + r.name + "`"};
        return false;
      }
      continue;
    }
    auto it = pass.textures.find(r.name);
    if (it == pass.textures.end() || !it->second.texels) {
      *error = {RenderErrorKind::BadInput, "the screen pass declares texture `" + r.name + "` but none was given"};
      return false;
    }
    const ScreenTexture& t = it->second;
    size_t expected = t.format == ScreenTextureFormat::Depth32Float ? pixels : pixels * 4;
    if (t.texels->size() != expected) {
      *error = {RenderErrorKind::BadInput, "texture `" + r.name + "` has the wrong number of texels"};
      return false;
    }
    Uploaded& u = textures[binding];
    bool depth = t.format == ScreenTextureFormat::Depth32Float;
    u.aspect = depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
    u.layout = depth ? VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL : VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    std::vector<uint8_t> bytes = texel_bytes(t);
    if (!make_image(vk, cleanup, W, H, vk_format(t.format), VK_SAMPLE_COUNT_1_BIT,
                    VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, u.aspect, &u.image, error) ||
        !make_buffer(vk, cleanup, bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, &u.staging, error))
      return false;
    std::memcpy(u.staging.mapped, bytes.data(), bytes.size());
  }

  // Target, render pass, framebuffer.
  Image target;
  if (!make_image(vk, cleanup, W, H, VK_FORMAT_R32G32B32A32_SFLOAT, VK_SAMPLE_COUNT_1_BIT,
                  VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, VK_IMAGE_ASPECT_COLOR_BIT,
                  &target, error))
    return false;
  VkAttachmentDescription att{};
  att.format = VK_FORMAT_R32G32B32A32_SFLOAT;
  att.samples = VK_SAMPLE_COUNT_1_BIT;
  att.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;  // the triangle covers every pixel
  att.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  att.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  att.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  att.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  att.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &ref;
  VkSubpassDependency dep{};
  dep.srcSubpass = 0;
  dep.dstSubpass = VK_SUBPASS_EXTERNAL;
  dep.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  dep.dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  dep.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  dep.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  VkRenderPassCreateInfo rpi{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  rpi.attachmentCount = 1;
  rpi.pAttachments = &att;
  rpi.subpassCount = 1;
  rpi.pSubpasses = &subpass;
  rpi.dependencyCount = 1;
  rpi.pDependencies = &dep;
  VkRenderPass render_pass;
  if (!check(vkCreateRenderPass(dev, &rpi, nullptr, &render_pass), "vkCreateRenderPass", error)) return false;
  cleanup.add([dev, render_pass] { vkDestroyRenderPass(dev, render_pass, nullptr); });
  VkFramebufferCreateInfo fbi{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  fbi.renderPass = render_pass;
  fbi.attachmentCount = 1;
  fbi.pAttachments = &target.view;
  fbi.width = W;
  fbi.height = H;
  fbi.layers = 1;
  VkFramebuffer framebuffer;
  if (!check(vkCreateFramebuffer(dev, &fbi, nullptr, &framebuffer), "vkCreateFramebuffer", error)) return false;
  cleanup.add([dev, framebuffer] { vkDestroyFramebuffer(dev, framebuffer, nullptr); });

  // Descriptor set from the reflection.
  std::vector<VkDescriptorSetLayoutBinding> lbs;
  for (auto& [b, use] : bindings)
    lbs.push_back({b,
                   use.first.kind == "uniform_buffer" ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER : VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE,
                   1, use.second, nullptr});
  VkDescriptorSetLayoutCreateInfo li{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  li.bindingCount = uint32_t(lbs.size());
  li.pBindings = lbs.data();
  VkDescriptorSetLayout set_layout;
  if (!check(vkCreateDescriptorSetLayout(dev, &li, nullptr, &set_layout), "vkCreateDescriptorSetLayout", error))
    return false;
  cleanup.add([dev, set_layout] { vkDestroyDescriptorSetLayout(dev, set_layout, nullptr); });
  VkPipelineLayoutCreateInfo pli{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  pli.setLayoutCount = 1;
  pli.pSetLayouts = &set_layout;
  VkPipelineLayout layout;
  if (!check(vkCreatePipelineLayout(dev, &pli, nullptr, &layout), "vkCreatePipelineLayout", error)) return false;
  cleanup.add([dev, layout] { vkDestroyPipelineLayout(dev, layout, nullptr); });
  VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 8}, {VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, 8}};
  VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  dpi.maxSets = 1;
  dpi.poolSizeCount = 2;
  dpi.pPoolSizes = sizes;
  VkDescriptorPool pool;
  if (!check(vkCreateDescriptorPool(dev, &dpi, nullptr, &pool), "vkCreateDescriptorPool", error)) return false;
  cleanup.add([dev, pool] { vkDestroyDescriptorPool(dev, pool, nullptr); });
  VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  ai.descriptorPool = pool;
  ai.descriptorSetCount = 1;
  ai.pSetLayouts = &set_layout;
  VkDescriptorSet set;
  if (!check(vkAllocateDescriptorSets(dev, &ai, &set), "vkAllocateDescriptorSets", error)) return false;
  std::vector<VkDescriptorBufferInfo> buffer_infos;
  std::vector<VkDescriptorImageInfo> image_infos;
  buffer_infos.reserve(bindings.size());
  image_infos.reserve(bindings.size());
  std::vector<VkWriteDescriptorSet> writes;
  for (auto& [b, use] : bindings) {
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = set;
    w.dstBinding = b;
    w.descriptorCount = 1;
    if (use.first.kind == "uniform_buffer") {
      w.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
      buffer_infos.push_back({blocks[b].buffer, 0, VK_WHOLE_SIZE});
      w.pBufferInfo = &buffer_infos.back();
    } else {
      w.descriptorType = VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE;
      image_infos.push_back({VK_NULL_HANDLE, textures[b].image.view, textures[b].layout});
      w.pImageInfo = &image_infos.back();
    }
    writes.push_back(w);
  }
  vkUpdateDescriptorSets(dev, uint32_t(writes.size()), writes.data(), 0, nullptr);

  // Pipeline: no vertex input, no culling, no depth, no blending.
  VkShaderModule vs, fs;
  if (!make_shader(vk, cleanup, pass.vertex, &vs, error) || !make_shader(vk, cleanup, pass.fragment, &fs, error))
    return false;
  std::string vs_entry = spirv_entry_point(pass.vertex.spirv), fs_entry = spirv_entry_point(pass.fragment.spirv);
  VkPipelineShaderStageCreateInfo stages[2]{};
  stages[0] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = vs;
  stages[0].pName = vs_entry.c_str();
  stages[1] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = fs;
  stages[1].pName = fs_entry.c_str();
  VkPipelineVertexInputStateCreateInfo vin{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  VkPipelineInputAssemblyStateCreateInfo ia{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  ia.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkViewport viewport{0, 0, float(W), float(H), 0, 1};
  VkRect2D scissor{{0, 0}, {W, H}};
  VkPipelineViewportStateCreateInfo vp{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  vp.viewportCount = 1;
  vp.pViewports = &viewport;
  vp.scissorCount = 1;
  vp.pScissors = &scissor;
  VkPipelineRasterizationStateCreateInfo rs{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  rs.polygonMode = VK_POLYGON_MODE_FILL;
  rs.cullMode = VK_CULL_MODE_NONE;
  rs.lineWidth = 1;
  VkPipelineMultisampleStateCreateInfo ms{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo ds{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  VkPipelineColorBlendAttachmentState blend{};
  blend.colorWriteMask = 0xF;
  VkPipelineColorBlendStateCreateInfo cb{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  cb.attachmentCount = 1;
  cb.pAttachments = &blend;
  VkGraphicsPipelineCreateInfo gpi{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  gpi.stageCount = 2;
  gpi.pStages = stages;
  gpi.pVertexInputState = &vin;
  gpi.pInputAssemblyState = &ia;
  gpi.pViewportState = &vp;
  gpi.pRasterizationState = &rs;
  gpi.pMultisampleState = &ms;
  gpi.pDepthStencilState = &ds;
  gpi.pColorBlendState = &cb;
  gpi.layout = layout;
  gpi.renderPass = render_pass;
  VkPipeline pipeline;
  if (!check(vkCreateGraphicsPipelines(dev, VK_NULL_HANDLE, 1, &gpi, nullptr, &pipeline), "vkCreateGraphicsPipelines",
             error))
    return false;
  cleanup.add([dev, pipeline] { vkDestroyPipeline(dev, pipeline, nullptr); });

  Buffer readback;
  if (!make_buffer(vk, cleanup, VkDeviceSize(pixels) * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT, &readback, error))
    return false;

  // Record: uploads, the triangle, the copy back.
  VkCommandPoolCreateInfo cpi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  cpi.queueFamilyIndex = vk.queue_family;
  VkCommandPool cmd_pool;
  if (!check(vkCreateCommandPool(dev, &cpi, nullptr, &cmd_pool), "vkCreateCommandPool", error)) return false;
  cleanup.add([dev, cmd_pool] { vkDestroyCommandPool(dev, cmd_pool, nullptr); });
  VkCommandBufferAllocateInfo cai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  cai.commandPool = cmd_pool;
  cai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  cai.commandBufferCount = 1;
  VkCommandBuffer cmd;
  VkCommandBufferBeginInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  cbi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  if (!check(vkAllocateCommandBuffers(dev, &cai, &cmd), "vkAllocateCommandBuffers", error) ||
      !check(vkBeginCommandBuffer(cmd, &cbi), "vkBeginCommandBuffer", error))
    return false;
  for (auto& [b, u] : textures) {
    image_barrier(cmd, u.image.image, u.aspect, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0,
                  VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
    VkBufferImageCopy copy{};
    copy.imageSubresource = {u.aspect, 0, 0, 1};
    copy.imageExtent = {W, H, 1};
    vkCmdCopyBufferToImage(cmd, u.staging.buffer, u.image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
    image_barrier(cmd, u.image.image, u.aspect, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, u.layout,
                  VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                  VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT);
  }
  VkRenderPassBeginInfo rbi{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  rbi.renderPass = render_pass;
  rbi.framebuffer = framebuffer;
  rbi.renderArea = {{0, 0}, {W, H}};
  vkCmdBeginRenderPass(cmd, &rbi, VK_SUBPASS_CONTENTS_INLINE);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &set, 0, nullptr);
  vkCmdDraw(cmd, 3, 1, 0, 0);
  vkCmdEndRenderPass(cmd);
  VkBufferImageCopy back{};
  back.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  back.imageExtent = {W, H, 1};
  vkCmdCopyImageToBuffer(cmd, target.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.buffer, 1, &back);
  VkBufferMemoryBarrier host{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
  host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  host.srcQueueFamilyIndex = host.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  host.buffer = readback.buffer;
  host.size = VK_WHOLE_SIZE;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0, nullptr, 1, &host, 0,
                       nullptr);
  if (!check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer", error)) return false;
  VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence;
  if (!check(vkCreateFence(dev, &fci, nullptr, &fence), "vkCreateFence", error)) return false;
  cleanup.add([dev, fence] { vkDestroyFence(dev, fence, nullptr); });
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd;
  auto start = std::chrono::steady_clock::now();
  if (!check(vkQueueSubmit(vk.queue, 1, &submit, fence), "vkQueueSubmit", error)) return false;
  if (!check(vkWaitForFences(dev, 1, &fence, VK_TRUE, 60ull * 1000 * 1000 * 1000), "vkWaitForFences", error)) {
    vkDeviceWaitIdle(dev);
    return false;
  }
  if (gpu_ms) *gpu_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  const float* f = static_cast<const float*>(readback.mapped);
  rgba->assign(f, f + pixels * 4);
  return true;
}

}  // namespace toonc::render
