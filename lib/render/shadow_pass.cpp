#include "render/shadow_pass.h"

// Vulkan create-info structs are initialized as `T x{sType}` with the rest zeroed.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render/pipeline_state.h"
#include "validate/glslang_compiler.h"

namespace toonc::render {
namespace {

// Depth only: the object's vertices in light 0's clip space (push constant, one per draw).
const char* kShadowVertex = R"(#version 450
layout(location = 0) in vec3 position;
layout(push_constant) uniform ShadowCaster {
	mat4 object_to_light_clip;
};
void main() {
	gl_Position = object_to_light_clip * vec4(position, 1.0);
}
)";

const ShaderModuleInput& shadow_vertex() {
  static const ShaderModuleInput m = [] {
    CompileOutput out = compile_to_spirv(kShadowVertex, SourceLanguage::Glsl, ShaderStage::Vertex, "main",
                                         "shadow_pass.vert");
    if (!out.ok) throw std::runtime_error("the shadow pass's vertex shader does not compile");
    return ShaderModuleInput{out.spirv, reflect_spirv(out.spirv)};
  }();
  return m;
}

// A sphere around every object's mesh bound (center of the bounds' box, radius to the farthest).
void scene_bounds(const Scene& scene, Vec3* center, double* radius) {
  Vec3 lo{1e30, 1e30, 1e30}, hi{-1e30, -1e30, -1e30};
  for (const SceneObject& o : scene.objects) {
    double r = object_bound(o) * o.scale;
    lo = {std::min(lo.x, o.translate.x - r), std::min(lo.y, o.translate.y - r), std::min(lo.z, o.translate.z - r)};
    hi = {std::max(hi.x, o.translate.x + r), std::max(hi.y, o.translate.y + r), std::max(hi.z, o.translate.z + r)};
  }
  *center = (lo + hi) * 0.5;
  *radius = 1e-3;
  for (const SceneObject& o : scene.objects)
    *radius = std::max(*radius, length(o.translate - *center) + object_bound(o) * o.scale);
}

Vec3 up_for(const Vec3& axis) { return std::fabs(axis.y) < 0.99 ? Vec3{0, 1, 0} : Vec3{1, 0, 0}; }

}  // namespace

bool fit_shadow_projection(const Scene& scene, ShadowProjection* out, std::string* error) {
  if (scene.lights.empty() || scene.objects.empty()) {
    *error = "cast shadows need a light and an object";
    return false;
  }
  Vec3 center;
  double radius = 1;
  scene_bounds(scene, &center, &radius);
  const Light& key = scene.lights[0];
  if (key.directional) {
    // Orthographic: the light looks at the center from 2R away; x, y in [-R, R], depth [R, 3R] -> [0, 1].
    Vec3 toward = normalize(key.direction);
    Mat4 view = look_at(center + toward * (2 * radius), center, up_for(toward));
    Mat4 ortho = Mat4::identity();
    ortho.at(0, 0) = 1 / radius;
    ortho.at(1, 1) = -1 / radius;  // Vulkan clip y down, as the camera's
    ortho.at(2, 2) = -1 / (2 * radius);
    ortho.at(2, 3) = -0.5;
    out->world_to_clip = ortho * view;
    out->depth_per_unit = 1 / (2 * radius);
    return true;
  }
  Vec3 to_center = center - key.position;
  double dist = length(to_center);
  if (dist <= radius * 1.01) {
    *error = "light 0 is a point light inside the scene's bounds: the renderer draws one shadow frustum, not a "
             "cube map, so it cannot cast its shadows (move the light out, or make light 0 directional)";
    return false;
  }
  // Perspective: a square frustum from the light that just holds the bounding sphere.
  double n = std::max(dist - radius, dist * 1e-3), f = dist + radius;
  Vec3 axis = to_center * (1 / dist);
  Mat4 view = look_at(key.position, center, up_for(axis));
  out->world_to_clip = perspective_vulkan(2 * std::asin(radius / dist), 1, n, f) * view;
  out->depth_per_unit = f * n / ((f - n) * dist * dist);  // d(depth)/d(distance) at the center
  return true;
}

bool make_shadow_map(Renderer::Impl& vk, Cleanup& cleanup, const Scene& scene, const ShadowOptions& options,
                     ShadowMap* out, RenderError* error) {
  std::string why;
  if (!fit_shadow_projection(scene, &out->projection, &why)) {
    *error = {RenderErrorKind::Unsupported, why};
    return false;
  }
  if (options.map_size < 16 || uint32_t(options.map_size) > vk.limits.maxImageDimension2D ||
      options.pcf_radius < 0 || options.pcf_radius > 3 || !std::isfinite(options.bias) || options.bias < 0 ||
      !std::isfinite(options.slope_bias) || options.slope_bias < 0) {
    *error = {RenderErrorKind::BadInput, "shadow options out of range (map size 16.." +
                                             std::to_string(vk.limits.maxImageDimension2D) +
                                             ", PCF radius 0..3, biases >= 0)"};
    return false;
  }
  VkDevice dev = vk.device;
  const uint32_t size = uint32_t(options.map_size);
  out->size = size;
  const VkFormat format = VK_FORMAT_D32_SFLOAT;
  if (!make_image(vk, cleanup, size, size, format, VK_SAMPLE_COUNT_1_BIT,
                  VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT, VK_IMAGE_ASPECT_DEPTH_BIT,
                  &out->depth, error))
    return false;

  VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  si.magFilter = si.minFilter = VK_FILTER_NEAREST;
  si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  VkResult r = vkCreateSampler(dev, &si, nullptr, &out->sampler);
  if (r != VK_SUCCESS) {
    *error = {RenderErrorKind::VulkanFailure, vk_error("vkCreateSampler", r)};
    return false;
  }
  VkSampler sampler = out->sampler;
  cleanup.add([dev, sampler] { vkDestroySampler(dev, sampler, nullptr); });

  VkAttachmentDescription att{};
  att.format = format;
  att.samples = VK_SAMPLE_COUNT_1_BIT;
  att.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  att.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  att.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  att.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  att.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  att.finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL;
  VkAttachmentReference depth_ref{0, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.pDepthStencilAttachment = &depth_ref;
  // The scene passes read the map only after every depth write of this pass.
  VkSubpassDependency dep{};
  dep.srcSubpass = 0;
  dep.dstSubpass = VK_SUBPASS_EXTERNAL;
  dep.srcStageMask = VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  dep.dstStageMask = VK_PIPELINE_STAGE_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT;
  dep.srcAccessMask = VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  dep.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
  VkRenderPassCreateInfo rpi{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  rpi.attachmentCount = 1;
  rpi.pAttachments = &att;
  rpi.subpassCount = 1;
  rpi.pSubpasses = &subpass;
  rpi.dependencyCount = 1;
  rpi.pDependencies = &dep;
  r = vkCreateRenderPass(dev, &rpi, nullptr, &out->render_pass);
  if (r != VK_SUCCESS) {
    *error = {RenderErrorKind::VulkanFailure, vk_error("vkCreateRenderPass (shadow)", r)};
    return false;
  }
  VkRenderPass rp = out->render_pass;
  cleanup.add([dev, rp] { vkDestroyRenderPass(dev, rp, nullptr); });
  VkFramebufferCreateInfo fbi{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  fbi.renderPass = rp;
  fbi.attachmentCount = 1;
  fbi.pAttachments = &out->depth.view;
  fbi.width = fbi.height = size;
  fbi.layers = 1;
  r = vkCreateFramebuffer(dev, &fbi, nullptr, &out->framebuffer);
  if (r != VK_SUCCESS) {
    *error = {RenderErrorKind::VulkanFailure, vk_error("vkCreateFramebuffer (shadow)", r)};
    return false;
  }
  VkFramebuffer fb = out->framebuffer;
  cleanup.add([dev, fb] { vkDestroyFramebuffer(dev, fb, nullptr); });

  VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, 64};
  VkPipelineLayoutCreateInfo pli{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  pli.pushConstantRangeCount = 1;
  pli.pPushConstantRanges = &push;
  r = vkCreatePipelineLayout(dev, &pli, nullptr, &out->layout);
  if (r != VK_SUCCESS) {
    *error = {RenderErrorKind::VulkanFailure, vk_error("vkCreatePipelineLayout (shadow)", r)};
    return false;
  }
  VkPipelineLayout layout = out->layout;
  cleanup.add([dev, layout] { vkDestroyPipelineLayout(dev, layout, nullptr); });
  VkShaderModule vs;
  if (!make_shader(vk, cleanup, shadow_vertex(), &vs, error)) return false;
  PipelineDesc desc{rp, layout, vs, VK_NULL_HANDLE, "main", "", VK_CULL_MODE_BACK_BIT, VK_SAMPLE_COUNT_1_BIT,
                    size, size};
  // PCF's outer taps lie r texels away, where a sloped surface's own stored depth is r slopes
  // nearer the light: the slope bias grows by r so that they do not shadow the surface itself.
  desc.depth_bias_slope = float(options.slope_bias + options.pcf_radius);
  return make_pipeline(vk, cleanup, desc, &out->pipeline, error);
}

void record_shadow_pass(VkCommandBuffer cmd, const Scene& scene, const ShadowMap& map,
                        const std::vector<MeshBuffers>& meshes) {
  VkClearValue clear{};
  clear.depthStencil = {1.0f, 0};  // farthest from the light: nothing in front
  VkRenderPassBeginInfo rbi{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  rbi.renderPass = map.render_pass;
  rbi.framebuffer = map.framebuffer;
  rbi.renderArea = {{0, 0}, {map.size, map.size}};
  rbi.clearValueCount = 1;
  rbi.pClearValues = &clear;
  vkCmdBeginRenderPass(cmd, &rbi, VK_SUBPASS_CONTENTS_INLINE);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, map.pipeline);
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    auto m = mat_floats(map.projection.world_to_clip * scene.model(scene.objects[i]));
    vkCmdPushConstants(cmd, map.layout, VK_SHADER_STAGE_VERTEX_BIT, 0, 64, m.data());
    VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &meshes[i].vertices.buffer, &zero);
    vkCmdBindIndexBuffer(cmd, meshes[i].indices.buffer, 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, meshes[i].index_count, 1, 0, 0, 0);
  }
  vkCmdEndRenderPass(cmd);
}

bool fill_shadow_block(uint8_t* base, const ResourceBinding& block, const Scene& scene, const ShadowMap& map,
                       const ShadowOptions& options, RenderError* error) {
  for (const BlockMember& m : block.members) {
    if (m.name == "view_to_shadow") {
      auto f = mat_floats(map.projection.world_to_clip * inverse(scene.view()));
      if (!write_member(base, block.size, block, m.name, f.data(), 64, 0, error)) return false;
    } else if (m.name == "shadow_params") {
      float p[4] = {float(options.bias * map.projection.depth_per_unit), float(options.pcf_radius), 0, 0};
      if (!write_member(base, block.size, block, m.name, p, 16, 0, error)) return false;
    } else {
      *error = {RenderErrorKind::BadInput, "the Shadow block member `" + m.name + "` is not in docs/shader-interface.md"};
      return false;
    }
  }
  return true;
}

}  // namespace toonc::render
