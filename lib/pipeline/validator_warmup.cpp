#include "pipeline/validator_warmup.h"

#include "pipeline/targets.h"

namespace toonc {

ValidatorWarmup::~ValidatorWarmup() {
  if (thread_.joinable()) thread_.join();
}

void ValidatorWarmup::start(const std::set<Target>& targets) {
  std::call_once(started_, [&] {
    std::vector<const Backend*> chosen;
    for (const Backend* b : backends())
      if (targets.count(b->target())) chosen.push_back(b);
    thread_ = std::thread([chosen] {
      for (const Backend* b : chosen) b->prepare_validation();
    });
  });
}

}  // namespace toonc
