// A* benchmark (issue target: median under 50 ms on a 1000 x 600 costmap).
//   rosrun stage_like_sim benchmark_planner [--width 1000] [--height 600] [--runs 30] [--seed 1]
// The map is an office-like floor: a lattice of 6 x 5 m rooms with 1 m doors, a corridor, random
// furniture and a quarter of the cells unknown, inflated as the planner node does. Each run plans
// between two random free cells at least half the map apart. Prints per-run figures and a summary.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <time.h>

#include "stage_like_sim/planning/astar_planner.h"
#include "stage_like_sim/planning/costmap_inflation.h"

namespace sp = stage_like_sim::planning;

namespace {
sp::OccupancyGrid officeFloor(int w, int h, std::mt19937& rng) {
  sp::OccupancyGrid g;
  g.geometry.width = w;
  g.geometry.height = h;
  g.geometry.resolution = 0.1;
  g.data.assign(g.geometry.size(), 0);
  auto set = [&](int x, int y, int8_t v) {
    if (x >= 0 && y >= 0 && x < w && y < h) g.data[g.geometry.index(x, y)] = v;
  };
  const int room_w = 60, room_h = 50, corridor = h / 2;
  for (int x = 0; x < w; ++x)
    for (int y = 0; y < h; ++y) {
      const bool border = x < 2 || y < 2 || x >= w - 2 || y >= h - 2;
      const bool vwall = x % room_w < 2 && std::abs(y - corridor) > 10;
      const bool hwall = y % room_h < 2 && std::abs(y - corridor) > 10;
      const bool corridor_wall = std::abs(y - corridor) == 10 || std::abs(y - corridor) == 11;
      if (border || vwall || hwall || corridor_wall) set(x, y, 100);
    }
  // Doors: one per room side towards the corridor and one between neighbouring rooms.
  for (int x = 0; x < w; x += room_w)
    for (int y = 0; y < h; y += room_h) {
      for (int d = 0; d < 10; ++d) {
        for (int t = 0; t < 2; ++t) {
          set(x + t, y + 20 + d, 0);                 // door in the vertical wall
          set(x + 25 + d, y + t, 0);                 // door in the horizontal wall
        }
      }
    }
  for (int x = 20; x < w; x += room_w)
    for (int d = 0; d < 10; ++d)
      for (int t : {-11, -10, 10, 11}) set(x + d, corridor + t, 0);  // doors onto the corridor
  std::uniform_int_distribution<int> ux(3, w - 10), uy(3, h - 10), us(2, 8);
  for (int i = 0; i < w * h / 4000; ++i) {  // furniture
    const int x = ux(rng), y = uy(rng), sx = us(rng), sy = us(rng);
    if (std::abs(y - corridor) < 14) continue;
    for (int a = 0; a < sx; ++a)
      for (int b = 0; b < sy; ++b) set(x + a, y + b, 100);
  }
  for (int y = 0; y < h; ++y)  // the unexplored east quarter
    for (int x = 3 * w / 4; x < w; ++x)
      if (g.data[g.geometry.index(x, y)] == 0) g.data[g.geometry.index(x, y)] = -1;
  return g;
}

// CPU time of this thread: on a machine shared with other jobs, wall time also counts waiting for a core.
double threadCpuMs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

int argInt(int argc, char** argv, const char* name, int dflt) {
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], name) == 0) return std::atoi(argv[i + 1]);
  return dflt;
}
}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "-h") || !std::strcmp(argv[i], "--help")) {
      std::printf("usage: benchmark_planner [--width 1000] [--height 600] [--runs 30] [--seed 1]\n");
      return 0;
    }
  const int w = argInt(argc, argv, "--width", 1000), h = argInt(argc, argv, "--height", 600);
  const int runs = argInt(argc, argv, "--runs", 30), seed = argInt(argc, argv, "--seed", 1);
  if (w < 50 || h < 50 || runs < 1) {
    std::fprintf(stderr, "benchmark_planner: need --width, --height >= 50 and --runs >= 1\n");
    return 2;
  }
  std::mt19937 rng(seed);
  const sp::OccupancyGrid grid = officeFloor(w, h, rng);
  auto t0 = std::chrono::steady_clock::now();
  const sp::Costmap cm = sp::inflateOccupancyGrid(grid, sp::InflationParams());
  const double inflate_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  sp::AStarPlanner astar;
  std::uniform_int_distribution<int> ux(0, w - 1), uy(0, h - 1);
  std::vector<double> times, cpu_times;
  int found = 0;
  std::printf("costmap %d x %d cells (%.0f x %.0f m), inflation %.1f ms\n", w, h, w * 0.1, h * 0.1, inflate_ms);
  std::printf("%4s %20s %20s %8s %10s %9s %9s\n", "run", "start", "goal", "found", "expanded", "wall ms", "cpu ms");
  for (int r = 0; r < runs; ++r) {
    int sx, sy, gx, gy;
    do {
      sx = ux(rng); sy = uy(rng); gx = ux(rng); gy = uy(rng);
    } while (!cm.isTraversable(sx, sy) || !cm.isTraversable(gx, gy) || std::hypot(gx - sx, gy - sy) < 0.5 * w);
    t0 = std::chrono::steady_clock::now();
    const double c0 = threadCpuMs();
    const sp::PlanResult res = astar.plan(cm, sx, sy, gx, gy);
    const double cpu = threadCpuMs() - c0;
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    times.push_back(ms);
    cpu_times.push_back(cpu);
    found += res.found;
    char s[32], g[32];
    std::snprintf(s, sizeof s, "(%d,%d)", sx, sy);
    std::snprintf(g, sizeof g, "(%d,%d)", gx, gy);
    std::printf("%4d %20s %20s %8s %10zu %9.2f %9.2f\n", r, s, g, res.found ? "yes" : "no", res.expansions, ms, cpu);
  }
  double mean = 0;
  for (double t : times) mean += t;
  mean /= times.size();
  std::printf("A* over %d runs (%d found): wall median %.2f ms, mean %.2f ms, min %.2f ms, max %.2f ms; "
              "CPU median %.2f ms (target: median < 50 ms)\n",
              runs, found, median(times), mean, *std::min_element(times.begin(), times.end()),
              *std::max_element(times.begin(), times.end()), median(cpu_times));
  return 0;
}
