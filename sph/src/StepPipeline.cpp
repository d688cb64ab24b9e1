#include "sph/StepPipeline.hpp"

#include <algorithm>
#include <set>

namespace sph {

std::vector<HaloExchange> haloExchanges(const StepPipeline& pipeline) {
  // Written since the last exchange; at the start of a step: what the
  // previous step wrote (the pipeline runs over and over).
  std::set<std::string_view> dirty;
  for (const Stage& stage : pipeline) dirty.insert(stage.writes.begin(), stage.writes.end());
  std::vector<HaloExchange> exchanges;
  for (const Stage& stage : pipeline) {
    HaloExchange exchange{stage.name, {}};
    for (const std::string_view field : stage.neighbourReads)
      if (dirty.erase(field) > 0) exchange.fields.push_back(field);
    if (!exchange.fields.empty()) exchanges.push_back(std::move(exchange));
    dirty.insert(stage.writes.begin(), stage.writes.end());
  }
  return exchanges;
}

}  // namespace sph
