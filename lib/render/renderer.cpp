// The Vulkan side of the renderer. One Renderer holds an instance, a device and a queue; each
// render() creates its targets, buffers and pipelines, records one command buffer, waits for it
// and frees everything again (a Cleanup list runs the vkDestroy calls in reverse order), so a
// failed render leaks nothing and renders do not influence each other.
#include "render/renderer.h"
#include "render/frame_blocks.h"
#include "render/hatch_pass.h"
#include "render/pipeline_state.h"
#include "render/shadow_pass.h"
#include "render/vulkan_util.h"


// Vulkan create-info structs are initialized as `T x{sType}` with the rest zeroed, the usual
// idiom; -Wextra would flag every one of them.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

#include <volk.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <optional>
#include <set>

namespace toonc::render {

const char* const kNoVulkanDeviceMessage =
    "environment missing: no Vulkan device (install mesa-vulkan-drivers for lavapipe)";
const char* const kNoVulkanLoaderMessage =
    "environment missing: no Vulkan loader (libvulkan.so.1; install libvulkan1 and mesa-vulkan-drivers)";

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

}  // namespace

// Renderer::Impl, the resource helpers and make_shader live in render/vulkan_util.{h,cpp}.

// --- uniform block filling by reflected member name (render/frame_blocks.h) -------------------

// find_member, write_member and mat_floats live in render/vulkan_util.{h,cpp}.

// The Frame block for one object (docs/shader-interface.md, binding 0). Every member the
// shader's block declares is filled by name; a member this renderer does not know is an error
// (never a silent zero), and one the block lacks is simply not written.
bool fill_frame(uint8_t* base, const ResourceBinding& block, const Scene& scene, const SceneObject& obj,
                RenderError* error) {
  Mat4 view = scene.view();
  Mat4 model_view = view * scene.model(obj);
  Mat4 normal_matrix = transpose(inverse(model_view));
  normal_matrix.at(0, 3) = normal_matrix.at(1, 3) = normal_matrix.at(2, 3) = 0;
  normal_matrix.at(3, 0) = normal_matrix.at(3, 1) = normal_matrix.at(3, 2) = 0;
  normal_matrix.at(3, 3) = 1;
  const size_t count = std::min<size_t>(scene.lights.size(), 4);
  const uint32_t size = block.size;
  for (const BlockMember& m : block.members) {
    const std::string& name = m.name;
    bool ok = true;
    if (name == "model_view" || name == "projection" || name == "normal_matrix") {
      auto f = mat_floats(name == "model_view" ? model_view : name == "projection" ? scene.projection() : normal_matrix);
      ok = write_member(base, size, block, name, f.data(), 64, 0, error);
    } else if (name == "viewport") {
      float viewport[4] = {float(scene.width), float(scene.height), 1.0f / scene.width, 1.0f / scene.height};
      ok = write_member(base, size, block, name, viewport, 16, 0, error);
    } else if (name == "light_position" || name == "light_color") {
      size_t slots = std::max<uint32_t>(m.array_size, 1);
      if (count > slots) {
        *error = {RenderErrorKind::BadInput, "the shader's Frame has " + std::to_string(slots) +
                                                 " light slot(s) but the scene has " + std::to_string(count) + " lights"};
        return false;
      }
      for (size_t i = 0; i < count && ok; ++i) {
        const Light& l = scene.lights[i];
        float v[4];
        if (name == "light_color") {
          v[0] = float(l.color.x); v[1] = float(l.color.y); v[2] = float(l.color.z); v[3] = float(l.range);
        } else if (l.directional) {
          Vec3 d = normalize(transform_direction(view, normalize(l.direction)));
          v[0] = float(d.x); v[1] = float(d.y); v[2] = float(d.z); v[3] = 0;
        } else {
          Vec3 p = transform_point(view, l.position);
          v[0] = float(p.x); v[1] = float(p.y); v[2] = float(p.z); v[3] = 1;
        }
        ok = write_member(base, size, block, name, v, 16, uint32_t(i), error);
      }
    } else if (name == "light_spot" || name == "light_spot_params") {
      // Spot cones (Godot's SpotLight3D model): axis and cos(half angle); exponent and "is a spot".
      for (size_t i = 0; i < count && ok; ++i) {
        const Light& l = scene.lights[i];
        float v[4] = {0, 0, 0, 0};
        if (name == "light_spot" && l.spot()) {
          Vec3 axis = normalize(transform_direction(view, normalize(l.spot_direction)));
          v[0] = float(axis.x); v[1] = float(axis.y); v[2] = float(axis.z);
          v[3] = float(std::cos(l.spot_angle_degrees * 3.14159265358979323846 / 180));
        } else if (name == "light_spot_params") {
          v[0] = float(l.spot_attenuation);
          v[1] = l.spot() ? 1.0f : 0.0f;
        }
        ok = write_member(base, size, block, name, v, 16, uint32_t(i), error);
      }
    } else if (name == "light_count") {
      int32_t light_count[4] = {int32_t(count), 0, 0, 0};
      ok = write_member(base, size, block, name, light_count, 16, 0, error);
    } else {
      *error = {RenderErrorKind::BadInput, "the Frame block member `" + name + "` is not in docs/shader-interface.md"};
      return false;
    }
    if (!ok) return false;
  }
  // A spot light drawn by shaders that read lights but were planned without spot lights would be
  // lit as a point light.
  const bool has_spot = std::any_of(scene.lights.begin(), scene.lights.begin() + long(count),
                                    [](const Light& l) { return l.spot(); });
  if (has_spot && find_member(block, "light_position") && !find_member(block, "light_spot")) {
    *error = {RenderErrorKind::BadInput, "the scene has a spot light but the shaders were planned without spot lights "
                                         "(give the scene description `lights.spot`, docs/scene.md)"};
    return false;
  }
  return true;
}

bool fill_material(uint8_t* base, const ResourceBinding& block, const PassInput& pass, RenderError* error) {
  for (const BlockValue& v : pass.material) {
    const BlockMember* m = find_member(block, v.member);
    if (!m) {
      *error = {RenderErrorKind::BadInput, "material block `" + block.name + "` has no member `" + v.member + "`"};
      return false;
    }
    if (!write_member(base, block.size, block, v.member, v.values.data(),
                      uint32_t(v.values.size() * sizeof(float)), 0, error))
      return false;
  }
  // Every member the shaders read must have been given a value: none is left a silent zero.
  for (const BlockMember& m : block.members) {
    bool given = std::any_of(pass.material.begin(), pass.material.end(),
                             [&](const BlockValue& v) { return v.member == m.name; });
    if (!given) {
      *error = {RenderErrorKind::BadInput, "material block `" + block.name + "` member `" + m.name + "` has no value"};
      return false;
    }
  }
  return true;
}

namespace {

// --- pipeline state -------------------------------------------------------------------------

VkDescriptorType descriptor_type(const std::string& kind) {
  if (kind == "uniform_buffer") return VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  if (kind == "texture") return VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE;
  if (kind == "sampler") return VK_DESCRIPTOR_TYPE_SAMPLER;
  return VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
}

// The union of both stages' set-0 resources, keyed by binding, with the stages that use each.
struct BindingUse {
  ResourceBinding resource;
  VkShaderStageFlags stages = 0;
  ResourceSpec spec;  // what it stands for (bound_resource)
};

bool collect_bindings(const PassInput& pass, std::map<uint32_t, BindingUse>* out, RenderError* error) {
  auto add = [&](const Reflection& r, VkShaderStageFlags stage) {
    for (const ResourceBinding& res : r.resources) {
      if (res.set != 0) {
        *error = {RenderErrorKind::BadInput, "resource `" + res.name + "` is in set " + std::to_string(res.set) +
                                                 "; the interface puts everything in set 0"};
        return false;
      }
      auto it = out->find(res.binding);
      if (it == out->end()) {
        (*out)[res.binding] = {res, stage};
      } else {
        if (it->second.resource.kind != res.kind) {
          *error = {RenderErrorKind::BadInput, "binding " + std::to_string(res.binding) +
                                                   " has different kinds in the vertex and fragment stage"};
          return false;
        }
        it->second.stages |= stage;
        if (it->second.resource.members.size() < res.members.size()) it->second.resource = res;
      }
    }
    return true;
  };
  return add(pass.vertex.reflection, VK_SHADER_STAGE_VERTEX_BIT) &&
         add(pass.fragment.reflection, VK_SHADER_STAGE_FRAGMENT_BIT);
}

}  // namespace

// The resource a reflected binding stands for: the pass plan's entry with that binding number
// (its name must match), or, for shaders that come without a plan, the table's by name.
bool bound_resource(const PassInput& in, const ResourceBinding& res, ResourceSpec* out, RenderError* error) {
  if (!in.plan_known) {
    if (res.kind == "uniform_buffer" && res.name == in.material_block) {
      *out = make_resource(ResourceId::Material);
      return true;
    }
    if (resource_for_name(res.name, out)) return true;
    *error = {RenderErrorKind::BadInput, "unknown " + res.kind + " `" + res.name + "` at binding " +
                                             std::to_string(res.binding) + " (docs/shader-interface.md lists them)"};
    return false;
  }
  for (const ResourceSpec& spec : in.resources) {
    int b = int(res.binding);
    bool at = spec.binding == b || spec.sampler_binding == b || spec.block_binding == b;
    if (!at) continue;
    const std::string& expected = spec.binding == b ? spec.name : spec.sampler_binding == b ? spec.sampler : spec.block;
    if (expected != res.name) {
      *error = {RenderErrorKind::BadInput, "binding " + std::to_string(b) + " is `" + res.name + "` in the shader but `" +
                                               expected + "` in the " + in.material_block + " pass plan"};
      return false;
    }
    *out = spec;
    return true;
  }
  *error = {RenderErrorKind::BadInput, "the shader declares `" + res.name + "` at binding " +
                                           std::to_string(res.binding) + ", which the " + in.material_block +
                                           " pass plan does not list"};
  return false;
}

// --- device selection ---------------------------------------------------------------------------

std::unique_ptr<Renderer> Renderer::create(const std::string& device_filter, RenderError* error) {
  // The loader is opened here, on the first render, not at start-up (see vulkan_util.h).
  if (volkInitialize() != VK_SUCCESS) {
    *error = {RenderErrorKind::EnvironmentMissing, kNoVulkanLoaderMessage};
    return nullptr;
  }
  auto vk = std::make_unique<Impl>();
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "toonc";
  app.apiVersion = VK_API_VERSION_1_1;
  VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ici.pApplicationInfo = &app;
  VkResult r = vkCreateInstance(&ici, nullptr, &vk->instance);
  if (r != VK_SUCCESS) {
    // VK_ERROR_INCOMPATIBLE_DRIVER is what the loader says when it finds no ICD at all.
    vk->instance = VK_NULL_HANDLE;
    *error = {RenderErrorKind::EnvironmentMissing, kNoVulkanDeviceMessage};
    return nullptr;
  }
  volkLoadInstance(vk->instance);
  keep_vulkan_drivers_named_for_leak_reports();
  uint32_t count = 0;
  vkEnumeratePhysicalDevices(vk->instance, &count, nullptr);
  std::vector<VkPhysicalDevice> devices(count);
  if (count) vkEnumeratePhysicalDevices(vk->instance, &count, devices.data());
  if (count == 0) {
    *error = {RenderErrorKind::EnvironmentMissing, kNoVulkanDeviceMessage};
    return nullptr;
  }
  std::vector<std::string> names;
  int chosen = -1;
  for (uint32_t i = 0; i < count; ++i) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(devices[i], &p);
    names.push_back(p.deviceName);
  }
  auto pick = [&](const std::string& needle) {
    for (size_t i = 0; i < names.size(); ++i)
      if (names[i].find(needle) != std::string::npos) return int(i);
    return -1;
  };
  if (!device_filter.empty()) {
    chosen = pick(device_filter);
    if (chosen < 0) {
      std::string list;
      for (auto& n : names) list += (list.empty() ? "" : ", ") + n;
      *error = {RenderErrorKind::EnvironmentMissing,
                "environment missing: no Vulkan device named `" + device_filter + "` (found: " + list + ")"};
      return nullptr;
    }
  } else {
    chosen = pick("llvmpipe");
    if (chosen < 0) chosen = 0;
  }
  vk->physical = devices[chosen];
  vk->name = names[chosen];
  VkPhysicalDeviceProperties props;
  vkGetPhysicalDeviceProperties(vk->physical, &props);
  vk->limits = props.limits;
  vkGetPhysicalDeviceMemoryProperties(vk->physical, &vk->memory_props);

  uint32_t qcount = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(vk->physical, &qcount, nullptr);
  std::vector<VkQueueFamilyProperties> families(qcount);
  vkGetPhysicalDeviceQueueFamilyProperties(vk->physical, &qcount, families.data());
  bool found = false;
  for (uint32_t i = 0; i < qcount; ++i)
    if (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) {
      vk->queue_family = i;
      found = true;
      break;
    }
  if (!found) {
    *error = {RenderErrorKind::EnvironmentMissing,
              "environment missing: Vulkan device `" + vk->name + "` has no graphics queue"};
    return nullptr;
  }
  float priority = 1;
  VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qci.queueFamilyIndex = vk->queue_family;
  qci.queueCount = 1;
  qci.pQueuePriorities = &priority;
  VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &qci;
  r = vkCreateDevice(vk->physical, &dci, nullptr, &vk->device);
  if (r != VK_SUCCESS) {
    vk->device = VK_NULL_HANDLE;
    *error = {RenderErrorKind::VulkanFailure, vk_error("vkCreateDevice", r)};
    return nullptr;
  }
  vkGetDeviceQueue(vk->device, vk->queue_family, 0, &vk->queue);
  return std::unique_ptr<Renderer>(new Renderer(std::move(vk)));
}

PassInput* RenderInput::find(PassRole role) {
  for (PassInput& p : passes)
    if (p.role == role) return &p;
  return nullptr;
}

const PassInput* RenderInput::find(PassRole role) const { return const_cast<RenderInput*>(this)->find(role); }

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::~Renderer() = default;
const std::string& Renderer::device_name() const { return impl_->name; }

// --- one render ---------------------------------------------------------------------------------

namespace {

// Per-pass objects that outlive recording.
struct PassObjects {
  const PassInput* input = nullptr;
  std::map<uint32_t, BindingUse> bindings;
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  Buffer material;
  std::vector<VkDescriptorSet> sets;  // one per scene object
};

}  // namespace

bool Renderer::render(const Scene& scene, const RenderInput& input, const RenderOptions& options,
                      RenderOutput* output, RenderError* error) {
  Impl& vk = *impl_;
  auto start = Clock::now();
  *error = {};
  if (input.passes.empty() || input.passes.front().role != PassRole::Surface) {
    *error = {RenderErrorKind::BadInput, "nothing to render: the first pass must be a surface (toon) pass"};
    return false;
  }
  const uint32_t W = uint32_t(scene.width), H = uint32_t(scene.height);
  if (scene.width < 1 || scene.height < 1 || W > vk.limits.maxFramebufferWidth ||
      H > vk.limits.maxFramebufferHeight) {
    *error = {RenderErrorKind::Unsupported, "image size " + std::to_string(scene.width) + "x" +
                                             std::to_string(scene.height) + " is outside the device's limits"};
    return false;
  }
  int samples = options.samples;
  if (samples != 1 && samples != 2 && samples != 4 && samples != 8) {
    *error = {RenderErrorKind::BadInput, "MSAA samples must be 1, 2, 4 or 8"};
    return false;
  }
  VkSampleCountFlagBits sbits = sample_bits(samples);
  if (!(vk.limits.framebufferColorSampleCounts & sbits) || !(vk.limits.framebufferDepthSampleCounts & sbits)) {
    *error = {RenderErrorKind::Unsupported, std::to_string(samples) + "x MSAA is not supported by " + vk.name};
    return false;
  }
  Cleanup cleanup;
  VkDevice dev = vk.device;
  const VkFormat color_format = options.float_target ? VK_FORMAT_R32G32B32A32_SFLOAT : VK_FORMAT_R8G8B8A8_SRGB;
  const VkFormat depth_format = VK_FORMAT_D32_SFLOAT;
  const uint32_t texel_bytes = options.float_target ? 16 : 4;

  // Targets: the (multisampled) color and depth, and a single-sample resolve image when MSAA.
  Image color, depth, resolve;
  VkImageUsageFlags color_usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                  (samples == 1 ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0);
  if (!make_image(vk, cleanup, W, H, color_format, sbits, color_usage, VK_IMAGE_ASPECT_COLOR_BIT, &color, error) ||
      !make_image(vk, cleanup, W, H, depth_format, sbits, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                  VK_IMAGE_ASPECT_DEPTH_BIT, &depth, error))
    return false;
  if (samples > 1 &&
      !make_image(vk, cleanup, W, H, color_format, VK_SAMPLE_COUNT_1_BIT,
                  VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, VK_IMAGE_ASPECT_COLOR_BIT,
                  &resolve, error))
    return false;
  const Image& final_image = samples > 1 ? resolve : color;

  // Render pass: clear color and depth, toon then outline in one subpass, resolve at the end.
  VkAttachmentDescription atts[3]{};
  atts[0].format = color_format;
  atts[0].samples = sbits;
  atts[0].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  atts[0].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  atts[0].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  atts[0].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  atts[0].initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  atts[0].finalLayout = samples > 1 ? VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL : VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  atts[1] = atts[0];
  atts[1].format = depth_format;
  atts[1].storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  atts[1].finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  atts[2] = atts[0];
  atts[2].samples = VK_SAMPLE_COUNT_1_BIT;
  atts[2].loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  atts[2].finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  VkAttachmentReference color_ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkAttachmentReference depth_ref{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  VkAttachmentReference resolve_ref{2, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &color_ref;
  subpass.pDepthStencilAttachment = &depth_ref;
  subpass.pResolveAttachments = samples > 1 ? &resolve_ref : nullptr;
  // Make the color writes (and the resolve) visible to the readback copy after the pass.
  VkSubpassDependency dep{};
  dep.srcSubpass = 0;
  dep.dstSubpass = VK_SUBPASS_EXTERNAL;
  dep.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  dep.dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  dep.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  dep.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  VkRenderPassCreateInfo rpi{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  rpi.attachmentCount = samples > 1 ? 3 : 2;
  rpi.pAttachments = atts;
  rpi.subpassCount = 1;
  rpi.pSubpasses = &subpass;
  rpi.dependencyCount = 1;
  rpi.pDependencies = &dep;
  VkRenderPass render_pass;
  VkResult r = vkCreateRenderPass(dev, &rpi, nullptr, &render_pass);
  if (r != VK_SUCCESS) {
    *error = {RenderErrorKind::VulkanFailure, vk_error("vkCreateRenderPass", r)};
    return false;
  }
  cleanup.add([dev, render_pass] { vkDestroyRenderPass(dev, render_pass, nullptr); });
  VkImageView fb_views[3] = {color.view, depth.view, resolve.view};
  VkFramebufferCreateInfo fbi{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  fbi.renderPass = render_pass;
  fbi.attachmentCount = rpi.attachmentCount;
  fbi.pAttachments = fb_views;
  fbi.width = W;
  fbi.height = H;
  fbi.layers = 1;
  VkFramebuffer framebuffer;
  r = vkCreateFramebuffer(dev, &fbi, nullptr, &framebuffer);
  if (r != VK_SUCCESS) {
    *error = {RenderErrorKind::VulkanFailure, vk_error("vkCreateFramebuffer", r)};
    return false;
  }
  cleanup.add([dev, framebuffer] { vkDestroyFramebuffer(dev, framebuffer, nullptr); });

  // Meshes: one vertex + index buffer per object and per hull variant.
  std::vector<MeshBuffers> meshes(scene.objects.size());
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& obj = scene.objects[i];
    Mesh mesh = object_mesh(obj);
    for (const PassInput& pass : input.passes)
      if (!check_vertex_colors(pass, mesh, error)) return false;
    Mesh hull = obj.smooth_hull ? smooth_normals_for_hull(mesh) : mesh;
    MeshBuffers& mb = meshes[i];
    size_t vbytes = mesh.vertices.size() * sizeof(Vertex), ibytes = mesh.indices.size() * 4;
    if (!make_buffer(vk, cleanup, vbytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, &mb.vertices, error) ||
        !make_buffer(vk, cleanup, ibytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, &mb.indices, error) ||
        !make_buffer(vk, cleanup, vbytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, &mb.hull_vertices, error))
      return false;
    std::memcpy(mb.vertices.mapped, mesh.vertices.data(), vbytes);
    std::memcpy(mb.hull_vertices.mapped, hull.vertices.data(), vbytes);
    std::memcpy(mb.indices.mapped, mesh.indices.data(), ibytes);
    mb.index_count = uint32_t(mesh.indices.size());
  }

  // Shared sampled resources, created only when some shader declares them.
  std::vector<PassObjects> passes;
  for (const PassInput& in : input.passes) passes.push_back({&in});
  auto is_outline = [&](const PassObjects& p) { return p.input->role == PassRole::Hull; };
  bool need_lut = false, need_shadow = false, need_hatch = false;
  std::set<ResourceId> need_maps;
  uint32_t frame_size = 0, shadow_block_size = 0;
  for (PassObjects& p : passes) {
    if (!collect_bindings(*p.input, &p.bindings, error)) return false;
    bool pass_lut = false, pass_shadow = false, pass_hatch = false;
    for (auto& [b, use] : p.bindings) {
      if (!bound_resource(*p.input, use.resource, &use.spec, error)) return false;
      ResourceId id = use.spec.id;
      bool block = use.resource.kind == "uniform_buffer";
      if (id == ResourceId::BandCurve) pass_lut = true;
      if (id == ResourceId::ShadowMap) pass_shadow = true, need_shadow = need_shadow || !block;
      if (id == ResourceId::Frame) frame_size = std::max(frame_size, use.resource.size);
      if (id == ResourceId::ShadowMap && block) shadow_block_size = std::max(shadow_block_size, use.resource.size);
      if (id == ResourceId::HatchPattern) pass_hatch = true;
      if (is_map(id)) need_maps.insert(id);
    }
    // The hatch pass, or the toon pass with hatching folded in (render/hatch_pass.inc).
    if (!check_pass_hatch_pattern(*p.input, pass_hatch, error)) return false;
    need_hatch = need_hatch || pass_hatch;
    // The plan and the emitted shader must agree on the optional resources.
    const PassInput& in = *p.input;
    if (in.plan_known && (in.band_curve_texture != pass_lut || in.shadow_map != pass_shadow)) {
      *error = {RenderErrorKind::BadInput,
                "the " + in.material_block + " pass plan says band_curve_texture=" +
                    (in.band_curve_texture ? "true" : "false") + ", shadow_map=" + (in.shadow_map ? "true" : "false") +
                    " but its shaders declare " + (pass_lut ? "" : "no ") + "band curve and " +
                    (pass_shadow ? "" : "no ") + "shadow resources"};
      return false;
    }
    need_lut = need_lut || pass_lut;
  }
  if (!check_hatch_pattern(input, need_hatch, error)) return false;
  if (need_lut && input.band_lut.size() < 2) {
    *error = {RenderErrorKind::BadInput, "the shader samples `band_curve` but no band LUT was given"};
    return false;
  }

  // Frame blocks: one per object, shared by both passes (the same values in every pass).
  std::vector<Buffer> frames(scene.objects.size());
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    if (!make_buffer(vk, cleanup, frame_size, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, &frames[i], error)) return false;
  }

  Image lut;
  Buffer lut_staging, shadow_block;
  VkSampler lut_sampler = VK_NULL_HANDLE;
  auto make_sampler = [&](VkFilter filter, VkSampler* out) {
    VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    si.magFilter = si.minFilter = filter;
    si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    si.maxLod = 0;
    VkResult sr = vkCreateSampler(dev, &si, nullptr, out);
    if (sr != VK_SUCCESS) {
      *error = {RenderErrorKind::VulkanFailure, vk_error("vkCreateSampler", sr)};
      return false;
    }
    VkSampler s = *out;
    cleanup.add([dev, s] { vkDestroySampler(dev, s, nullptr); });
    return true;
  };
  if (need_lut) {
    uint32_t n = uint32_t(input.band_lut.size());
    if (!make_image(vk, cleanup, n, 1, VK_FORMAT_R32_SFLOAT, VK_SAMPLE_COUNT_1_BIT,
                    VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, VK_IMAGE_ASPECT_COLOR_BIT, &lut,
                    error) ||
        !make_buffer(vk, cleanup, n * 4, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, &lut_staging, error) ||
        !make_sampler(VK_FILTER_LINEAR, &lut_sampler))
      return false;
    std::memcpy(lut_staging.mapped, input.band_lut.data(), n * 4);
  }
  // Light 0's depth map, drawn first (render/shadow_pass.h).
  ShadowMap shadow_map;
  if ((need_shadow || shadow_block_size > 0) && !make_shadow_map(vk, cleanup, scene, options.shadow, &shadow_map, error))
    return false;
  HatchPatternResources hatch;
  if (need_hatch && !make_hatch_pattern(vk, cleanup, input.hatch_pattern, &hatch, error)) return false;
  // The texture maps a pass binds, each once, with the plan's sampler state.
  std::map<ResourceId, SampledTexture> maps;
  for (ResourceId id : need_maps) {
    const TextureInput* t = nullptr;
    for (const TextureInput& m : input.maps)
      if (m.id == id) t = &m;
    if (!t || t->image.empty()) {
      *error = {RenderErrorKind::BadInput, "the shader samples `" + make_resource(id).name + "` but no image was given"};
      return false;
    }
    if (!make_sampled_texture(vk, cleanup, t->image, t->srgb, t->filter, t->address, &maps[id], error)) return false;
  }
  if (shadow_block_size > 0) {
    if (!make_buffer(vk, cleanup, shadow_block_size, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, &shadow_block, error))
      return false;
  }

  // Descriptor pool big enough for every pass x object.
  uint32_t set_count = uint32_t(passes.size() * std::max<size_t>(scene.objects.size(), 1));
  VkDescriptorPoolSize pool_sizes[4] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, set_count * 4},
                                        {VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, set_count * 4},
                                        {VK_DESCRIPTOR_TYPE_SAMPLER, set_count * 4},
                                        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, set_count * 4}};
  VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  dpi.maxSets = set_count;
  dpi.poolSizeCount = 4;
  dpi.pPoolSizes = pool_sizes;
  VkDescriptorPool pool;
  r = vkCreateDescriptorPool(dev, &dpi, nullptr, &pool);
  if (r != VK_SUCCESS) {
    *error = {RenderErrorKind::VulkanFailure, vk_error("vkCreateDescriptorPool", r)};
    return false;
  }
  cleanup.add([dev, pool] { vkDestroyDescriptorPool(dev, pool, nullptr); });

  for (size_t pi = 0; pi < passes.size(); ++pi) {
    PassObjects& p = passes[pi];
    const PassInput& in = *p.input;
    // Layout from the reflection.
    std::vector<VkDescriptorSetLayoutBinding> lbs;
    for (auto& [b, use] : p.bindings)
      lbs.push_back({b, descriptor_type(use.resource.kind), 1, use.stages, nullptr});
    VkDescriptorSetLayoutCreateInfo li{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    li.bindingCount = uint32_t(lbs.size());
    li.pBindings = lbs.data();
    r = vkCreateDescriptorSetLayout(dev, &li, nullptr, &p.set_layout);
    if (r != VK_SUCCESS) {
      *error = {RenderErrorKind::VulkanFailure, vk_error("vkCreateDescriptorSetLayout", r)};
      return false;
    }
    VkDescriptorSetLayout sl = p.set_layout;
    cleanup.add([dev, sl] { vkDestroyDescriptorSetLayout(dev, sl, nullptr); });
    VkPipelineLayoutCreateInfo pli{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    pli.setLayoutCount = 1;
    pli.pSetLayouts = &p.set_layout;
    r = vkCreatePipelineLayout(dev, &pli, nullptr, &p.layout);
    if (r != VK_SUCCESS) {
      *error = {RenderErrorKind::VulkanFailure, vk_error("vkCreatePipelineLayout", r)};
      return false;
    }
    VkPipelineLayout pl = p.layout;
    cleanup.add([dev, pl] { vkDestroyPipelineLayout(dev, pl, nullptr); });

    VkShaderModule vs, fs;
    if (!make_shader(vk, cleanup, in.vertex, &vs, error) || !make_shader(vk, cleanup, in.fragment, &fs, error))
      return false;
    PipelineDesc desc{render_pass, p.layout, vs, fs, spirv_entry_point(in.vertex.spirv),
                      spirv_entry_point(in.fragment.spirv),
                      VkCullModeFlags(is_outline(p) ? VK_CULL_MODE_FRONT_BIT : VK_CULL_MODE_BACK_BIT), sbits, W, H};
    desc.blend_over = in.role == PassRole::Overlay;
    if (scene.camera.reversed_z) desc.depth_compare = VK_COMPARE_OP_GREATER_OR_EQUAL;
    if (!make_pipeline(vk, cleanup, desc, &p.pipeline, error)) return false;

    // The material block, filled by member name.
    const ResourceBinding* material_res = nullptr;
    for (auto& [b, use] : p.bindings)
      if (use.resource.kind == "uniform_buffer" && use.resource.name == in.material_block) material_res = &use.resource;
    if (!in.material.empty() && !material_res) {
      *error = {RenderErrorKind::BadInput, "the shaders declare no uniform block `" + in.material_block + "`"};
      return false;
    }
    if (material_res) {
      if (!make_buffer(vk, cleanup, material_res->size, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, &p.material, error) ||
          !fill_material(static_cast<uint8_t*>(p.material.mapped), *material_res, in, error))
        return false;
    }

    // One descriptor set per object; every declared binding is written, unknown names refused.
    for (size_t oi = 0; oi < scene.objects.size(); ++oi) {
      VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
      ai.descriptorPool = pool;
      ai.descriptorSetCount = 1;
      ai.pSetLayouts = &p.set_layout;
      VkDescriptorSet set;
      r = vkAllocateDescriptorSets(dev, &ai, &set);
      if (r != VK_SUCCESS) {
        *error = {RenderErrorKind::VulkanFailure, vk_error("vkAllocateDescriptorSets", r)};
        return false;
      }
      p.sets.push_back(set);
      std::vector<VkDescriptorBufferInfo> buffer_infos;
      std::vector<VkDescriptorImageInfo> image_infos;
      buffer_infos.reserve(p.bindings.size());
      image_infos.reserve(p.bindings.size());
      std::vector<VkWriteDescriptorSet> writes;
      for (auto& [b, use] : p.bindings) {
        const ResourceBinding& res = use.resource;
        VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w.dstSet = set;
        w.dstBinding = b;
        w.descriptorCount = 1;
        w.descriptorType = descriptor_type(res.kind);
        const ResourceId id = use.spec.id;
        if (res.kind == "uniform_buffer") {
          const Buffer* buf = nullptr;
          if (id == ResourceId::Frame) {
            buf = &frames[oi];
            if (!fill_frame(static_cast<uint8_t*>(frames[oi].mapped), res, scene, scene.objects[oi], error))
              return false;
          } else if (id == ResourceId::Material) {
            buf = &p.material;
          } else if (id == ResourceId::ShadowMap) {
            buf = &shadow_block;
            if (!fill_shadow_block(static_cast<uint8_t*>(shadow_block.mapped), res, scene, shadow_map, options.shadow,
                                   error))
              return false;
          } else {
            *error = {RenderErrorKind::BadInput, "unknown uniform block `" + res.name + "` at binding " +
                                                     std::to_string(b) + " (docs/shader-interface.md lists them)"};
            return false;
          }
          buffer_infos.push_back({buf->buffer, 0, VK_WHOLE_SIZE});
          w.pBufferInfo = &buffer_infos.back();
        } else {
          VkDescriptorImageInfo ii{};
          bool is_lut = id == ResourceId::BandCurve, is_shadow = id == ResourceId::ShadowMap;
          const SampledTexture* sampled = id == ResourceId::HatchPattern ? &hatch
                                          : maps.count(id)               ? &maps.at(id)
                                                                         : nullptr;
          if (sampled) {
            if (res.kind != "sampler") ii.imageView = sampled->image.view, ii.imageLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
            if (res.kind != "texture") ii.sampler = sampled->sampler;
            image_infos.push_back(ii);
            w.pImageInfo = &image_infos.back();
            writes.push_back(w);
            continue;
          }
          if (!is_lut && !is_shadow) {
            *error = {RenderErrorKind::BadInput,
                      "unknown " + res.kind + " `" + res.name + "` at binding " + std::to_string(b)};
            return false;
          }
          if (res.kind != "sampler") {
            ii.imageView = is_lut ? lut.view : shadow_map.depth.view;
            ii.imageLayout = is_lut ? VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL
                                    : VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL;
          }
          if (res.kind != "texture") ii.sampler = is_lut ? lut_sampler : shadow_map.sampler;
          image_infos.push_back(ii);
          w.pImageInfo = &image_infos.back();
        }
        writes.push_back(w);
      }
      vkUpdateDescriptorSets(dev, uint32_t(writes.size()), writes.data(), 0, nullptr);
    }
  }

  // Readback buffer.
  Buffer readback;
  if (!make_buffer(vk, cleanup, VkDeviceSize(W) * H * texel_bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, &readback,
                   error))
    return false;

  // Command buffer.
  VkCommandPoolCreateInfo cpi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  cpi.queueFamilyIndex = vk.queue_family;
  VkCommandPool cmd_pool;
  r = vkCreateCommandPool(dev, &cpi, nullptr, &cmd_pool);
  if (r != VK_SUCCESS) {
    *error = {RenderErrorKind::VulkanFailure, vk_error("vkCreateCommandPool", r)};
    return false;
  }
  cleanup.add([dev, cmd_pool] { vkDestroyCommandPool(dev, cmd_pool, nullptr); });
  VkCommandBufferAllocateInfo cai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  cai.commandPool = cmd_pool;
  cai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  cai.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VkCommandBufferBeginInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  cbi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  if (vkAllocateCommandBuffers(dev, &cai, &cmd) != VK_SUCCESS || vkBeginCommandBuffer(cmd, &cbi) != VK_SUCCESS) {
    *error = {RenderErrorKind::VulkanFailure, "cannot record a command buffer"};
    return false;
  }

  if (need_lut) {
    image_barrier(cmd, lut.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0, VK_ACCESS_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
    VkBufferImageCopy copy{};
    copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    copy.imageExtent = {uint32_t(input.band_lut.size()), 1, 1};
    vkCmdCopyBufferToImage(cmd, lut_staging.buffer, lut.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
    image_barrier(cmd, lut.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                  VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT,
                  VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT);
  }
  if (need_shadow) record_shadow_pass(cmd, scene, shadow_map, meshes);
  if (need_hatch) record_hatch_upload(cmd, hatch);
  for (const auto& [id, texture] : maps) record_texture_upload(cmd, texture);

  VkClearValue clears[2]{};
  clears[0].color = {{float(scene.background.x), float(scene.background.y), float(scene.background.z),
                      options.clear_alpha}};
  clears[1].depthStencil = {scene.camera.reversed_z ? 0.0f : 1.0f, 0};  // the far plane
  VkRenderPassBeginInfo rbi{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  rbi.renderPass = render_pass;
  rbi.framebuffer = framebuffer;
  rbi.renderArea = {{0, 0}, {W, H}};
  rbi.clearValueCount = 2;
  rbi.pClearValues = clears;
  vkCmdBeginRenderPass(cmd, &rbi, VK_SUBPASS_CONTENTS_INLINE);
  for (size_t pi = 0; pi < passes.size(); ++pi) {
    PassObjects& p = passes[pi];
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.pipeline);
    for (size_t oi = 0; oi < scene.objects.size(); ++oi) {
      if (is_outline(p) && !scene.objects[oi].outline) continue;
      const MeshBuffers& mb = meshes[oi];
      VkDeviceSize zero = 0;
      vkCmdBindVertexBuffers(cmd, 0, 1, is_outline(p) ? &mb.hull_vertices.buffer : &mb.vertices.buffer, &zero);
      vkCmdBindIndexBuffer(cmd, mb.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.layout, 0, 1, &p.sets[oi], 0, nullptr);
      vkCmdDrawIndexed(cmd, mb.index_count, 1, 0, 0, 0);
    }
  }
  vkCmdEndRenderPass(cmd);

  VkBufferImageCopy copy{};
  copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  copy.imageExtent = {W, H, 1};
  vkCmdCopyImageToBuffer(cmd, final_image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.buffer, 1, &copy);
  VkBufferMemoryBarrier host_barrier{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
  host_barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  host_barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  host_barrier.srcQueueFamilyIndex = host_barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  host_barrier.buffer = readback.buffer;
  host_barrier.size = VK_WHOLE_SIZE;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0, nullptr, 1,
                       &host_barrier, 0, nullptr);
  VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  if (vkEndCommandBuffer(cmd) != VK_SUCCESS || vkCreateFence(dev, &fci, nullptr, &fence) != VK_SUCCESS) {
    *error = {RenderErrorKind::VulkanFailure, "cannot finish the command buffer or create a fence"};
    return false;
  }
  cleanup.add([dev, fence] { vkDestroyFence(dev, fence, nullptr); });
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd;
  auto gpu_start = Clock::now();
  r = vkQueueSubmit(vk.queue, 1, &submit, fence);
  if (r != VK_SUCCESS) {
    *error = {RenderErrorKind::VulkanFailure, vk_error("vkQueueSubmit", r)};
    return false;
  }
  r = vkWaitForFences(dev, 1, &fence, VK_TRUE, 60ull * 1000 * 1000 * 1000);
  if (r != VK_SUCCESS) {
    vkDeviceWaitIdle(dev);
    *error = {RenderErrorKind::VulkanFailure, vk_error("vkWaitForFences", r)};
    return false;
  }
  output->gpu_ms = ms_since(gpu_start);

  // Readback.
  output->image = ImageRGBA8(scene.width, scene.height);
  output->linear.clear();
  if (options.float_target) {
    const float* f = static_cast<const float*>(readback.mapped);
    output->linear.assign(f, f + size_t(W) * H * 4);
    for (size_t i = 0; i < size_t(W) * H; ++i) {
      for (int c = 0; c < 3; ++c) output->image.pixels[i * 4 + c] = linear_to_srgb8(f[i * 4 + c]);
      float a = std::isfinite(f[i * 4 + 3]) ? std::clamp(f[i * 4 + 3], 0.0f, 1.0f) : 0.0f;
      output->image.pixels[i * 4 + 3] = uint8_t(std::lround(a * 255));
    }
  } else {
    std::memcpy(output->image.pixels.data(), readback.mapped, size_t(W) * H * 4);
  }
  output->total_ms = ms_since(start);
  return true;
}

bool check_vertex_colors(const PassInput& pass, const Mesh& mesh, RenderError* error) {
  if (!pass.reads_vertex_colors || mesh.has_colors) return true;
  *error = {RenderErrorKind::BadInput, "the preset's controls read vertex colors (maps.control: \"vertex.*\"), but the mesh `" +
                                           mesh.name + "` has none; paint vertex colors or read the control map instead"};
  return false;
}

std::string spirv_entry_point(const std::vector<uint32_t>& spirv) {
  // Header is 5 words; each instruction starts with (word count << 16) | opcode.
  size_t i = 5;
  while (i < spirv.size()) {
    uint32_t words = spirv[i] >> 16, opcode = spirv[i] & 0xffff;
    if (words == 0 || i + words > spirv.size()) break;  // truncated: no entry point to read
    if (opcode == 15 && words > 3) {  // OpEntryPoint: model, id, name (literal string), interface...
      const char* s = reinterpret_cast<const char*>(&spirv[i + 3]);
      size_t max_len = (words - 3) * 4;
      return std::string(s, strnlen(s, max_len));
    }
    i += words;
  }
  return "main";
}

uint8_t linear_to_srgb8(float v) {
  if (!(v > 0)) return 0;  // also NaN
  if (v >= 1) return 255;
  double s = v <= 0.0031308 ? v * 12.92 : 1.055 * std::pow(double(v), 1 / 2.4) - 0.055;
  return uint8_t(std::lround(s * 255));
}

ImageRGBA8 opaque_srgb_image(int width, int height, const std::vector<float>& rgba) {
  ImageRGBA8 image(width, height);
  for (size_t i = 0; i < size_t(width) * height; ++i) {
    for (int c = 0; c < 3; ++c) image.pixels[i * 4 + c] = linear_to_srgb8(rgba[i * 4 + c]);
    image.pixels[i * 4 + 3] = 255;
  }
  return image;
}

}  // namespace toonc::render
