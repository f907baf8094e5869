// The simulator node's ~parameters (doc/simulator.md, Parameters): the world, the simulation's settings
// over the world's own, and those of the loop (SimulationStepper).
#pragma once

#include <string>

#include <ros/node_handle.h>

#include "stage_like_sim/world/simulation.h"
#include "stage_like_sim/world/simulation_stepper.h"
#include "stage_like_sim/world/world_loader.h"

namespace simulator_params {

struct SimulatorSetup {
  std::string world_path;
  stage_like_sim::LoadedWorld world;
  stage_like_sim::SimulationConfig config;
  stage_like_sim::StepperParams stepper;
  double ground_truth_resolution = 0.1;  // m, /simulator/ground_truth
};

// Reads every ~parameter and loads the world, logging what it refuses (ROS_FATAL) and the world's
// warnings. 0 on success, else the node's exit status: 2 without ~world, 1 for a refused world or
// invalid parameters.
int readSetup(const ros::NodeHandle& pnh, SimulatorSetup& out);

}  // namespace simulator_params
