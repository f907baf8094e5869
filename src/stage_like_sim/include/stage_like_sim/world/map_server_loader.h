// map_server YAML + image worlds: image, resolution, origin [x y yaw],
// negate, occupied_thresh, free_thresh classified as map_server does
// (p = (255 - mean of the colour channels) / 255, or value / 255 with
// negate). Occupied and unknown pixels are obstacles for the simulator (a
// robot cannot drive into space the map does not know). The start pose is not
// part of the format; the caller supplies it.
#pragma once

#include <string>

#include "stage_like_sim/world/world_description.h"

namespace stage_like_sim {

WorldDescription loadMapServerWorld(const std::string& yaml_path);

}  // namespace stage_like_sim
