// LayoutOracle backed by the map_analyzer/predict_layout service, with a wall-clock timeout
// (a roscpp service call has none): the call runs on a worker thread that is abandoned on timeout.
#pragma once
#include <string>

#include "partial_map/strategies/layout_oracle.h"

namespace partial_map {

class LayoutServiceClient : public LayoutOracle {
 public:
  // map_frame: the frame of the maps sent (map_analyzer stamps its markers with it).
  LayoutServiceClient(std::string service, double timeout_s, std::string map_frame = "map")
      : service_(std::move(service)), timeout_s_(timeout_s), map_frame_(std::move(map_frame)) {}
  // Sends `grid` itself (same cells, resolution and origin as the request's map it was made from).
  LayoutPrediction predict(const GridMap& grid, const std::vector<Frontier>& frontiers) override;

 private:
  std::string service_;
  double timeout_s_;
  std::string map_frame_;
};

}  // namespace partial_map
