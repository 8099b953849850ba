// The cast-shadow pass (docs/rendering.md, "Cast shadows"): light 0's depth map, drawn before the
// scene passes and bound where the toon and hatch shaders read received shadows (`shadow_map`,
// `shadow_sampler` and the `Shadow` block of docs/shader-interface.md).
//
// - Projection: a directional light gets an orthographic box around the bounding sphere of every
//   object; a point light a perspective frustum from its position that just holds that sphere
//   (one map, no cube map: a point light inside the scene's bounds is refused as Unsupported).
// - Casters: every object, back faces culled (the faces toward the light are stored, so a
//   surface turned away from the light lies behind its own front and is in shadow, as a shadow
//   ray says). Outline hulls do not cast.
// - Bias: ShadowOptions::bias scene units along the light's axis, converted to the map's depth
//   (shadow_params.x), plus the rasterizer's slope-scaled bias in the depth pass.
// - Filtering: shadow_params.y = PCF radius r: the shader averages (2r+1)^2 nearest-texel
//   comparisons (r = 0: one tap, a hard edge); the slope bias grows by r texels' slope, so the
//   outer taps of a sloped lit surface do not find the surface itself nearer the light.
#pragma once

#include <string>
#include <vector>

#include "render/renderer.h"
#include "render/scene.h"
#include "render/vulkan_util.h"

namespace toonc::render {

// Light 0's clip space (Vulkan: y down, z in [0, 1], 0 nearest the light).
struct ShadowProjection {
  Mat4 world_to_clip;
  double depth_per_unit = 1;  // map depth per scene unit along the light's axis, at the scene's center
};
// False with *error set when light 0 cannot be fitted (no light; a point light inside the bounds).
bool fit_shadow_projection(const Scene& scene, ShadowProjection* out, std::string* error);

// One object's mesh on the device (the renderer's; the shadow pass draws `vertices`).
struct MeshBuffers {
  Buffer vertices, indices, hull_vertices;
  uint32_t index_count = 0;
};

struct ShadowMap {
  Image depth;
  VkSampler sampler = VK_NULL_HANDLE;  // nearest, clamp to edge: depths are compared, never blended
  VkRenderPass render_pass = VK_NULL_HANDLE;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  uint32_t size = 0;
  ShadowProjection projection;
};

bool make_shadow_map(Renderer::Impl& vk, Cleanup& cleanup, const Scene& scene, const ShadowOptions& options,
                     ShadowMap* out, RenderError* error);
// Draws every object into the map; leaves it in DEPTH_STENCIL_READ_ONLY_OPTIMAL for the shaders.
void record_shadow_pass(VkCommandBuffer cmd, const Scene& scene, const ShadowMap& map,
                        const std::vector<MeshBuffers>& meshes);
// Fills the Shadow block's members by name: view_to_shadow and shadow_params (bias, PCF radius).
bool fill_shadow_block(uint8_t* base, const ResourceBinding& block, const Scene& scene, const ShadowMap& map,
                       const ShadowOptions& options, RenderError* error);

}  // namespace toonc::render
