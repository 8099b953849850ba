#include "validate/cost.h"

#include <spirv-tools/optimizer.hpp>
#include <spirv_cross/spirv.hpp>

namespace toonc {
namespace {

bool is_arithmetic(uint32_t op) {
  switch (static_cast<spv::Op>(op)) {
    case spv::OpSNegate: case spv::OpFNegate: case spv::OpIAdd: case spv::OpFAdd: case spv::OpISub:
    case spv::OpFSub: case spv::OpIMul: case spv::OpFMul: case spv::OpUDiv: case spv::OpSDiv: case spv::OpFDiv:
    case spv::OpFMod: case spv::OpFRem: case spv::OpVectorTimesScalar: case spv::OpMatrixTimesScalar:
    case spv::OpVectorTimesMatrix: case spv::OpMatrixTimesVector: case spv::OpMatrixTimesMatrix: case spv::OpDot:
    case spv::OpExtInst: case spv::OpDPdx: case spv::OpDPdy: case spv::OpFwidth: case spv::OpDPdxFine:
    case spv::OpDPdyFine: case spv::OpFwidthFine: case spv::OpDPdxCoarse: case spv::OpDPdyCoarse:
    case spv::OpFwidthCoarse:
      return true;
    default:
      return false;
  }
}

bool is_texture_sample(uint32_t op) {
  return (op >= spv::OpImageSampleImplicitLod && op <= spv::OpImageSampleProjDrefExplicitLod) ||
         op == spv::OpImageFetch || op == spv::OpImageGather || op == spv::OpImageDrefGather;
}

}  // namespace

ShaderCost measure_cost(const std::vector<uint32_t>& spirv) {
  ShaderCost cost;
  std::vector<uint32_t> optimized;
  spvtools::Optimizer opt(SPV_ENV_VULKAN_1_1);
  opt.SetMessageConsumer([](spv_message_level_t, const char*, const spv_position_t&, const char*) {});
  opt.RegisterPerformancePasses();
  cost.optimized = opt.Run(spirv.data(), spirv.size(), &optimized);
  const std::vector<uint32_t>& words = cost.optimized ? optimized : spirv;
  bool in_function = false;
  for (size_t i = 5; i < words.size();) {  // five header words, then instructions
    uint32_t count = words[i] >> 16;
    uint32_t op = words[i] & 0xFFFF;
    if (count == 0) break;  // malformed; validation reports it
    ++cost.module_instructions;
    if (op == spv::OpFunction) in_function = true;
    if (in_function) ++cost.code_instructions;
    if (op == spv::OpFunctionEnd) in_function = false;
    if (is_arithmetic(op)) ++cost.arithmetic;
    if (is_texture_sample(op)) ++cost.texture_samples;
    if (op == spv::OpBranchConditional || op == spv::OpSwitch) ++cost.branches;
    i += count;
  }
  return cost;
}

}  // namespace toonc
