// The simulator's wall-clock pacing (doc/simulator.md, Time): simulated time advances real_time_factor
// times faster than wall time, or as fast as the machine allows with 0. A step runs once its end is due;
// more than max_lag wall seconds behind, the pacer starts again from the present instead of bursting
// through the backlog (the node warns then, as Stage would fall behind).
#pragma once

namespace stage_like_sim {

class RealTimePacer {
 public:
  RealTimePacer(double real_time_factor, double max_lag) : rtf_(real_time_factor), max_lag_(max_lag) {}

  // From now on, simulated time `sim` corresponds to wall time `wall` (at start, after a pause).
  void anchor(double wall, double sim) {
    wall_anchor_ = wall;
    sim_anchor_ = sim;
  }

  struct Decision {
    double wait = 0.0;         // > 0: the step is not due yet; wall seconds until it is
    bool fell_behind = false;  // the step was more than max_lag late: re-anchored at (wall, sim)
  };

  // Whether the step from simulated time `sim` to `sim + dt` may run at wall time `wall` (seconds of
  // any monotonic clock).
  Decision check(double wall, double sim, double dt);

 private:
  double rtf_, max_lag_;
  double wall_anchor_ = 0.0, sim_anchor_ = 0.0;
};

}  // namespace stage_like_sim
