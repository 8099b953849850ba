// The hatch pass's own resources in the renderer: the pattern texture with its full mip chain
// (box-filtered on the CPU by lib/texture/, the same chain the CPU reference samples) and a
// repeat, trilinear sampler.
#include "render/hatch_pass.h"

#include <cstring>

#include "texture/hatch_texture.h"

namespace toonc::render {
bool check_hatch_pattern(const RenderInput& input, bool needed, RenderError* error) {
  if (needed && input.hatch_pattern.empty()) {
    *error = {RenderErrorKind::BadInput, "the shader samples `hatch_pattern` but no hatch texture was given"};
    return false;
  }
  return true;
}

// The plan and a pass's shaders must agree on the pattern: the hatch pass, or the toon pass when
// hatching is folded into it.
bool check_pass_hatch_pattern(const PassInput& in, bool declared, RenderError* error) {
  if (in.plan_known && in.hatch_texture != declared) {
    *error = {RenderErrorKind::BadInput, "the " + in.material_block + " pass plan says hatch_texture=" +
                                             (in.hatch_texture ? "true" : "false") + " but its shaders declare " +
                                             (declared ? "" : "no ") + "hatch_pattern"};
    return false;
  }
  return true;
}

bool make_sampled_texture(Renderer::Impl& vk, Cleanup& cleanup, const ImageRGBA8& pixels, bool srgb,
                          TextureFilter filter, TextureAddress address, SampledTexture* out, RenderError* error) {
  bool mipmaps = filter == TextureFilter::LinearMipmaps || filter == TextureFilter::NearestMipmaps;
  std::vector<ImageRGBA8> chain = mipmaps ? box_mip_chain(pixels) : std::vector<ImageRGBA8>{pixels};
  out->levels = uint32_t(chain.size());
  VkDeviceSize total = 0;
  for (const auto& level : chain) total += level.pixels.size();
  if (!make_image(vk, cleanup, uint32_t(pixels.width), uint32_t(pixels.height),
                  srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM, VK_SAMPLE_COUNT_1_BIT,
                  VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, VK_IMAGE_ASPECT_COLOR_BIT, &out->image,
                  error, out->levels) ||
      !make_buffer(vk, cleanup, total, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, &out->staging, error))
    return false;
  VkDeviceSize offset = 0;
  for (uint32_t i = 0; i < out->levels; ++i) {
    std::memcpy(static_cast<uint8_t*>(out->staging.mapped) + offset, chain[i].pixels.data(), chain[i].pixels.size());
    VkBufferImageCopy copy{};
    copy.bufferOffset = offset;
    copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, i, 0, 1};
    copy.imageExtent = {uint32_t(chain[i].width), uint32_t(chain[i].height), 1};
    out->copies.push_back(copy);
    offset += chain[i].pixels.size();
  }
  bool nearest = filter == TextureFilter::Nearest || filter == TextureFilter::NearestMipmaps;
  VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  si.magFilter = si.minFilter = nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
  si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
  si.addressModeU = si.addressModeV = si.addressModeW =
      address == TextureAddress::Repeat ? VK_SAMPLER_ADDRESS_MODE_REPEAT : VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  si.maxLod = float(out->levels - 1);
  VkResult r = vkCreateSampler(vk.device, &si, nullptr, &out->sampler);
  if (r != VK_SUCCESS) {
    *error = {RenderErrorKind::VulkanFailure, vk_error("vkCreateSampler", r)};
    return false;
  }
  VkDevice dev = vk.device;
  VkSampler s = out->sampler;
  cleanup.add([dev, s] { vkDestroySampler(dev, s, nullptr); });
  return true;
}

// UNORM, not sRGB: the texels are thresholds and stroke masks, data rather than color; tiled.
bool make_hatch_pattern(Renderer::Impl& vk, Cleanup& cleanup, const ImageRGBA8& pattern, HatchPatternResources* out,
                        RenderError* error) {
  return make_sampled_texture(vk, cleanup, pattern, false, TextureFilter::LinearMipmaps, TextureAddress::Repeat, out,
                              error);
}

void record_texture_upload(VkCommandBuffer cmd, const SampledTexture& h) {
  image_barrier(cmd, h.image.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0, VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT,
                VK_PIPELINE_STAGE_TRANSFER_BIT, h.levels);
  vkCmdCopyBufferToImage(cmd, h.staging.buffer, h.image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         uint32_t(h.copies.size()), h.copies.data());
  image_barrier(cmd, h.image.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT,
                VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, h.levels);
}

void record_hatch_upload(VkCommandBuffer cmd, const HatchPatternResources& h) { record_texture_upload(cmd, h); }

}  // namespace toonc::render
