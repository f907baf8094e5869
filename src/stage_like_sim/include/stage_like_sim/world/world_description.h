// What a loaded world contains, independent of its file format (Stage .world
// or map_server .yaml): obstacle geometry in the world frame, the robot and
// its range sensors. The rasterizer turns it into the ground-truth grid.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "stage_like_sim/geometry/pose2d.h"
#include "stage_like_sim/world/world_error.h"

namespace stage_like_sim {

// An obstacle bitmap placed in the world: pixel (px, py) (y up, pixel units,
// py = 0 the bottom row) covers the square [px, px+1] x [py, py+1] mapped by
//   local = ((p - center) * scale),  world = compose(frame, local).
struct PlacedBitmap {
  int width = 0, height = 0;
  std::vector<uint8_t> obstacle;  // row-major, row 0 = bottom row (y up)
  Point2D center;                 // in pixel units
  double scale_x = 1.0, scale_y = 1.0;  // metres per pixel
  Pose2D frame;
  std::string source;  // file name, for messages
};

struct ObstaclePolygon {
  std::vector<Point2D> points;  // world frame
  std::string source;           // "file:line (model name)"
};

// A range sensor (a Stage 4 ranger sensor, a Stage 3 laser, or one sonar).
struct RangerSpec {
  std::string name;         // model name, or its macro name when unnamed
  Pose2D pose;              // in the robot's base_link frame
  double range_min = 0.0, range_max = 8.0;
  double fov = M_PI;        // radians
  int samples = 180;
  double noise_sigma = -1;  // metres; < 0: not given in the world
  SourceLocation where;
};

struct RobotSpec {
  std::string name;
  Pose2D pose;  // world frame
  SourceLocation where, pose_where;
  std::vector<RangerSpec> rangers;
  // Limits from the world (Stage velocity_bounds / acceleration_bounds); < 0 = not given.
  double max_linear_speed = -1, max_angular_speed = -1;
  double max_linear_accel = -1, max_angular_accel = -1;
  // Stage odom_error [x y (z) a] when the world asks for localization "odom"; empty otherwise.
  std::vector<double> odom_error;
};

struct WorldDescription {
  std::string source;        // the world file
  double resolution = 0.02;  // Stage's raytrace resolution (metres per cell)
  double interval_sim = 0.1; // seconds (Stage interval_sim)
  std::vector<PlacedBitmap> bitmaps;
  std::vector<ObstaclePolygon> polygons;
  bool has_robot = false;
  RobotSpec robot;
  std::vector<std::string> warnings;
};

}  // namespace stage_like_sim
