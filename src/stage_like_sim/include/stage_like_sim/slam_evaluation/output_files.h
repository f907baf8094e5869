// The files slam_replay writes besides its JSON report (doc/grid_slam.md, "Offline replay"): the final
// map as a map_server map (PREFIX.pgm + PREFIX.yaml, trinary) and trajectories in the TUM RGB-D
// format ("stamp x y z qx qy qz qw"), which trajectory tools such as evo read.
#pragma once

#include <string>

#include "stage_like_sim/geometry/pose2d.h"
#include "stage_like_sim/slam/occupancy_export.h"

namespace stage_like_sim {
namespace slam_evaluation {

// PREFIX.pgm (first row the top, 0 occupied, 254 free, 205 unknown) and PREFIX.yaml naming it;
// false when a file could not be written.
bool writeMapServerMap(const slam::OccupancyGridData& map, const std::string& prefix);

// One TUM line (newline included) of a planar pose: z = 0, the yaw as a rotation about z.
std::string tumLine(double stamp, const Pose2D& pose);

}  // namespace slam_evaluation
}  // namespace stage_like_sim
