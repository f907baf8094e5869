// Which of the robot's range sensors becomes /scan: the one named by
// the user (a ranger model's name or macro name), else the sensor with the most
// samples, so a Pioneer's one-sample sonars never win over its laser.
#pragma once

#include <string>
#include <vector>

#include "stage_like_sim/world/world_description.h"

namespace stage_like_sim {

// nullptr when `name` is given and matches nothing, or when there is no ranger.
// Ties keep the first sensor in world-file order.
const RangerSpec* selectLaser(const std::vector<RangerSpec>& rangers, const std::string& name);

}  // namespace stage_like_sim
