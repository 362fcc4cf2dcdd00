// Design optimisation on objectives with a known optimum (no simulation), so that what is tested is the optimiser:
// every method climbs, stays in bounds and within its budget, records every evaluation, seeds as the paper does,
// halves its seeds by their intervals and refines coarse to fine.
#include "runner/optimizer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "../test_support.hpp"
#include "geometry/errors.hpp"

namespace glab {
namespace {

// The design's first two optimised parameters, normalised to their bounds.
std::pair<double, double> normalised(const FingerDesign& d, const std::vector<OptimizedParameter>& p) {
  return {(d.*(p[0].info->field) - p[0].low) / (p[0].high - p[0].low),
          (d.*(p[1].info->field) - p[1].low) / (p[1].high - p[1].low)};
}

// Settings over cut_angle and cut_tilt.
OptimizerSettings two_parameters(int seed_designs, int starts, int max_evaluations) {
  OptimizerSettings s;
  s.parameters = parse_parameter_list("cut_angle,cut_tilt", "test");
  s.seed_designs = seed_designs;
  s.starts = starts;
  s.max_evaluations = max_evaluations;
  return s;
}

// Q = A = a bump peaked at normalised (0.3, 0.7) over cut_angle and cut_tilt; S, V, zeta 1 (accepted).
Indices bump(const FingerDesign& d, const std::vector<OptimizedParameter>& p, int* calls) {
  ++*calls;
  const auto [u, v] = normalised(d, p);
  Indices x;
  x.S.value = 1;
  x.V = x.zeta = 1;
  x.A.value = std::exp(-((u - 0.3) * (u - 0.3) + (v - 0.7) * (v - 0.7)) / 0.1);
  x.Q = x.A.value;
  return x;
}

TEST(Optimizer, ClimbsToTheOptimumWithinBoundsAndRecordsEveryEvaluation) {
  OptimizerSettings s = two_parameters(5, 2, 80);
  s.xtol = 1e-4;
  int calls = 0, reported = 0;
  const OptimizationResult r = optimize_design(
      FingerDesign{}, s, [&](const FingerDesign& d, std::size_t) { return score_of(bump(d, s.parameters, &calls), {}); },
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
  s.parameters = parse_parameter_list("tcp_offset", "test");  // Table 1 allows up to 0.2 m; the default finger is 0.1 long
  s.seed_designs = 6;
  s.max_evaluations = 10;
  int calls = 0;
  const OptimizationResult r = optimize_design(FingerDesign{}, s, [&](const FingerDesign&, std::size_t) {
    ++calls;
    Indices x;  // S = 0: never accepted
    x.V = x.zeta = 1;
    x.Q = 0.1;
    return score_of(x, {});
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

TEST(Optimizer, EveryMethodClimbsWithinTheBoxAndItsBudgetAndRepeatsItself) {
  for (OptimizerMethod m : {OptimizerMethod::nelder_mead, OptimizerMethod::bobyqa, OptimizerMethod::sbplx,
                            OptimizerMethod::cobyla, OptimizerMethod::praxis, OptimizerMethod::crs2_lm,
                            OptimizerMethod::isres}) {
    SCOPED_TRACE(method_name(m));
    OptimizerSettings s = two_parameters(4, 2, 150);
    s.method = m;
    s.xtol = 1e-4;
    int calls = 0;
    auto f = [&](const FingerDesign& d, std::size_t) { return score_of(bump(d, s.parameters, &calls), {}); };
    std::map<std::string, int> per_phase;
    const OptimizationResult r = optimize_design(FingerDesign{}, s, f, [&](const Trial& t) { ++per_phase[t.phase]; });
    EXPECT_LE(per_phase["start 1"], 150);
    EXPECT_LE(per_phase["start 2"], 150);
    EXPECT_GT(per_phase["start 1"], 0);
    for (const Trial& t : r.trials)
      for (double x : t.x) {
        EXPECT_GE(x, 0.0);
        EXPECT_LE(x, 1.0);
      }
    const bool global = m == OptimizerMethod::crs2_lm || m == OptimizerMethod::isres;
    EXPECT_GT(r.best.Q, global ? 0.95 : 0.999);  // the peak, r^2 < 0.005 or < 1e-4 from (0.3, 0.7)
    EXPECT_GE(r.best.Q, r.best_seed.Q);
    // The same settings give the same trials: the methods' draws come from the settings' seed.
    const int first_calls = calls;
    const OptimizationResult again = optimize_design(FingerDesign{}, s, f);
    ASSERT_EQ(again.trials.size(), r.trials.size());
    for (std::size_t i = 0; i < r.trials.size(); ++i) EXPECT_EQ(again.trials[i].x, r.trials[i].x);
    EXPECT_EQ(calls, 2 * first_calls);
  }
}

const Weights kA{0, 0, 0, 0, 1, 0, 0};  // Q = A

// Q = A with an interval of half-width `width(x)` / sqrt(grasps) about a known value: what successive halving sees.
struct Noisy {
  std::function<double(double, double)> value, width;
  std::map<std::pair<std::vector<double>, std::size_t>, int> calls;
  Indices operator()(const FingerDesign& d, std::size_t grasps, const std::vector<OptimizedParameter>& p) {
    const auto [u, v] = normalised(d, p);
    ++calls[{{u, v}, grasps}];
    Indices x;
    x.S.value = x.V = x.zeta = 1;
    const double q = value(u, v), w = width(u, v) / std::sqrt(static_cast<double>(grasps));
    x.A = {q, std::max(0.0, q - w), std::min(1.0, q + w)};
    x.Q = q;
    return x;
  }
};

TEST(Optimizer, SuccessiveHalvingKeepsTheHighestUpperBoundsAndStartsFromTheFullCount) {
  OptimizerSettings s = two_parameters(16, 2, 5);
  s.grasps = 80;
  s.seed_grasps = 10;
  Noisy noisy{[](double u, double v) { return 0.2 + 0.6 * u * v; }, [](double u, double) { return 2 * u * u; }, {}};
  const OptimizationResult r = optimize_design(
      FingerDesign{}, s, [&](const FingerDesign& d, std::size_t n) { return score_of(noisy(d, n, s.parameters), kA); });
  // Rounds of 16, 8, 4 and 2 designs at 10, 20, 40 and 80 grasps: 640 seed grasps instead of 16 x 80 = 1280.
  std::map<std::size_t, int> per_round;
  std::map<std::size_t, std::vector<const Trial*>> rounds;
  for (const Trial& t : r.trials)
    if (t.phase == "seed") {
      ++per_round[t.grasps];
      rounds[t.grasps].push_back(&t);
    }
  EXPECT_EQ(per_round, (std::map<std::size_t, int>{{10, 16}, {20, 8}, {40, 4}, {80, 2}}));
  // A design went on only if its upper bound was among the round's best half: never one dropped above a kept one.
  for (auto it = rounds.begin(); std::next(it) != rounds.end(); ++it) {
    std::set<std::vector<double>> kept;
    for (const Trial* t : std::next(it)->second) kept.insert(t->x);
    double lowest_kept = 1e9, highest_dropped = -1;
    for (const Trial* t : it->second) {
      if (kept.count(t->x)) lowest_kept = std::min(lowest_kept, t->Q_high);
      else highest_dropped = std::max(highest_dropped, t->Q_high);
    }
    EXPECT_GE(lowest_kept, highest_dropped);
  }
  // The interval, not the point value, decides: some kept design had a lower Q than some dropped one.
  bool wide_kept = false;
  const auto& first = rounds.begin()->second;
  std::set<std::vector<double>> second;
  for (const Trial* t : std::next(rounds.begin())->second) second.insert(t->x);
  for (const Trial* a : first)
    for (const Trial* b : first)
      if (second.count(a->x) && !second.count(b->x) && a->Q < b->Q) wide_kept = true;
  EXPECT_TRUE(wide_kept);
  EXPECT_EQ(r.best_seed.grasps, 80u);
  EXPECT_EQ(r.best.grasps, 80u);
  for (const auto& [key, n] : noisy.calls) EXPECT_EQ(n, 1) << "a design simulated twice at " << key.second;
}

// Where no design's upper bound can yet be told from another's (all 0: an index not yet above 0 at this count),
// halving drops none of them: a tie is no evidence.
TEST(Optimizer, SuccessiveHalvingDropsNoDesignOnATie) {
  OptimizerSettings s = two_parameters(10, 1, 1);
  s.grasps = 40;
  s.seed_grasps = 10;
  // Q = A is 0, its interval [0, 0], below 40 grasps; at 40 it is the known value.
  Noisy noisy{[](double u, double v) { return 0.2 + 0.6 * u * v; }, [](double, double) { return 0.0; }, {}};
  const OptimizationResult r = optimize_design(FingerDesign{}, s, [&](const FingerDesign& d, std::size_t n) {
    Indices x = noisy(d, n, s.parameters);
    if (n < 40) {
      x.A = {0, 0, 0};
      x.Q = 0;
    }
    return score_of(x, kA);
  });
  std::map<std::size_t, int> per_round;
  for (const Trial& t : r.trials)
    if (t.phase == "seed") ++per_round[t.grasps];
  EXPECT_EQ(per_round, (std::map<std::size_t, int>{{10, 10}, {20, 10}, {40, 10}}));
}

TEST(Optimizer, HalvingRoundsDoubleUpToTheFullCountAndStagesShareTheBudget) {
  using V = std::vector<std::size_t>;
  EXPECT_EQ(halving_rounds(200, 12), (V{13, 25, 50, 100, 200}));
  EXPECT_EQ(halving_rounds(80, 10), (V{10, 20, 40, 80}));
  EXPECT_EQ(halving_rounds(100, 0), (V{100}));
  EXPECT_EQ(halving_rounds(5, 100), (V{5}));
  EXPECT_EQ(halving_rounds(3, 1), (V{2, 3}));  // never a round of fewer grasps than 2^k allows
  using P = std::vector<std::pair<std::size_t, int>>;
  // Budgets in proportion to 4 : 2 : 1 (floored; the last stage takes the rest): every stage about 1,100 grasps.
  EXPECT_EQ(stage_plan(200, 3, 40), (P{{50, 22}, {100, 11}, {200, 7}}));
  EXPECT_EQ(stage_plan(200, 1, 40), (P{{200, 40}}));
  EXPECT_EQ(stage_plan(80, 2, 4), (P{{40, 2}, {80, 2}}));
  EXPECT_EQ(stage_plan(200, 3, 3), (P{{50, 1}, {100, 0}, {200, 2}}));  // a stage of no budget is skipped
  // 10 seeds at 50, 100, 200 grasps keeping 5 then 3 (at least `starts`), then 3 starts of 22 + 11 + 7 evaluations
  // at 50, 100 and 200: counted by hand.
  OptimizerSettings s;
  s.seed_designs = 10;
  s.starts = 3;
  s.grasps = 200;
  s.seed_grasps = 50;
  s.stages = 3;
  s.max_evaluations = 40;
  const OptimizationPlan plan = optimization_plan(s);
  EXPECT_EQ(plan.evaluations, 10u + 5 + 3 + 3 * 40);
  EXPECT_EQ(plan.grasps, 10u * 50 + 5 * 100 + 3 * 200 + 3 * (22 * 50 + 11 * 100 + 7 * 200));
}

TEST(Optimizer, StagesDoubleTheGraspsToTheFullCountWithinTheBudget) {
  OptimizerSettings s = two_parameters(3, 1, 31);
  s.stages = 3;
  s.grasps = 80;
  Noisy noisy{[](double u, double v) { return std::exp(-((u - 0.3) * (u - 0.3) + (v - 0.7) * (v - 0.7)) / 0.1); },
              [](double, double) { return 0.1; }, {}};
  const OptimizationResult r = optimize_design(
      FingerDesign{}, s, [&](const FingerDesign& d, std::size_t n) { return score_of(noisy(d, n, s.parameters), kA); });
  std::vector<std::size_t> grasps;
  std::map<std::size_t, int> per_stage;
  for (const Trial& t : r.trials)
    if (t.phase == "start 1") {
      grasps.push_back(t.grasps);
      ++per_stage[t.grasps];
    }
  EXPECT_TRUE(std::is_sorted(grasps.begin(), grasps.end()));
  EXPECT_LE(per_stage[20], 17);  // stage_plan(80, 3, 31): 17, 8, 6
  EXPECT_LE(per_stage[40], 8);
  EXPECT_LE(per_stage[80], 6);
  EXPECT_GT(per_stage[80], 0);
  EXPECT_EQ(r.best.grasps, 80u);
  EXPECT_GT(r.best.Q, 0.99);
  for (const auto& [key, n] : noisy.calls) EXPECT_EQ(n, 1) << "a design simulated twice at " << key.second;
}

TEST(Optimizer, MethodsAreNamedAndBobyqaNeedsTwoParameters) {
  EXPECT_EQ(parse_method("sbplx", "--method"), OptimizerMethod::sbplx);
  EXPECT_STREQ(method_name(parse_method("crs2-lm", "--method")), "crs2-lm");
  const std::string message = test::error_of([] { parse_method("simplex", "--method"); });
  EXPECT_NE(message.find("--method: unknown method 'simplex'; rule: one of nelder-mead, bobyqa, sbplx, cobyla, "
                         "praxis, crs2-lm, isres"),
            std::string::npos)
      << message;
  OptimizerSettings s;
  s.parameters = parse_parameter_list("cut_depth", "test");
  s.method = OptimizerMethod::bobyqa;
  EXPECT_THROW(optimize_design(FingerDesign{}, s, [](const FingerDesign&, std::size_t) { return DesignScore{}; }),
               InputError);
}

// A design the gripper cannot carry (here: a stroke above its 0.03 m travel) is never evaluated: it scores Q 0 with
// the check's reason. And when every evaluated Q is 0, the best is a valid design, never an invalid one.
TEST(Optimizer, TheGrippersCheckMakesDesignsInvalidAndTheBestIsAlwaysValid) {
  OptimizerSettings s;
  s.parameters = parse_parameter_list("stroke", "test");  // Table 1: 0 to 0.05 m
  s.seed_designs = 6;
  s.max_evaluations = 8;
  s.check = [](const FingerDesign& d) {
    if (d.stroke > 0.03) throw InputError("stroke " + std::to_string(d.stroke) + " exceeds max_stroke 0.03");
  };
  int calls = 0;
  const OptimizationResult r = optimize_design(FingerDesign{}, s, [&](const FingerDesign& d, std::size_t) {
    ++calls;
    EXPECT_LE(d.stroke, 0.03);  // the check ran first
    Indices x;  // every Q 0: a tie everywhere
    x.V = x.zeta = 1;
    return score_of(x, {});
  });
  int invalid = 0;
  for (const Trial& t : r.trials)
    if (!t.valid) {
      ++invalid;
      EXPECT_EQ(t.Q, 0);
      EXPECT_NE(t.invalid_reason.find("exceeds max_stroke 0.03"), std::string::npos) << t.invalid_reason;
    }
  EXPECT_GT(invalid, 0);
  EXPECT_GT(calls, 0);
  EXPECT_TRUE(r.best.valid) << r.best.invalid_reason;
  EXPECT_LE(r.best.design.stroke, 0.03);
}

// --bounds may reach where designs turn invalid (Q 0) but not past what the parameter can physically be.
TEST(Optimizer, BoundsOutsideWhatAParameterCanBeAreRefused) {
  std::vector<OptimizedParameter> p = parse_parameter_list("length,cut_angle", "test");
  const std::string err = test::error_of([&] { set_bounds(p, "length", -1, 0.1, "--bounds length=-1:0.1"); });
  EXPECT_NE(err.find("--bounds length=-1:0.1: length = -1"), std::string::npos) << err;
  EXPECT_NE(err.find("1 mm <= length <= 1 m"), std::string::npos) << err;
  EXPECT_NO_THROW(set_bounds(p, "length", 0, 0.2, "--bounds"));  // the paper's Table 1 range
  EXPECT_THROW(set_bounds(p, "cut_angle", 0, 200, "--bounds"), InputError);
  EXPECT_NO_THROW(set_bounds(p, "cut_angle", 0, 179, "--bounds"));
}

TEST(Optimizer, ParameterListsAreCheckedByName) {
  EXPECT_EQ(parse_parameter_list("cut_depth,cut_angle,cut_tilt", "list").size(), 3u);
  // Each error opens with where the list came from, names the value and the rule.
  const auto error = [](const std::string& names) {
    return test::error_of([&] { parse_parameter_list(names, "exp.yaml:4: key 'params'"); });
  };
  EXPECT_EQ(error("cut_depht").rfind("exp.yaml:4: key 'params': unknown parameter 'cut_depht'; rule: one of ", 0), 0u)
      << error("cut_depht");
  EXPECT_NE(error("cut_depht").find("cut_depth"), std::string::npos);
  EXPECT_EQ(error("cut_depth,cut_depth"), "exp.yaml:4: key 'params': 'cut_depth' is listed twice; rule: each parameter once");
  EXPECT_EQ(error("").rfind("exp.yaml:4: key 'params': no parameter; rule: at least one", 0), 0u) << error("");
}

}  // namespace
}  // namespace glab
