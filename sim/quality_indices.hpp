// Gripper quality indices (paper Section 4) from simulated grasp records, each with its sample size and a 95 %
// interval, and the objective Q (eq. 15).
//
// Choices the paper leaves open (documented once more in the README, "Quality indices"):
// - S = successes / (filtered targets simulated - unstable runs): unstable runs are discarded, as the original did.
// - R = successes among the perturbed re-runs of the successes / those re-runs (unstable ones discarded).
// - C = (successes + interferences) / filtered samples (the ideal gripper's filtered grasp space).
// - W = mean over successes of min(1, epsilon / mu): the worst-direction wrench a grasp resists, as a fraction of
//   mu, the tangential push one unit-normal contact can resist. For a parallel-jaw grasp epsilon <= mu, so W is in
//   [0, 1]; 1 means no direction is weaker than friction itself.
// - A (eqs. 9-10): stable pose models are found by RANSAC among the after-grasp object poses in the gripper frame
//   of the grasps that ended in success or interference. A model is an axis n fixed in both the gripper and the
//   object frame, about which the object may still turn and along which it may still slide (a cylinder in a V
//   groove); a pose belongs to it when its rotation keeps n within `angle_tolerance` and its position is within
//   `position_tolerance` of the model's line. A model's alignment is the share of its members' pose scatter the
//   grasp removed, a_j = max(0, 1 - rms_after / rms_before), both measured as distances to the model (position in
//   units of `position_scale`, angle in units of `angle_scale`, combined as a Euclidean norm); A = sum_j n_j a_j / N
//   over models of at least `min_members` poses (eq. 9 with the basin radius normalised this way). A gripper that
//   cradles every grasp into one pose scores near 1; one that leaves the object where it was scores 0.
//   With a desired pose, the only model is that pose with its axis (the user's "stable pose").
// - Intervals: Wilson score intervals for S, R and C; percentile bootstrap (seeded) for W and A, the models being
//   kept fixed while the grasps are resampled.
// - Q = (prod q_i^w_i)^(1 / sum w_i) over the indices with w_i > 0; 0 when any of them is 0.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/grasp_simulator.hpp"

namespace glab {

struct Interval {
  double value = 0, low = 0, high = 0;
  std::size_t n = 0;  // sample size behind it
};

// Wilson score interval of k successes in n trials at 95 % (z = 1.96); value k/n. n = 0 gives all zeros.
Interval wilson_interval(std::size_t k, std::size_t n);

struct AlignmentSettings {
  double position_tolerance = 1e-3;         // m from the model's line
  double angle_tolerance = 0.03490658503988659;  // rad (2 deg) of the model axis
  double position_scale = 1e-3;             // m counted as one unit of pose distance
  double angle_scale = 0.017453292519943295;  // rad (1 deg) counted as one unit
  std::size_t min_members = 3;              // a model needs at least this many poses
  int ransac_pairs = 400;                   // candidate pairs per model search
  std::uint64_t seed = 1;
  // The user's desired pose (object in the gripper frame) and the axis, in the gripper frame, about which the
  // object may turn in it (zero: no freedom).
  std::optional<Eigen::Isometry3d> desired_X_GO;
  Eigen::Vector3d desired_axis_G = Eigen::Vector3d::Zero();
};

struct PoseModel {
  Eigen::Vector3d axis_G = Eigen::Vector3d::UnitZ();  // in the gripper frame
  Eigen::Vector3d axis_O = Eigen::Vector3d::UnitZ();  // the same axis in the object frame
  bool free_turn = true;                               // false: a fixed pose (no freedom about the axis)
  Eigen::Isometry3d X_GO = Eigen::Isometry3d::Identity();  // one pose of the model
  std::vector<std::size_t> members;                    // indices into the pose lists
  double rms_before = 0, rms_after = 0, alignment = 0;
};

// The distance of pose X_GO to the model in scaled units, and whether it is within the tolerances.
double pose_model_distance(const PoseModel& model, const Eigen::Isometry3d& X_GO, const AlignmentSettings& s,
                           bool* within = nullptr);

// RANSAC over `after` (and the matching `before`): models found greedily, largest first, members removed.
std::vector<PoseModel> find_pose_models(const std::vector<Eigen::Isometry3d>& before,
                                        const std::vector<Eigen::Isometry3d>& after, const AlignmentSettings& s);

struct Weights {
  double S = 1, R = 1, C = 1, W = 1, A = 1, V = 1, zeta = 1;
};
// "S=0,R=0,A=1,C=0,W=1,zeta=0.01,V=0.01"; unspecified ones keep `base`. Throws InputError for an unknown name, a
// value that is not a number, a negative weight or all weights zero.
Weights parse_weights(const std::string& text, Weights base = {});

struct IndexInputs {
  std::vector<GraspRecord> grasps;     // the filtered targets' records
  std::vector<GraspRecord> perturbed;  // the successes re-simulated under the task's pose uncertainty
  std::size_t filtered_samples = 0;    // the ideal gripper's filtered grasp space
  double friction = 0.11;              // finger-object mu, for W
  double V = 0, zeta = 0;              // the design's feasibility indices (eqs. 11, 14)
  AlignmentSettings alignment;
  int bootstrap = 400;                 // resamples for the W and A intervals
  std::uint64_t seed = 1;
};

struct OutcomeCounts {
  std::size_t success = 0, missed = 0, dropped = 0, slipped = 0, collision = 0, interference = 0, unstable = 0;
  std::size_t total() const { return success + missed + dropped + slipped + collision + interference + unstable; }
};
OutcomeCounts count_outcomes(const std::vector<GraspRecord>& records);

struct Indices {
  Interval S, R, C, W, A;
  double V = 0, zeta = 0;
  double Q = 0;  // with the weights given to compute_indices
  OutcomeCounts outcomes, perturbed_outcomes;
  std::size_t filtered_samples = 0;
  std::vector<PoseModel> pose_models;
};

Indices compute_indices(const IndexInputs& in, const Weights& weights);

// eq. 15 over the point values.
double objective(const Indices& indices, const Weights& weights);
double objective(const double (&q)[7], const double (&w)[7]);  // S, R, C, W, A, V, zeta
// Q's interval: eq. 15 at the lower and at the upper ends of the indices' intervals (V and zeta are exact). Q rises
// with every index, so the true Q lies inside whenever every index's true value lies inside its own interval: with
// k weighted interval indices, each at 95 %, that holds at least 1 - 0.05 k of the time (a conservative bound).
Interval objective_interval(const Indices& indices, const Weights& weights);

}  // namespace glab
