#include "pipeline/manifest.h"

#include "plan/plan_maps.h"

#include "pipeline/build_inputs.h"

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <tuple>

#include "pipeline/pipeline.h"

namespace toonc {

void add_edge_texture_entries(const BuildResult& result, nlohmann::ordered_json& out);

namespace {

using nlohmann::ordered_json;

ordered_json reflection_json(const Reflection& r) {
  ordered_json resources = ordered_json::array();
  for (const auto& b : r.resources) {
    ordered_json j = {{"name", b.name}, {"kind", b.kind}, {"set", b.set}, {"binding", b.binding}};
    if (b.kind == "uniform_buffer") {
      j["size"] = b.size;
      ordered_json members = ordered_json::array();
      for (const auto& m : b.members) {
        ordered_json mj = {{"name", m.name}, {"type", m.type}, {"offset", m.offset}};
        if (m.array_size) mj["array_size"] = m.array_size;
        members.push_back(mj);
      }
      j["members"] = members;
    }
    resources.push_back(j);
  }
  auto io = [](const std::vector<InterfaceVariable>& v) {
    ordered_json a = ordered_json::array();
    for (const auto& x : v) a.push_back({{"location", x.location}, {"type", x.type}});
    return a;
  };
  return {{"resources", resources}, {"inputs", io(r.inputs)}, {"outputs", io(r.outputs)}};
}

ordered_json file_entries(const BuildResult& result) {
  ordered_json files = ordered_json::array();
  for (const auto& f : result.files) {
    auto base = [&](const std::string& stage) {
      ordered_json j = {{"path", f.path}, {"language", target_name(f.language)}, {"pass", pass_name(f.pass)},
                        {"stage", stage}};
      return j;
    };
    if (f.stages.empty()) {
      bool resource = f.kind == "material" || f.kind == "scene" || f.kind == "uid";  // .tres, .tscn, .uid
      ordered_json j = base(resource ? f.kind : f.godot_shader_type);
      if (resource || f.kind == "resolve") j["kind"] = f.kind;
      j["validation"] = {{"ok", f.valid},
                         {"checks", f.kind == "material" ? "resource structure"
                                    : f.kind == "scene"  ? "Godot text format, scene structure, references emitted"
                                    : f.kind == "uid"    ? "Godot ResourceUID text (uid://, base 34)"
                                                         : "built-in placement, render modes, library via glslang"}};
      files.push_back(j);
      continue;
    }
    for (const auto& s : f.stages) {
      ordered_json j = base(s.stage);
      if (f.stages.size() > 1) j["entry"] = s.entry;  // a file of several entry points names each
      const char* spirv_checks = "glslang, spirv-val, reflection vs the other language";
      j["validation"] = {{"ok", s.valid}, {"checks", s.checked_by.empty() ? spirv_checks : s.checked_by},
                         {"messages", s.messages}};
      if (s.checked_by.empty()) j["reflection"] = reflection_json(s.reflection);
      if (s.cost_measured) {
        j["cost"] = {{"optimizer", "spirv-opt -O"}, {"module_instructions", s.cost.module_instructions},
                     {"code_instructions", s.cost.code_instructions}, {"arithmetic", s.cost.arithmetic},
                     {"texture_samples", s.cost.texture_samples}, {"branches", s.cost.branches}};
      }
      files.push_back(j);
    }
  }
  return files;
}

ordered_json uniform_entries(const Plan& plan) {
  ordered_json out = ordered_json::array();
  for (const auto& pass : plan.passes) {
    for (const auto& u : pass.uniforms) {
      ordered_json j = {{"pass", pass_name(pass.kind)}, {"block", pass.material_block}, {"name", u.name},
                        {"type", u.type == UniformType::Color ? "color" : "float"}};
      if (u.type == UniformType::Color) {
        j["default"] = u.value;
        j["default_linear"] = u.shader_value();
        j["encoding"] = "srgb";
      } else {
        j["default"] = u.value[0];
        j["range"] = {u.min, u.max};
      }
      j["comment"] = u.comment;
      j["feature"] = u.feature;
      // A uniform no preset field makes (edge_supersampling) is the host's to set.
      if (u.preset_field.empty()) j["set_by"] = "host";
      else j["preset_field"] = u.preset_field;
      out.push_back(j);
    }
  }
  return out;
}

// A texture's binding numbers, from the plan (plan/resources.cpp allocates them).
void add_bindings(const ResourceSpec& r, ordered_json& j) {
  j["binding"] = r.binding;
  if (r.sampler_binding >= 0) j["sampler_binding"] = r.sampler_binding;
  if (r.block_binding >= 0) j["block_binding"] = r.block_binding;
}

ordered_json texture_entry(const ResourceSpec& r, const char* pass) {
  ordered_json j = {{"name", r.name}, {"pass", pass}};
  add_bindings(r, j);
  return j;
}

// The file a generated texture was written to, when it was.
const BinaryFile* written(const BuildResult& result, const ResourceSpec& r) {
  for (const auto& b : result.binaries)
    if (b.path == r.file) return &b;
  return nullptr;
}

// The received-shadow map the host binds; Godot's engine supplies its own.
ordered_json shadow_entry(const ResourceSpec& r, const char* pass) {
  ordered_json j = texture_entry(r, pass);
  j["supplied_by"] = source_name(r.source);
  j["godot"] = "engine shadows through ATTENUATION";
  return j;
}

// The hatch pass's textures: its pattern (written beside the band curve) and, when it owns the
// received shadows, the shadow map. Folded (no hatch pass), the toon pass samples the pattern and
// its shadow map entry is the toon pass's own.
void add_hatch_texture_entries(const BuildResult& result, ordered_json& out) {
  const PassPlan* hatch = result.plan.pass(PassKind::Hatch);
  const PassPlan* toon = result.plan.pass(PassKind::Toon);
  if (!hatch && toon && toon->uses(ResourceId::HatchPattern)) hatch = toon;
  if (!hatch) return;
  const char* pass = pass_name(hatch->kind);
  if (const ResourceSpec* pattern = hatch->resource(ResourceId::HatchPattern)) {
    ordered_json t = texture_entry(*pattern, pass);
    t["channel"] = "rgba";
    t["filter"] = filter_name(pattern->filter);
    t["address"] = address_name(pattern->address);
    t["source"] = source_name(pattern->source);
    if (const BinaryFile* b = written(result, *pattern)) t["file"] = b->path, t["png_format"] = "8-bit RGBA, data (not sRGB)";
    if (result.find_file(Target::Godot, hatch->kind)) t["godot"] = "ext_resource Texture2D in godot/toon_material.tres";
    out.push_back(t);
  }
  if (hatch == toon) return;  // its band curve and shadow map are listed as the toon pass's
  if (const ResourceSpec* curve = hatch->resource(ResourceId::BandCurve)) {
    ordered_json t = texture_entry(*curve, pass);
    t["supplied_by"] = "the toon pass's band curve";
    out.push_back(t);
  }
  if (const ResourceSpec* shadow = hatch->resource(ResourceId::ShadowMap)) out.push_back(shadow_entry(*shadow, pass));
}

// The preset's texture maps (plan/plan_maps.cpp), one entry per pass that binds one: the toon
// pass, and the outline for an alpha cutout.
void add_map_texture_entries(const BuildResult& result, ordered_json& out) {
  for (const PassPlan& pass : result.plan.passes)
    for (const ResourceSpec& r : pass.resources) {
      if (!is_map(r.id)) continue;
      ordered_json t = texture_entry(r, pass_name(pass.kind));
      const TextureMap& map = style_map(result.style, r.id);
      t["width"] = map.width;
      t["height"] = map.height;
      t["color"] = r.srgb ? "sRGB (decoded before filtering)" : "data (not sRGB)";
      t["filter"] = filter_name(r.filter);
      t["address"] = address_name(r.address);
      t["source"] = source_name(r.source);
      if (const BinaryFile* b = written(result, r)) t["file"] = b->path;
      if (result.find_file(Target::Godot, pass.kind)) t["godot"] = "ext_resource Texture2D in godot/toon_material.tres";
      out.push_back(t);
    }
}

ordered_json texture_entries(const BuildResult& result) {
  ordered_json out = ordered_json::array();
  const PassPlan* toon = result.plan.pass(PassKind::Toon);
  if (const ResourceSpec* curve = toon ? toon->resource(ResourceId::BandCurve) : nullptr) {
    ordered_json t = texture_entry(*curve, "toon");
    t["width"] = result.plan.band_lut.size();
    t["height"] = 1;
    t["channel"] = "r";
    t["filter"] = filter_name(curve->filter);
    t["address"] = address_name(curve->address);
    if (const BinaryFile* b = written(result, *curve)) t["file"] = b->path, t["png_format"] = "16-bit gray";
    if (result.find_file(Target::Godot, PassKind::Toon)) t["godot"] = "CurveTexture inside godot/toon_material.tres";
    out.push_back(t);
  }
  if (const ResourceSpec* shadow = toon ? toon->resource(ResourceId::ShadowMap) : nullptr)
    out.push_back(shadow_entry(*shadow, "toon"));
  add_edge_texture_entries(result, out);  // pipeline/manifest_edges.cpp
  add_hatch_texture_entries(result, out);
  add_map_texture_entries(result, out);
  return out;
}

// The union of every stage's resources, one row per (set, binding, kind, name): the toon and
// outline passes both use binding 1, each for its own material block.
ordered_json binding_entries(const BuildResult& result) {
  std::map<std::tuple<uint32_t, uint32_t, std::string, std::string>, const ResourceBinding*> all;
  for (const auto& f : result.files)
    for (const auto& s : f.stages)
      for (const auto& r : s.reflection.resources)
        all.emplace(std::make_tuple(r.set, r.binding, r.kind, r.name), &r);
  ordered_json out = ordered_json::array();
  for (const auto& [key, r] : all) {
    ordered_json j = {{"set", r->set}, {"binding", r->binding}, {"name", r->name}, {"kind", r->kind}};
    if (r->kind == "uniform_buffer") j["size"] = r->size;
    out.push_back(j);
  }
  return out;
}

// What an incremental build compares (pipeline/build_inputs.h, pipeline/output_writer.h): the
// inputs' fingerprint and each file this build writes beside the manifest, with its hash.
ordered_json build_record(const BuildResult& result) {
  ordered_json outputs = ordered_json::array();
  for (const auto& [path, bytes] : result.outputs())
    outputs.push_back({{"path", path}, {"size", bytes.size()}, {"hash", content_hash(bytes)}});
  ordered_json j;
  if (!result.inputs_fingerprint.empty()) j["inputs"] = result.inputs_fingerprint;
  j["hash"] = "64-bit content hash (change detection, not security)";
  j["outputs"] = outputs;
  return j;
}

}  // namespace

std::string make_manifest(const BuildResult& result, const std::string& preset_source_name) {
  ordered_json m;
  m["toonc_version"] = TOONC_VERSION;
  m["manifest_version"] = 1;
  m["preset"] = {{"name", result.style.name}, {"source", preset_source_name}};
  const SceneModel& scene = result.plan.scene;
  m["scene"] = {{"source", scene.source_file.empty() ? "default" : std::filesystem::path(scene.source_file).filename().string()},
                {"lights", {{"directional", scene.directional_lights}, {"point", scene.point_lights}, {"spot", scene.spot_lights}}},
                {"receives_shadows", scene.receives_shadows},
                {"buffers", {{"depth", scene.depth_buffer}, {"normal", scene.normal_buffer}}},
                {"godot_renderer", godot_renderer_name(scene.godot_renderer)},
                {"platform", scene.platform == Platform::Mobile ? "mobile" : "desktop"}};
  m["baked"] = result.plan.baked;
  m["features"] = result.plan.features.listed_names();  // sorted, deterministic
  ordered_json notes = ordered_json::array();
  for (const auto& n : result.plan.notes) {
    // A note that starts with a target's name is about that target only: kept when it was built.
    bool keep = true;
    for (Target t : kAllTargets)
      if (n.rfind(std::string(target_name(t)) + ":", 0) == 0) keep = result.find_file(t, PassKind::Toon) != nullptr;
    if (keep) notes.push_back(n);
  }
  m["notes"] = notes;
  m["valid"] = result.shaders_ok;
  m["files"] = file_entries(result);
  m["uniforms"] = uniform_entries(result.plan);
  m["textures"] = texture_entries(result);
  m["bindings"] = binding_entries(result);
  m["build"] = build_record(result);
  // Names come from the file system and may not be UTF-8: `replace` keeps dump() from throwing.
  return m.dump(2, ' ', false, ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace toonc
