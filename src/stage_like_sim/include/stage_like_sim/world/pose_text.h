// A planar pose given as text or as a list of numbers, as the simulator's ~start_pose and
// slam_replay's ~start take it (doc/simulator.md, doc/grid_slam.md): "x,y,yaw", "x y yaw" or [x, y, yaw],
// yaw in radians; x and y alone mean yaw 0.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "stage_like_sim/geometry/pose2d.h"

namespace stage_like_sim {

// std::nullopt for a text with no number (empty or blank: "not given"); std::invalid_argument with the
// reason for anything else that is not two or three numbers.
std::optional<Pose2D> parsePoseText(const std::string& text);

// [x, y] or [x, y, yaw]; std::invalid_argument for any other length.
Pose2D poseFromValues(const std::vector<double>& values);

}  // namespace stage_like_sim
