// Choice of the /scan ranger (see laser_selection.h).
#include "stage_like_sim/world/laser_selection.h"

namespace stage_like_sim {

const RangerSpec* selectLaser(const std::vector<RangerSpec>& rangers, const std::string& name) {
  const RangerSpec* chosen = nullptr;
  for (const auto& r : rangers) {
    if (!name.empty()) {
      if (r.name == name) return &r;
    } else if (!chosen || r.samples > chosen->samples) {
      chosen = &r;
    }
  }
  return chosen;
}

}  // namespace stage_like_sim
