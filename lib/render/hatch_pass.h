// The hatch pass's own resources in the renderer (render/hatch_pass.cpp). The pass itself is an
// ordinary pass drawn between the toon and outline passes: alpha-blended, depth test
// less-or-equal, no depth write (PipelineDesc::blend_over in renderer.cpp).
#pragma once

#include <vector>

#include "render/renderer.h"
#include "render/vulkan_util.h"

namespace toonc::render {

// A sampled texture with its mip chain, its staging buffer and its sampler: the hatch pattern
// and every texture map (plan/resources.h gives each one's sampler state).
struct SampledTexture {
  Image image;
  Buffer staging;
  VkSampler sampler = VK_NULL_HANDLE;
  std::vector<VkBufferImageCopy> copies;  // one per mip level, out of `staging`
  uint32_t levels = 0;
};
using HatchPatternResources = SampledTexture;

// The image with its 2x2 box mip chain when `filter` has mipmaps (lib/texture/, the chain the CPU
// reference samples too), in an _SRGB format when `srgb` (decoded before filtering), with a
// sampler of that filter and address mode.
bool make_sampled_texture(Renderer::Impl& vk, Cleanup& cleanup, const ImageRGBA8& pixels, bool srgb,
                          TextureFilter filter, TextureAddress address, SampledTexture* out, RenderError* error);
// Records the staging copy of every mip level and the transition to shader-read.
void record_texture_upload(VkCommandBuffer cmd, const SampledTexture& t);

// Refuses a shader that samples `hatch_pattern` when no hatch texture was given.
bool check_hatch_pattern(const RenderInput& input, bool needed, RenderError* error);
// Refuses a pass whose plan and shaders disagree on the pattern (`declared`: its reflection names
// `hatch_pattern`): the hatch pass, or the toon pass when hatching is folded into it.
bool check_pass_hatch_pattern(const PassInput& in, bool declared, RenderError* error);
// Creates the pattern image with its mip chain, its staging buffer and the repeat sampler.
bool make_hatch_pattern(Renderer::Impl& vk, Cleanup& cleanup, const ImageRGBA8& pattern, HatchPatternResources* out,
                        RenderError* error);
// Records the staging copy of every mip level and the transition to shader-read.
void record_hatch_upload(VkCommandBuffer cmd, const HatchPatternResources& h);

}  // namespace toonc::render
