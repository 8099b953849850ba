// The resources a pass binds, as data (docs/shader-interface.md): uniform blocks with their
// members, textures with their samplers and sampler state, where each comes from, and their
// binding numbers, allocated in one place (allocate_bindings). The writers print declarations
// from this list, the manifest lists it, the Godot material references it and the renderer
// checks its shaders against it; no binding number or resource name is written anywhere else.
#pragma once

#include <string>
#include <vector>

namespace toonc {

// Every resource a pass may bind. The order is the layout of descriptor set 0: bindings are
// handed out along it (allocate_bindings), so a resource has the same binding in every pass and
// preset, and one a pass does not bind leaves its numbers unused.
enum class ResourceId {
  Frame,         // block: camera, viewport, lights (host)
  Material,      // block: the pass's uniforms (PassPlan::uniforms; the preset's values)
  BandCurve,     // texture + sampler: the baked band curve LUT (generated)
  ShadowMap,     // texture + sampler + block: the received-shadow depth map (host)
  HatchPattern,  // texture + sampler: the hatch pattern (generated, or the preset's PNG)
  // The preset's texture maps (preset section `maps`), each a texture + sampler whose sampler
  // state is the preset's (plan/plan_maps.cpp), copied from the preset's PNG.
  BaseMap,
  ShadeMap,
  NormalMap,
  ControlMap,
  EmissionMap,
  // The edge pass's screen textures, read texel by texel (no sampler), all supplied by the host.
  SceneColor,
  SceneNormal,
  SceneDepth,
  EdgeMask,      // the edge detection program's output, read by the dilation program
};

enum class ResourceSource { Generated, PresetFile, Host };
enum class TextureFilter { Linear, LinearMipmaps, Nearest, NearestMipmaps };
enum class TextureAddress { ClampToEdge, Repeat };

struct BlockMemberSpec {
  std::string type;     // GLSL spelling: "mat4", "vec4" (each writer maps it to its language)
  std::string name;
  std::string comment;  // may be empty
  int array_size = 0;   // 0: not an array
};

struct ResourceSpec {
  ResourceId id = ResourceId::Frame;
  std::string name;            // the texture's (or block's) identifier in every target
  std::string sampler;         // its sampler's identifier; empty: read with texelFetch / Load
  std::string block;           // a block that travels with the texture (the shadow map's `Shadow`)
  std::vector<BlockMemberSpec> block_members;
  TextureFilter filter = TextureFilter::Linear;
  TextureAddress address = TextureAddress::ClampToEdge;
  ResourceSource source = ResourceSource::Host;
  std::string file;            // generated or copied textures: where the build writes it
  std::string comment;         // the line above its declaration
  std::string godot_comment;   // the same for Godot, where the engine supplies it differently
  bool srgb = false;           // color texels: decoded from sRGB before filtering (an _SRGB format)
  std::string godot_hint;      // the sampler2D hints besides filter and repeat ("source_color, ...")
  // Set by allocate_bindings (set 0); -1 where the resource has no such part.
  int binding = -1;
  int sampler_binding = -1;
  int block_binding = -1;

  bool is_block() const { return id == ResourceId::Frame || id == ResourceId::Material; }
};

// A resource with its name, sampler, block, sampler state, source and comment filled in from the
// one table of resources (lib/plan/resources.cpp); `comment` is left for the pass to word when it
// uses the resource differently (the hatch pass reads the toon pass's band curve).
ResourceSpec make_resource(ResourceId id);

// Numbers every resource of `resources` along the set-0 layout (the ResourceId order).
void allocate_bindings(std::vector<ResourceSpec>& resources);

// The texture maps, in ResourceId order (BaseMap ... EmissionMap).
inline constexpr ResourceId kMapResources[] = {ResourceId::BaseMap, ResourceId::ShadeMap, ResourceId::NormalMap,
                                               ResourceId::ControlMap, ResourceId::EmissionMap};
bool is_map(ResourceId id);

// The resource whose texture, sampler or block is called `name` in the one table; false when none.
// For shaders that come without a plan (hand-written test shaders), bound by reflection alone.
bool resource_for_name(const std::string& name, ResourceSpec* out);

const char* filter_name(TextureFilter f);    // "linear", "linear, mipmaps linear", "nearest", ...
const char* address_name(TextureAddress a);  // "clamp_to_edge", "repeat"
const char* source_name(ResourceSource s);   // "generated", "preset file", "host"

}  // namespace toonc
