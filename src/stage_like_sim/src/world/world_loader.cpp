// Format dispatch and start-pose validation (see world_loader.h).
#include "stage_like_sim/world/world_loader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "stage_like_sim/world/disc_collision.h"
#include "stage_like_sim/world/map_server_loader.h"
#include "stage_like_sim/world/stage_world_loader.h"
#include "stage_like_sim/world/world_rasterizer.h"

namespace stage_like_sim {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// explore.launch turns a bundled name into worlds/NAME/NAME.world; for a name that is not there, say
// which names are (the folders of worlds/ holding their own NAME.world).
std::string bundledNamesHint(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  const fs::path folder = p.parent_path(), worlds = folder.parent_path();
  if (p.stem() != folder.filename() || worlds.filename() != "worlds") return "";
  std::error_code ec;
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(worlds, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_directory(ec) && fs::exists(entry.path() / (name + ".world"), ec)) names.push_back(name);
  }
  if (names.empty()) return "";
  std::sort(names.begin(), names.end());
  std::string hint = "no bundled world '" + p.stem().string() + "'; bundled:";
  for (const auto& n : names) hint += " " + n;
  return hint;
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
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    const std::string hint = bundledNamesHint(path);
    throw WorldError(path, hint.empty() ? "no such world file" : hint);
  }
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
