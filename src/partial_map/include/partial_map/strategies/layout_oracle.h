// What the layout strategy needs from the layout prediction module (thesis §4.2.3), kept abstract
// so the library stays ROS-free: the node implements it with the map_analyzer/predict_layout call.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "partial_map/frontier_detection.h"
#include "partial_map/grid_map.h"

namespace partial_map {

struct LayoutPrediction {
  bool ok = false;
  std::string error;           // why ok is false (timeout, service down, analyzer error)
  std::map<int, double> gains; // frontier id -> predicted unexplored area of its partial room [m^2]
  bool early_stop = false;     // every partial room's external area is below the threshold (§4.4)
  double latency_s = -1.0;     // wall time of the call, negative when it was not made
};

class LayoutOracle {
 public:
  virtual ~LayoutOracle() = default;
  virtual LayoutPrediction predict(const GridMap& grid, const std::vector<Frontier>& frontiers) = 0;
};

}  // namespace partial_map
