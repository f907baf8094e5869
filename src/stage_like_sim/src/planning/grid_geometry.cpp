#include "stage_like_sim/planning/grid_geometry.h"

namespace stage_like_sim {
namespace planning {

double normalizeAngle(double a) {
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a < 0) a += 2.0 * M_PI;
  return a - M_PI;
}

}  // namespace planning
}  // namespace stage_like_sim
