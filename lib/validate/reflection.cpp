#include "validate/reflection.h"

#include <spirv_cross/spirv_cross.hpp>

#include <algorithm>
#include <tuple>

namespace toonc {
namespace {

std::string type_name(const spirv_cross::SPIRType& t) {
  using B = spirv_cross::SPIRType::BaseType;
  std::string scalar, prefix;
  switch (t.basetype) {
    case B::Float: scalar = "float"; prefix = ""; break;
    case B::Int: scalar = "int"; prefix = "i"; break;
    case B::UInt: scalar = "uint"; prefix = "u"; break;
    case B::Boolean: scalar = "bool"; prefix = "b"; break;
    case B::Struct: return "struct";
    case B::Image: return "texture";
    case B::Sampler: return "sampler";
    case B::SampledImage: return "sampled_image";
    default: return "other";
  }
  if (t.columns > 1) return prefix + "mat" + std::to_string(t.columns) + (t.columns == t.vecsize ? "" : "x" + std::to_string(t.vecsize));
  if (t.vecsize > 1) return prefix + "vec" + std::to_string(t.vecsize);
  return scalar;
}

uint32_t array_size(const spirv_cross::SPIRType& t) { return t.array.empty() ? 0 : t.array[0]; }

void add_resources(const spirv_cross::Compiler& comp, const spirv_cross::SmallVector<spirv_cross::Resource>& list,
                   const char* kind, Reflection& out) {
  for (const auto& r : list) {
    ResourceBinding b;
    b.kind = kind;
    b.set = comp.get_decoration(r.id, spv::DecorationDescriptorSet);
    b.binding = comp.get_decoration(r.id, spv::DecorationBinding);
    if (b.kind == "uniform_buffer") {
      const auto& type = comp.get_type(r.base_type_id);
      b.name = comp.get_name(r.base_type_id);
      b.size = static_cast<uint32_t>(comp.get_declared_struct_size(type));
      for (uint32_t i = 0; i < type.member_types.size(); ++i) {
        const auto& mt = comp.get_type(type.member_types[i]);
        b.members.push_back({comp.get_member_name(r.base_type_id, i), type_name(mt),
                             comp.type_struct_member_offset(type, i), array_size(mt)});
      }
    } else {
      b.name = comp.get_name(r.id);
    }
    out.resources.push_back(std::move(b));
  }
}

void add_interface(const spirv_cross::Compiler& comp, const spirv_cross::SmallVector<spirv_cross::Resource>& list,
                   std::vector<InterfaceVariable>& out) {
  for (const auto& r : list) {
    out.push_back({comp.get_decoration(r.id, spv::DecorationLocation), type_name(comp.get_type(r.type_id))});
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.location < b.location; });
}

}  // namespace

Reflection reflect_spirv(const std::vector<uint32_t>& spirv) {
  spirv_cross::Compiler comp(spirv);
  // Only what the entry point uses: an unused declaration is not part of the interface.
  auto active = comp.get_active_interface_variables();
  auto res = comp.get_shader_resources(active);
  Reflection out;
  add_resources(comp, res.uniform_buffers, "uniform_buffer", out);
  add_resources(comp, res.separate_images, "texture", out);
  add_resources(comp, res.separate_samplers, "sampler", out);
  add_resources(comp, res.sampled_images, "combined_sampler", out);
  std::sort(out.resources.begin(), out.resources.end(), [](const auto& a, const auto& b) {
    return std::tie(a.set, a.binding, a.kind) < std::tie(b.set, b.binding, b.kind);
  });
  add_interface(comp, res.stage_inputs, out.inputs);
  add_interface(comp, res.stage_outputs, out.outputs);
  return out;
}

std::vector<std::string> compare_reflections(const Reflection& a, const char* an, const Reflection& b, const char* bn) {
  std::vector<std::string> diffs;
  auto where = [](const ResourceBinding& r) {
    return "set " + std::to_string(r.set) + " binding " + std::to_string(r.binding) + " `" + r.name + "`";
  };
  auto describe = [](const Reflection& r) {
    std::string s;
    for (const auto& x : r.resources) s += (s.empty() ? "" : ", ") + x.name + "@" + std::to_string(x.binding);
    return s.empty() ? std::string("none") : s;
  };
  if (a.resources.size() != b.resources.size()) {
    diffs.push_back("resources differ: " + std::string(an) + " has " + describe(a) + "; " + bn + " has " + describe(b));
    return diffs;
  }
  for (size_t i = 0; i < a.resources.size(); ++i) {
    const auto& ra = a.resources[i];
    const auto& rb = b.resources[i];
    if (ra.name != rb.name || ra.kind != rb.kind || ra.set != rb.set || ra.binding != rb.binding) {
      diffs.push_back(where(ra) + " (" + ra.kind + ") in " + an + " but " + where(rb) + " (" + rb.kind + ") in " + bn);
      continue;
    }
    if (ra.members.size() != rb.members.size()) {
      diffs.push_back(where(ra) + ": " + std::to_string(ra.members.size()) + " members in " + an + ", " +
                      std::to_string(rb.members.size()) + " in " + bn);
      continue;
    }
    for (size_t m = 0; m < ra.members.size(); ++m) {
      const auto& ma = ra.members[m];
      const auto& mb = rb.members[m];
      if (ma.name != mb.name || ma.type != mb.type || ma.offset != mb.offset || ma.array_size != mb.array_size) {
        diffs.push_back(where(ra) + " member " + std::to_string(m) + ": `" + ma.type + " " + ma.name + "` at offset " +
                        std::to_string(ma.offset) + " in " + an + ", `" + mb.type + " " + mb.name + "` at offset " +
                        std::to_string(mb.offset) + " in " + bn);
      }
    }
  }
  auto compare_io = [&](const std::vector<InterfaceVariable>& x, const std::vector<InterfaceVariable>& y, const char* what) {
    bool same = x.size() == y.size();
    for (size_t i = 0; same && i < x.size(); ++i) same = x[i].location == y[i].location && x[i].type == y[i].type;
    if (!same) diffs.push_back(std::string("stage ") + what + " differ between " + an + " and " + bn);
  };
  compare_io(a.inputs, b.inputs, "inputs");
  compare_io(a.outputs, b.outputs, "outputs");
  return diffs;
}

}  // namespace toonc
