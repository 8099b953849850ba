// A headless Vulkan renderer for toonc's emitted shaders (docs/rendering.md). It draws a Scene
// with a list of passes, each over one interface (PassInput: two stages, a material block and a
// PassRole that fixes its pipeline state), in order into an offscreen R8G8B8A8_SRGB (or RGBA32F)
// color target with a D32 depth buffer, optional MSAA, and reads the picture back: for a preset
// that is the toon pass, the hatch pass when there is one (alpha-blended over it,
// docs/hatching.md) and the outline pass (inverted hull, front faces culled). Each binding the
// shaders' reflection declares is matched to the pass plan's resource list by its number
// (plan/resources.h: the one table of resources and bindings), and bound by that resource's id:
// the band LUT, the hatch pattern, the shadow map and the texture maps; shaders without a plan
// are matched by the table's names.
//
// Cast shadows: when a pass declares `shadow_map`, a depth pass from light 0 draws every object
// into a D32 map first (render/shadow_pass.h: orthographic fit to the scene for a directional
// light, a perspective frustum for a point light outside the scene's bounds), bound with its
// view_to_shadow matrix, bias and PCF radius (ShadowOptions; docs/rendering.md, "Cast shadows").
//
// What it does not do: windows. It never reports success without a real device: when the Vulkan
// loader finds no instance or device, create() fails with RenderErrorKind::EnvironmentMissing.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "image/image.h"
#include "plan/resources.h"
#include "render/scene.h"
#include "validate/reflection.h"

namespace toonc::render {

// Unsupported: the request is valid but this device cannot do it (e.g. 8x MSAA on lavapipe).
enum class RenderErrorKind { None, EnvironmentMissing, BadInput, Unsupported, VulkanFailure };

struct RenderError {
  RenderErrorKind kind = RenderErrorKind::None;
  std::string message;  // one sentence
  explicit operator bool() const { return kind != RenderErrorKind::None; }
};

// The exact message for a machine without a Vulkan device (the CLI maps it to exit code 5).
extern const char* const kNoVulkanDeviceMessage;
extern const char* const kNoVulkanLoaderMessage;  // libvulkan.so.1 cannot be opened

// One compiled shader stage. The entry point is read from the SPIR-V itself.
struct ShaderModuleInput {
  std::vector<uint32_t> spirv;
  Reflection reflection;
};

// A value for a member of a uniform block, looked up by name in the block's reflection.
struct BlockValue {
  std::string member;
  std::vector<float> values;  // float: 1; color: 3 (linear), written into a vec3/vec4 member
};

// How a pass draws; everything else about a pass comes from its shaders' reflection.
enum class PassRole {
  Surface,  // the toon pass: depth test and write, back faces culled
  Overlay,  // the hatch layer: alpha-blended over what is drawn, depth test only, no depth write
  Hull,     // the outline: the object's hull mesh, front faces culled, only objects with `outline`
};

struct PassInput {
  PassRole role = PassRole::Surface;
  ShaderModuleInput vertex;
  ShaderModuleInput fragment;
  std::string material_block;          // "ToonMaterial" / "OutlineMaterial"
  std::vector<BlockValue> material;
  // What the pass plan promises; checked against the reflection (a mismatch is an error).
  // Hand-written test shaders leave `plan_known` false and are bound by reflection alone.
  bool plan_known = false;
  bool band_curve_texture = false;
  bool shadow_map = false;
  bool hatch_texture = false;
  std::vector<ResourceSpec> resources;  // the pass plan's, bindings allocated (when plan_known)
  bool reads_vertex_colors = false;     // a control reads vertex colors: every mesh must have them
};

// A texture map (plan/resources.h: BaseMap ... EmissionMap) with its pixels and sampler state.
struct TextureInput {
  ResourceId id = ResourceId::BaseMap;
  ImageRGBA8 image;
  bool srgb = false;
  TextureFilter filter = TextureFilter::Linear;
  TextureAddress address = TextureAddress::Repeat;
};

struct RenderInput {
  // Drawn in this order into one color and depth target; the first is the Surface pass. A
  // preset gives toon (Surface), hatch (Overlay, when it has one), outline (Hull).
  std::vector<PassInput> passes;
  std::vector<float> band_lut;  // bound at `band_curve` when a shader declares it
  ImageRGBA8 hatch_pattern;     // bound at `hatch_pattern` (mip chain built here, repeat sampler)
  std::vector<TextureInput> maps;  // bound where a pass's resources name them

  // The first pass with this role, or null.
  PassInput* find(PassRole role);
  const PassInput* find(PassRole role) const;
  PassInput& surface() { return *find(PassRole::Surface); }  // expects one
};

// The cast-shadow pass (docs/rendering.md, "Cast shadows"). Bias and filtering are the host's
// choice, not the preset's: they reach the shader through the Shadow block's shadow_params.
struct ShadowOptions {
  int map_size = 2048;        // texels per side of the light's depth map
  // Constant bias in scene units along the light's axis (converted to the map's depth units),
  // plus the rasterizer's slope-scaled bias in the depth pass: together they keep lit surfaces
  // from shadowing themselves (acne) at the cost of a shadow that starts this much late.
  double bias = 0.01;
  double slope_bias = 2.0;    // the depth pass's rasterizer slope factor (pcf_radius is added)
  int pcf_radius = 0;         // percentage-closer filtering: (2r+1)^2 taps, 0 = one tap (hard), at most 3
};

// Refuses a pass that reads vertex colors on a mesh without them (docs/shader-interface.md: the
// shaders then read white, which would hide the mistake).
bool check_vertex_colors(const PassInput& pass, const Mesh& mesh, RenderError* error);

struct RenderOptions {
  int samples = 1;            // MSAA sample count: 1, 2, 4 or 8
  bool float_target = false;  // RGBA32F linear target instead of R8G8B8A8_SRGB (NaN/Inf checks)
  float clear_alpha = 1.0f;   // alpha of the clear color (the G-buffer prepass stores depth there)
  ShadowOptions shadow;
};

struct RenderOutput {
  ImageRGBA8 image;            // sRGB-encoded (float target: encoded on the CPU from `linear`)
  std::vector<float> linear;   // float target only: RGBA linear, as the shader wrote it
  double gpu_ms = 0;           // queue submit to fence signal (lavapipe: CPU rasterization time)
  double total_ms = 0;         // including resource creation and readback
};

class Renderer {
 public:
  // Opens a Vulkan instance and device: the one whose name contains `device_filter` when it is
  // not empty, otherwise lavapipe ("llvmpipe") when present, otherwise the first device.
  static std::unique_ptr<Renderer> create(const std::string& device_filter, RenderError* error);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  const std::string& device_name() const;
  bool render(const Scene& scene, const RenderInput& input, const RenderOptions& options,
              RenderOutput* output, RenderError* error);

  struct Impl;
  Impl& impl() { return *impl_; }  // for the screen passes (render/screen_pass.cpp)

 private:
  explicit Renderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// The entry point name of a SPIR-V module (the first OpEntryPoint); "main" when none is found.
std::string spirv_entry_point(const std::vector<uint32_t>& spirv);

// Linear float -> 8-bit sRGB, rounding like a UNORM_SRGB store (NaN -> 0, clamped to [0, 1]).
uint8_t linear_to_srgb8(float linear);

// RGBA linear floats (top row first) -> an opaque sRGB-encoded image (alpha 255): how the edge
// pass's float outputs become pictures.
ImageRGBA8 opaque_srgb_image(int width, int height, const std::vector<float>& rgba);

}  // namespace toonc::render
