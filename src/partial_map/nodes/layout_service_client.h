// LayoutOracle backed by the map_analyzer/predict_layout service, with a wall-clock timeout
// (a roscpp service call has none): the call runs on a worker thread that is abandoned on timeout.
#pragma once
#include <string>

#include <nav_msgs/OccupancyGrid.h>

#include "partial_map/strategies/layout_oracle.h"

namespace partial_map {

class LayoutServiceClient : public LayoutOracle {
 public:
  LayoutServiceClient(std::string service, double timeout_s) : service_(std::move(service)), timeout_s_(timeout_s) {}
  // The map message of the current request (forwarded unchanged to the analyzer).
  void setMap(const nav_msgs::OccupancyGrid* map) { map_ = map; }
  LayoutPrediction predict(const GridMap& grid, const std::vector<Frontier>& frontiers) override;

 private:
  std::string service_;
  double timeout_s_;
  const nav_msgs::OccupancyGrid* map_ = nullptr;
};

}  // namespace partial_map
