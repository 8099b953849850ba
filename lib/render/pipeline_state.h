// The graphics pipeline state of the renderer's passes (renderer.cpp's scene passes and the
// cast-shadow depth pass, shadow_pass.cpp): one vertex layout (render/mesh.h's Vertex), one
// viewport, and the few states that differ per pass.
#pragma once

#include <string>

#include "render/vulkan_util.h"

namespace toonc::render {

struct PipelineDesc {
  VkRenderPass render_pass;
  VkPipelineLayout layout;
  VkShaderModule vs, fs;  // fs VK_NULL_HANDLE: a depth-only pass (no color attachment)
  std::string vs_entry, fs_entry;
  VkCullModeFlags cull;
  VkSampleCountFlagBits samples;
  uint32_t width, height;
  VkCompareOp depth_compare = VK_COMPARE_OP_LESS_OR_EQUAL;  // GREATER_OR_EQUAL for reversed Z
  bool blend_over = false;  // hatch pass: alpha-blended over what is drawn, depth test only
  float depth_bias_slope = 0;  // > 0: rasterizer depth bias (the shadow pass's slope-scaled bias)
};

bool make_pipeline(Renderer::Impl& vk, Cleanup& cleanup, const PipelineDesc& d, VkPipeline* out,
                   RenderError* error);

VkSampleCountFlagBits sample_bits(int n);

}  // namespace toonc::render
