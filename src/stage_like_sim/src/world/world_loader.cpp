// Format dispatch and start-pose validation (see world_loader.h).
#include "stage_like_sim/world/world_loader.h"

#include <cmath>

#include "stage_like_sim/world/disc_collision.h"
#include "stage_like_sim/world/map_server_loader.h"
#include "stage_like_sim/world/stage_world_loader.h"
#include "stage_like_sim/world/world_rasterizer.h"

namespace stage_like_sim {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

void checkStartPose(const GridMap& grid, const Pose2D& pose, double radius, const SourceLocation& where) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.yaw))
    throw WorldError(where, "robot pose is not a finite number");
  const Point2D o = grid.origin();
  if (pose.x - radius < o.x || pose.y - radius < o.y || pose.x + radius > o.x + grid.width() * grid.resolution() ||
      pose.y + radius > o.y + grid.height() * grid.resolution())
    throw WorldError(where, "robot pose (" + std::to_string(pose.x) + ", " + std::to_string(pose.y) +
                                ") is outside the map");
  if (discOverlapsObstacle(grid, pose.x, pose.y, radius))
    throw WorldError(where, "robot pose (" + std::to_string(pose.x) + ", " + std::to_string(pose.y) +
                                ") is inside an obstacle (robot radius " + std::to_string(radius) + " m)");
}

LoadedWorld loadWorld(const std::string& path, const WorldLoadOptions& options) {
  LoadedWorld out;
  SourceLocation pose_where{path, 0};
  if (endsWith(path, ".yaml") || endsWith(path, ".yml")) {
    out.description = loadMapServerWorld(path);
    if (!options.start_pose)
      throw WorldError(path, "a map_server YAML has no robot; give the start pose (~start_pose x,y,yaw)");
    pose_where = {path + " (~start_pose)", 0};
  } else {
    StageLoadOptions so;
    so.robot_name = options.robot_name;
    out.description = loadStageWorld(path, so);
    pose_where = out.description.robot.pose_where;
  }
  if (options.start_pose) {
    out.description.has_robot = true;
    out.description.robot.pose = *options.start_pose;
    pose_where = {path + " (~start_pose)", 0};
  }
  const double res = options.resolution > 0 ? options.resolution : out.description.resolution;
  out.grid = rasterizeWorld(out.description, res);
  out.start = out.description.robot.pose;
  checkStartPose(out.grid, out.start, options.robot_radius, pose_where);
  return out;
}

}  // namespace stage_like_sim
