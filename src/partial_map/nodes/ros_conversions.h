// Message <-> library conversions shared by the exploration and navigator nodes.
#pragma once
#include <string>
#include <vector>

#include <explore_msgs/Frontier.h>
#include <explore_msgs/FrontierProperties.h>
#include <nav_msgs/OccupancyGrid.h>

#include "partial_map/frontier_detection.h"
#include "partial_map/frontier_properties.h"
#include "partial_map/grid_map.h"

namespace partial_map {

// False (with the reason) for an empty or inconsistent grid, or a rotated origin.
bool toGridMap(const nav_msgs::OccupancyGrid& msg, GridMap* grid, std::string* error);
geometry_msgs::Point toPoint(const GridMap& grid, const Cell& c);
explore_msgs::Frontier toFrontierMsg(const GridMap& grid, const Frontier& f);
explore_msgs::FrontierProperties toPropertiesMsg(const FrontierProperties& p, const std::string& dropped_reason = "");
FrontierProperties fromPropertiesMsg(const explore_msgs::FrontierProperties& m);
}  // namespace partial_map
