// The CLI layer: the options of the commands that evaluate designs (evaluate, optimize, slice, sweep).
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "sim/evaluation.hpp"

namespace glab {

// --grasps, --seed, --threads, --weights, --stress-limit, --volume-limit (as the finger command has them), and
// --desired-pose / --desired-axis for the alignment index.
struct EvaluationArgs {
  std::size_t grasps = 100;
  std::uint64_t seed = 1;
  int threads = 0;
  std::string weights = "S=1,R=1,C=1,W=1,A=1,V=1,zeta=1";
  double stress_limit = FeasibilityLimits{}.stress_limit;
  double volume_limit_cm3 = FeasibilityLimits{}.max_volume * 1e6;
  std::vector<double> desired_pose;  // object in the gripper frame: x y z (m) roll pitch yaw (degrees)
  std::vector<double> desired_axis;  // in the gripper frame: the object may turn about it in the desired pose
};
void add_evaluation_options(CLI::App& cmd, EvaluationArgs& args, const std::string& default_weights = "");
EvaluationSettings evaluation_settings(const EvaluationArgs& args);  // throws InputError for bad weights

}  // namespace glab
