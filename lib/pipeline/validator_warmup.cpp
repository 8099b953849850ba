#include "pipeline/validator_warmup.h"

#include "pipeline/targets.h"

namespace toonc {

void prepare_validators(const std::set<Target>& targets) {
  for (const Backend* b : backends())
    if (targets.count(b->target())) b->prepare_validation();
}

}  // namespace toonc
