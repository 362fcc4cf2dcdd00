// Do the 95 % intervals of sim/quality_indices.hpp cover? Each test draws 400 independent samples from a population
// whose index is known and counts how often the interval holds it: 93-97 % of the time for a 95 % interval (the
// count's own standard deviation is 1.1 %). Synthetic records, no simulation. Label `statistics`: hundreds of index
// computations, so the sanitizer run leaves them out (the same code runs there in quality_indices_test).
// A's interval is not here: it does not cover yet (issue 26).
#include "sim/quality_indices.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "sim/random.hpp"

namespace glab {
namespace {

constexpr int kTrials = 400;

void expect_coverage(int covered, const std::string& what) {
  const double share = static_cast<double>(covered) / kTrials;
  std::printf("%s: covered in %d of %d\n", what.c_str(), covered, kTrials);
  EXPECT_GE(share, 0.93) << what << ": the interval held the true value in " << covered << " of " << kTrials;
  EXPECT_LE(share, 0.97) << what << ": the interval held the true value in " << covered << " of " << kTrials;
}

bool holds(const Interval& i, double truth) { return i.low <= truth && truth <= i.high; }

GraspRecord with_outcome(Outcome o) {
  GraspRecord r;
  r.outcome = o;
  return r;
}

// S, R and C: binomial shares of the outcomes, 150 grasps and 120 perturbed re-runs a sample.
TEST(QualityIndicesCoverage, WilsonIntervalsOfSRAndCCover) {
  const double p_success = 0.5, p_interference = 0.2, p_perturbed = 0.8;
  int S = 0, R = 0, C = 0;
  for (int t = 0; t < kTrials; ++t) {
    GraspRng rng(21, static_cast<std::uint64_t>(t));
    IndexInputs in;
    in.bootstrap = 0;  // the Wilson intervals need none
    for (int i = 0; i < 150; ++i) {
      const double u = rng.uniform();
      in.grasps.push_back(with_outcome(u < p_success                    ? Outcome::success
                                       : u < p_success + p_interference ? Outcome::interference
                                                                        : Outcome::dropped));
    }
    for (int i = 0; i < 120; ++i)
      in.perturbed.push_back(with_outcome(rng.uniform() < p_perturbed ? Outcome::success : Outcome::slipped));
    in.filtered_samples = in.grasps.size();  // every filtered sample simulated
    const Indices x = compute_indices(in, Weights{});
    S += holds(x.S, p_success);
    R += holds(x.R, p_perturbed);
    C += holds(x.C, p_success + p_interference);
  }
  expect_coverage(S, "S");
  expect_coverage(R, "R");
  expect_coverage(C, "C");
}

// W: the mean of min(1, epsilon / mu) over 100 successes, epsilon / mu = u^2 with u uniform (mean 1/3, skewed).
TEST(QualityIndicesCoverage, BootstrapIntervalOfWCovers) {
  int W = 0;
  for (int t = 0; t < kTrials; ++t) {
    GraspRng rng(22, static_cast<std::uint64_t>(t));
    IndexInputs in;
    in.friction = 0.5;
    for (int i = 0; i < 100; ++i) {
      GraspRecord r = with_outcome(Outcome::success);
      const double u = rng.uniform();
      r.wrench.epsilon = in.friction * u * u;
      in.grasps.push_back(r);
    }
    W += holds(compute_indices(in, Weights{}).W, 1.0 / 3);
  }
  expect_coverage(W, "W");
}

}  // namespace
}  // namespace glab
