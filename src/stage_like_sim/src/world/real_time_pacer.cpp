#include "stage_like_sim/world/real_time_pacer.h"

namespace stage_like_sim {

RealTimePacer::Decision RealTimePacer::check(double wall, double sim, double dt) {
  Decision d;
  if (rtf_ <= 0) return d;
  const double due = (sim + dt - sim_anchor_) / rtf_;  // wall s after the anchor
  const double now = wall - wall_anchor_;
  if (due > now) {
    d.wait = due - now;
    return d;
  }
  if (now - due > max_lag_) {
    d.fell_behind = true;
    anchor(wall, sim);
  }
  return d;
}

}  // namespace stage_like_sim
