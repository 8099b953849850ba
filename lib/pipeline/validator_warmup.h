// glslang builds its built-in symbol tables on the first compile of each language, once per
// process: ~100 ms for GLSL 450/Vulkan and ~30 ms for HLSL, most of a one-preset build. With a
// core to spare (-j 2 or more) a build starts that on its own thread when the first preset needs
// compiling, so it overlaps reading, planning, emitting and drawing the textures instead of
// waiting behind them. Only glslang's process-wide tables are shared, so the output is the same.
#pragma once

#include <mutex>
#include <set>
#include <thread>

#include "emit/backend.h"

namespace toonc {

class ValidatorWarmup {
 public:
  ValidatorWarmup() = default;
  ValidatorWarmup(const ValidatorWarmup&) = delete;
  ValidatorWarmup& operator=(const ValidatorWarmup&) = delete;
  ~ValidatorWarmup();  // waits for the thread: glslang's tables outlive no process

  // The first call starts one thread that prepares each of `targets`' validators
  // (Backend::prepare_validation), in the registry's order; later calls do nothing.
  void start(const std::set<Target>& targets);

 private:
  std::once_flag started_;
  std::thread thread_;
};

}  // namespace toonc
