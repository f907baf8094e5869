// Message <-> library conversions shared by the partial_map nodes (exploration, navigator): grids,
// frontiers, and the planar poses (yaw <-> quaternion) every node reads and writes.
#pragma once
#include <string>
#include <vector>

#include <explore_msgs/Frontier.h>
#include <explore_msgs/FrontierProperties.h>
#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Quaternion.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/time.h>

#include "partial_map/frontier_detection.h"
#include "partial_map/frontier_properties.h"
#include "partial_map/goal_pose.h"
#include "partial_map/grid_map.h"

namespace partial_map {

// False (with the reason) for an empty or inconsistent grid, or a rotated origin.
bool toGridMap(const nav_msgs::OccupancyGrid& msg, GridMap* grid, std::string* error);
// The inverse of toGridMap (an unrotated origin).
nav_msgs::OccupancyGrid toOccupancyGrid(const GridMap& grid, const std::string& frame_id, const ros::Time& stamp);
geometry_msgs::Point toPoint(const GridMap& grid, const Cell& c);
explore_msgs::Frontier toFrontierMsg(const GridMap& grid, const Frontier& f);
explore_msgs::FrontierProperties toPropertiesMsg(const FrontierProperties& p, const std::string& dropped_reason = "");
FrontierProperties fromPropertiesMsg(const explore_msgs::FrontierProperties& m);

// Planar poses: the heading about z of a quaternion, and the quaternion of a heading (x = y = 0).
double yawOf(const geometry_msgs::Quaternion& q);
geometry_msgs::Quaternion quaternionFromYaw(double yaw);
Point2 toPoint2(const geometry_msgs::Point& p);
geometry_msgs::Point toPointMsg(const Point2& p);
Pose2 toPose2(const geometry_msgs::Pose& p);
// A goal with its quaternion as it is (goal_pose.h), and back.
GoalPose toGoalPose(const geometry_msgs::Pose& p, const std::string& frame_id);
geometry_msgs::Pose toPoseMsg(const GoalPose& g);
}  // namespace partial_map
