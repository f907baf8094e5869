#include "partial_map/frontier_rules.h"

#include <memory>

#include "partial_map/visible_area_gain.h"

namespace partial_map {

const char* const kDropTooSmall = "too_small";
const char* const kDropUnreachable = "unreachable";
const char* const kDropLittleUnknown = "little_unknown";

void applyFrontierRules(const GridMap& grid, const Cell& start, const FrontierRules& rules,
                        std::vector<Frontier>* frontiers, std::vector<DroppedFrontier>* dropped) {
  if (!rules.any() || frontiers->empty()) return;
  std::unique_ptr<FootprintReach> reach;
  if (rules.drop_unreachable) reach = std::make_unique<FootprintReach>(grid, start, rules.robot_radius);
  // The robot cannot be where the map says its disc cannot move: the test is wrong about its
  // surroundings here (a passage mapped narrower than it is), so it decides nothing this time.
  if (reach && reach->confined()) reach.reset();
  VisibleAreaParams view;
  view.range = rules.laser_range;
  view.num_samples = 1;  // where the robot will stand: the goal
  VisibleAreaGain visible(view);
  std::vector<Frontier> kept;
  kept.reserve(frontiers->size());
  for (Frontier& f : *frontiers) {
    DroppedFrontier d;
    d.properties.frontier_id = f.id;
    d.properties.cells = static_cast<int>(f.cells.size());
    d.properties.size_m = d.properties.cells * grid.resolution();
    // A small tolerance: 3 cells of 0.1 m are 0.3 m.
    if (d.properties.size_m + 1e-9 < rules.min_size_m) d.reason = kDropTooSmall;
    if (d.reason.empty() && reach) {
      d.properties.footprint_reachable = false;
      for (const Cell& c : f.cells)
        if (reach->touches(c)) {
          d.properties.footprint_reachable = true;
          break;
        }
      if (!d.properties.footprint_reachable) d.reason = kDropUnreachable;
    }
    if (d.reason.empty() && rules.min_visible_unknown_m2 > 0.0) {
      // Counting stops at the threshold: a kept frontier's area is not reported, a dropped one's is exact.
      d.properties.visible_unknown_m2 = visible(grid, f.candidate, rules.min_visible_unknown_m2);
      if (d.properties.visible_unknown_m2 < rules.min_visible_unknown_m2) d.reason = kDropLittleUnknown;
    }
    if (d.reason.empty()) {
      kept.push_back(std::move(f));
    } else {
      d.frontier = std::move(f);
      dropped->push_back(std::move(d));
    }
  }
  *frontiers = std::move(kept);
}

}  // namespace partial_map
