// Small helpers shared by the world gtests: temporary files, a grid builder,
// and a simulation of a loaded Stage world as the simulator node sets it up.
#pragma once

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "stage_like_sim/world/grid_map.h"
#include "stage_like_sim/world/laser_selection.h"
#include "stage_like_sim/world/simulation.h"
#include "stage_like_sim/world/world_loader.h"

namespace test_helpers {

inline std::string tempDir() {
  char tmpl[] = "/tmp/stage_like_sim_test_XXXXXX";
  const char* d = mkdtemp(tmpl);
  return d ? std::string(d) : std::string("/tmp");
}

inline std::string writeFile(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// Binary PGM (P5), rows top to bottom, one byte per pixel.
inline std::string writePgm(const std::string& dir, const std::string& name, int w, int h,
                            const std::vector<unsigned char>& px) {
  std::string s = "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  s.append(reinterpret_cast<const char*>(px.data()), px.size());
  return writeFile(dir, name, s);
}

// Grid from ASCII rows, top row first ('#' = obstacle), origin (0, 0).
inline stage_like_sim::GridMap gridFromAscii(const std::vector<std::string>& rows, double res) {
  const int h = static_cast<int>(rows.size()), w = static_cast<int>(rows[0].size());
  stage_like_sim::GridMap g(w, h, res, {0.0, 0.0});
  for (int r = 0; r < h; ++r)
    for (int x = 0; x < w; ++x) g.set(x, h - 1 - r, rows[r][x] == '#');
  return g;
}

// The simulation the simulator node would run for `w`: the world's laser (as
// selectLaser picks it) without noise, the world's speed limits, the default radius.
inline stage_like_sim::Simulation simulationOf(const stage_like_sim::LoadedWorld& w) {
  using namespace stage_like_sim;
  SimulationConfig c;
  if (const RangerSpec* r = selectLaser(w.description.robot.rangers, "")) {
    c.laser.range_min = r->range_min;
    c.laser.range_max = r->range_max;
    c.laser.fov = r->fov;
    c.laser.samples = r->samples;
    c.laser.mount = r->pose;
  }
  c.laser.noise_sigma = 0.0;
  const RobotSpec& rs = w.description.robot;
  if (rs.max_linear_speed > 0) c.limits.max_linear_speed = rs.max_linear_speed;
  if (rs.max_angular_speed > 0) c.limits.max_angular_speed = rs.max_angular_speed;
  return Simulation(w.grid, w.start, c);
}

// First scan of a simulation (the laser fires before the robot has moved).
inline std::vector<float> firstScan(stage_like_sim::Simulation& sim) {
  while (!sim.step().scan) {
  }
  return sim.ranges();
}

// Drives straight at `speed` until the robot stalls or `max_seconds` pass; true on a stall.
inline bool driveUntilStall(stage_like_sim::Simulation& sim, double speed, double max_seconds) {
  const double end = sim.time() + max_seconds;
  while (sim.time() < end) {
    sim.setCommand(speed, 0.0);
    if (sim.step().odom && sim.stalledSinceLastOdom()) return true;
  }
  return false;
}

}  // namespace test_helpers
