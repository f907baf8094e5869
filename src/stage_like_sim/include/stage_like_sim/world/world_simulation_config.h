// The simulation a loaded world asks for, before the simulator node's parameters override it
// (doc/simulator.md, Parameters): the laser of the chosen ranger (laser_selection.h), one scan per
// Stage interval_sim, the robot's velocity and acceleration bounds and its odom_error where the world
// gives them, SimulationConfig's defaults elsewhere; and the check of the final configuration.
#pragma once

#include <string>

#include "stage_like_sim/world/simulation.h"
#include "stage_like_sim/world/world_description.h"

namespace stage_like_sim {

// `laser` may be nullptr (no ranger: the default laser).
SimulationConfig worldSimulationConfig(const WorldDescription& world, const RangerSpec* laser);

// Empty when the simulation can run with `config`; else what is wrong, as one line.
std::string simulationConfigProblem(const SimulationConfig& config);

}  // namespace stage_like_sim
