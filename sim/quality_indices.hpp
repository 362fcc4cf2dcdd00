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
// - A (eqs. 9-10): the share of the object's pose scatter that the grasp removed, over the grasps that ended in
//   success or interference: the mean of each end pose's local alignment, its neighbours its family, with the
//   freedom of the pose family it belongs to (sim/pose_models.hpp: LocalAlignment, smooth in the poses). With a
//   desired pose, the only family is that pose with its axis (the user's "stable pose").
// - Intervals: Wilson score intervals for S, R and C; percentile bootstrap (seeded) for W; studentised bootstrap for
//   A, each resample's local families re-weighted by its multiplicities.
// - Q = (prod q_i^w_i)^(1 / sum w_i) over the indices with w_i > 0; 0 when any of them is 0.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/grasp_simulator.hpp"
#include "sim/pose_models.hpp"

namespace glab {

struct Interval {
  double value = 0, low = 0, high = 0;
  std::size_t n = 0;  // sample size behind it
};

// Wilson score interval of k successes in n trials at 95 % (z = 1.96); value k/n. n = 0 gives all zeros.
Interval wilson_interval(std::size_t k, std::size_t n);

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
  int threads = 1;                     // for A's resamples; the indices do not depend on it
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
