// One entry point for both world formats, plus the start-pose checks that
// refuse a robot inside an obstacle or outside the map.
#pragma once

#include <optional>
#include <string>

#include "stage_like_sim/world/grid_map.h"
#include "stage_like_sim/world/world_description.h"

namespace stage_like_sim {

struct WorldLoadOptions {
  std::string robot_name;             // Stage: which position model is the robot
  std::optional<Pose2D> start_pose;   // overrides the world's robot pose (required for YAML maps)
  double resolution = 0.0;            // grid resolution; 0 = the world's (Stage `resolution`, YAML `resolution`)
  double robot_radius = 0.2;
};

struct LoadedWorld {
  WorldDescription description;
  GridMap grid;
  Pose2D start;  // world frame
};

// `.yaml`/`.yml` -> map_server, anything else -> Stage worldfile. Throws WorldError.
LoadedWorld loadWorld(const std::string& path, const WorldLoadOptions& options);

// Throws WorldError(where, ...) when the disc at `pose` leaves the grid or overlaps an obstacle.
void checkStartPose(const GridMap& grid, const Pose2D& pose, double radius, const SourceLocation& where);

}  // namespace stage_like_sim
