// Do the 95 % intervals of sim/quality_indices.hpp cover? Each test draws 400 independent samples from a population
// whose index is known and counts how often the interval holds it: 93-97 % of the time for a 95 % interval (the
// count's own standard deviation is 1.1 %). Synthetic records, no simulation. Label `statistics`: thousands of
// index computations, so the sanitizer run leaves them out (the same code runs there in quality_indices_test).
#include "sim/quality_indices.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "pose_family_mixtures.hpp"
#include "sim/parallel.hpp"

namespace glab {
namespace {

constexpr int kTrials = 400;

void expect_coverage(int covered, const std::string& what) {
  std::printf("%s: covered in %d of %d\n", what.c_str(), covered, kTrials);
  EXPECT_GE(covered * 100, 93 * kTrials) << what << ": the interval held the true value in " << covered;
  EXPECT_LE(covered * 100, 97 * kTrials) << what << ": the interval held the true value in " << covered;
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
      // Every pose the same: A has one family and nothing to bootstrap but its fit.
      in.grasps.push_back(r);
    }
    in.alignment.half_splits = 0;  // A is not under test here: its refitted halves would only cost time
    W += holds(compute_indices(in, Weights{}).W, 1.0 / 3);
  }
  expect_coverage(W, "W");
}

// A, on the mixtures of pose_models_test: one family, two families, a family in uniform scatter. Its interval is the
// studentised bootstrap's, widened to at least A +- 1.96 SE of refitted halves (docs/indices.md, "Coverage").
TEST(QualityIndicesCoverage, BootstrapIntervalOfACovers) {
  for (const auto& families : {test::one_family(), test::two_families(), test::family_in_scatter()}) {
    // The draws are independent, two at a time (each into its own slot; the count does not depend on the order).
    std::vector<char> held(kTrials, 0);
    const double truth = test::Mixture(families, 150, 1000).true_alignment();
    parallel_for(kTrials, 2, [&](std::size_t t) {
      const test::Mixture m(families, 150, 1000 + static_cast<std::uint64_t>(t));
      IndexInputs in;
      for (std::size_t i = 0; i < m.after.size(); ++i) {
        GraspRecord r = with_outcome(Outcome::success);
        r.X_GO_before = m.before[i];
        r.X_GO_after = m.after[i];
        in.grasps.push_back(r);
      }
      in.seed = 1000 + static_cast<std::uint64_t>(t);
      held[t] = holds(compute_indices(in, Weights{}).A, m.true_alignment());
    });
    int A = 0;
    for (char h : held) A += h;
    expect_coverage(A, "A of " + std::to_string(families.size()) + " families, share " +
                           std::to_string(families[0].share) + " (true A " + std::to_string(truth) + ")");
  }
}

}  // namespace
}  // namespace glab
