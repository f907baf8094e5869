// Which scan endpoints scan-to-map matching may use. An endpoint on a wall the map has never seen
// (the corridor ahead, a room through a door just opened) matches nothing at the true pose, but
// next to the end of a mapped wall it scores higher the further the pose is pulled back onto the
// mapped part. Summed over the steps of a drive along a corridor, whose walls fix the pose only
// across it, that pull shortens every forward move: env03's maps were 0.3-0.5 % too short along
// the building (doc/grid_slam.md, "Matching only what the map can explain").
// Kept: endpoints that land in an observed cell at the predicted pose, and endpoints behind a
// mapped wall (in an unobserved cell, but the beam crossed an occupied cell within `behind_window`
// before its end and the endpoint is behind that wall's surface): those are evidence against the
// prediction, which is how the matcher corrects an odometry error towards a wall.
// The selection is made once, at the prediction, with the reach of the search window behind walls:
// tracking uses its window (0.3 m), loop closure's queries against an old submap their wide one
// (1.5 m), since those constraints would be shortened the same way.
#pragma once

#include <vector>

#include "stage_like_sim/geometry/pose2d.h"
#include "stage_like_sim/slam/laser_scan.h"
#include "stage_like_sim/slam/log_odds_grid.h"
#include "stage_like_sim/slam/wall_surfels.h"

namespace stage_like_sim {
namespace slam {

// Hits among `points` (robot frame; the laser at `laser_origin` in that frame), placed at
// `robot_pose` in the map, that the map can explain (see above). Max-range points are dropped
// (the matcher uses hits only). Cells above `occupied_log_odds` are walls. When fewer than
// `min_points` are left (entering unmapped space: a door, the start of a long corridor), every hit
// is returned, so the match is still tried.
std::vector<ScanPoint> observedEndpoints(const LogOddsGrid& grid, const WallSurfels& surfels,
                                         const Pose2D& robot_pose, const Point2D& laser_origin,
                                         const std::vector<ScanPoint>& points, double behind_window,
                                         float occupied_log_odds, int min_points = 0);

}  // namespace slam
}  // namespace stage_like_sim
