// A LayoutOracle for the strategy tests: returns `answer` and counts the calls.
#pragma once
#include <vector>

#include "partial_map/strategies/layout_oracle.h"

namespace partial_map {

class FakeOracle : public LayoutOracle {
 public:
  LayoutPrediction answer;
  int calls = 0;
  LayoutPrediction predict(const GridMap&, const std::vector<Frontier>&) override {
    ++calls;
    return answer;
  }
};

}  // namespace partial_map
