// One design evaluation (paper Section 3): plan grasps for the task, simulate the filtered targets, re-simulate the
// successes under the task's pose uncertainty, and compute the indices.
//
// Common random numbers: the plan depends only on (scene, gripper opening, task, seed), and each perturbation only
// on (seed, grasp index), so two designs evaluated with one seed see the same grasps where they can, and the
// objective is not needlessly noisy between them. Everything is bit-identical for any thread count.
//
// Perturbation (robustness): the grasp pose is moved in its own frame by a translation and a rotation vector whose
// components are each drawn uniformly within +-position_spread and +-angle_spread (or as gaussians of those sigmas),
// the original implementation's later choice.
#pragma once

#include <functional>

#include "geometry/feasibility.hpp"
#include "sim/grasp_batch.hpp"
#include "sim/grasp_planner.hpp"
#include "sim/quality_indices.hpp"

namespace glab {

// The version of the simulation and evaluation code, part of every cached result's key: bump it whenever a change
// can alter any simulated number, so stale results in a database are simulated again rather than reused.
inline constexpr const char* kSimulationVersion = "gripperlab-sim-23";

struct EvaluationSettings {
  std::size_t grasps = 100;  // filtered targets to simulate
  std::uint64_t seed = 1;
  int threads = 1;
  bool robustness = true;  // re-simulate the successes perturbed (R); off: R is empty
  bool keyframes = false;  // keep the keyframes of the first target of each outcome (Evaluation::representatives)
  SimulationSettings simulation;
  FeasibilityLimits limits;
  AlignmentSettings alignment;
  Weights weights;
  // Called as grasps finish: (done, total) over both rounds.
  std::function<void(std::size_t, std::size_t)> progress;
};

struct Evaluation {
  FingerDesign design;
  Feasibility feasibility;
  PlanStats plan;
  std::vector<Grasp> targets;             // the simulated filtered targets, in order
  std::vector<GraspRecord> records;       // one per target
  std::vector<RepresentativeGrasp> representatives;  // with EvaluationSettings::keyframes; indices into targets
  std::vector<std::size_t> perturbed_of;  // for each perturbed record, the index of the target it perturbs
  std::vector<Eigen::Isometry3d> perturbed_X_WG;
  std::vector<GraspRecord> perturbed;
  Indices indices;
  double wall_s = 0;
};

// The perturbation of grasp `index` (its offset in the grasp frame).
Eigen::Isometry3d pose_perturbation(const Task& task, std::uint64_t seed, std::uint64_t index);

Evaluation evaluate_design(const Scene& scene, const Gripper& gripper, const Task& task, const EvaluationSettings& s);

}  // namespace glab
