// Nelder-Mead design optimisation on objectives with a known optimum (no simulation), so that what is tested is the
// optimiser: it climbs, stays in bounds, records every evaluation and seeds as the paper does.
#include "runner/optimizer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/errors.hpp"

namespace glab {
namespace {

// Q = A = a bump peaked at normalised (0.3, 0.7) over cut_angle and cut_tilt; S, V, zeta 1 (accepted).
Indices bump(const FingerDesign& d, const std::vector<OptimizedParameter>& p, int* calls) {
  ++*calls;
  const double u = (d.*(p[0].info->field) - p[0].low) / (p[0].high - p[0].low);
  const double v = (d.*(p[1].info->field) - p[1].low) / (p[1].high - p[1].low);
  Indices x;
  x.S.value = 1;
  x.V = x.zeta = 1;
  x.A.value = std::exp(-((u - 0.3) * (u - 0.3) + (v - 0.7) * (v - 0.7)) / 0.1);
  x.Q = x.A.value;
  return x;
}

TEST(Optimizer, ClimbsToTheOptimumWithinBoundsAndRecordsEveryEvaluation) {
  OptimizerSettings s;
  s.parameters = parse_parameter_list("cut_angle,cut_tilt");
  s.seed_designs = 5;
  s.starts = 2;
  s.max_evaluations = 80;
  s.xtol = 1e-4;
  int calls = 0, reported = 0;
  const OptimizationResult r = optimize_design(
      FingerDesign{}, s, [&](const FingerDesign& d) { return bump(d, s.parameters, &calls); },
      [&](const Trial& t) { EXPECT_EQ(t.number, reported++); });
  int repeats = 0;
  for (const Trial& t : r.trials) repeats += t.repeat_of >= 0;
  EXPECT_GE(repeats, 1);  // Nelder-Mead re-asks for its start, which is not evaluated again
  EXPECT_EQ(static_cast<int>(r.trials.size()), calls + repeats);  // every design here is valid
  EXPECT_EQ(reported, calls + repeats);
  EXPECT_LE(calls, 5 + 2 * 80);
  for (const Trial& t : r.trials)
    for (double x : t.x) {
      EXPECT_GE(x, 0.0);
      EXPECT_LE(x, 1.0);
    }
  EXPECT_GE(r.best.Q, r.best_seed.Q);
  EXPECT_GT(r.best.Q, 0.999);
  EXPECT_NEAR(r.best.x[0], 0.3, 0.01);
  EXPECT_NEAR(r.best.x[1], 0.7, 0.01);
  // The design carries the optimum in SI units: cut_angle within its Table 1 range.
  const auto& angle = s.parameters[0];
  EXPECT_NEAR(r.best.design.cut_angle, angle.low + 0.3 * (angle.high - angle.low), 0.01 * (angle.high - angle.low));
}

TEST(Optimizer, SeedsWithoutSuccessAreNotStartsAndInvalidDesignsScoreZeroWithTheirReason) {
  OptimizerSettings s;
  s.parameters = parse_parameter_list("tcp_offset");  // Table 1 allows up to 0.2 m; the default finger is 0.1 long
  s.seed_designs = 6;
  s.max_evaluations = 10;
  int calls = 0;
  const OptimizationResult r = optimize_design(FingerDesign{}, s, [&](const FingerDesign&) {
    ++calls;
    Indices x;  // S = 0: never accepted
    x.V = x.zeta = 1;
    x.Q = 0.1;
    return x;
  });
  EXPECT_EQ(r.best_seed.phase, "base");  // no seed had S > 0: the run starts from the base design
  bool saw_invalid = false;
  for (const Trial& t : r.trials)
    if (!t.valid) {
      saw_invalid = true;
      EXPECT_EQ(t.Q, 0);
      EXPECT_NE(t.invalid_reason.find("tcp_offset"), std::string::npos) << t.invalid_reason;
    }
  EXPECT_TRUE(saw_invalid);
  EXPECT_LT(calls, static_cast<int>(r.trials.size()));
}

TEST(Optimizer, ParameterListsAreCheckedByName) {
  EXPECT_EQ(parse_parameter_list("cut_depth,cut_angle,cut_tilt").size(), 3u);
  EXPECT_THROW(parse_parameter_list("cut_depht"), InputError);
  EXPECT_THROW(parse_parameter_list("cut_depth,cut_depth"), InputError);
  EXPECT_THROW(parse_parameter_list(""), InputError);
}

}  // namespace
}  // namespace glab
