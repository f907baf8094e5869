// What the layout strategy needs from the layout prediction module (thesis §4.2.3), kept abstract
// so the library stays ROS-free: the node implements it with the map_analyzer/predict_layout call.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "partial_map/frontier_detection.h"
#include "partial_map/grid_map.h"

namespace partial_map {

// A room of the layout (explore_msgs/Room): the strategies that reason per room (layout_room_first)
// need its polygon, not only the scalar gain of its tied frontier.
struct LayoutRoom {
  int id = 0;
  std::vector<Point2> polygon;  // map frame [m], exterior ring, observed part plus the §4.3.4 extension
  bool partial = false;
  int frontier_id = -1;         // the frontier §4.2.3 ties to the room, -1 when none
  double real_area = 0.0;       // unknown area inside the polygon [m^2] (§4.3.5)
  double external_area = 0.0;   // [m^2] (§4.3.5, doc/thesis_choices.md item 5)
};

struct LayoutPrediction {
  bool ok = false;
  std::string error;           // why ok is false (timeout, service down, analyzer error)
  std::map<int, double> gains; // frontier id -> predicted unexplored area of its partial room [m^2]
  std::vector<LayoutRoom> rooms; // empty when the oracle gives no polygons
  bool early_stop = false;     // every partial room's external area is below the threshold (§4.4)
  double latency_s = -1.0;     // wall time of the call, negative when it was not made
};

class LayoutOracle {
 public:
  virtual ~LayoutOracle() = default;
  virtual LayoutPrediction predict(const GridMap& grid, const std::vector<Frontier>& frontiers) = 0;
};

}  // namespace partial_map
