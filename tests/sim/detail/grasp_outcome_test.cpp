// The outcome rules after the hold (sim/detail/grasp_outcome.hpp): each rule, and their order.
#include "sim/detail/grasp_outcome.hpp"

#include <gtest/gtest.h>

namespace glab {
namespace {

GraspRecord held(const SimulationSettings& s) {
  GraspRecord r;
  r.touching_right = r.touching_left = true;
  r.lift_gain = s.lift_height;
  return r;
}

TEST(GraspOutcome, EachRuleAndItsThreshold) {
  const SimulationSettings s;
  const double limit = 0.05;
  EXPECT_EQ(classify_hold(held(s), s, limit, true).outcome, Outcome::success);
  EXPECT_EQ(classify_hold(held(s), s, limit, true).reason, "the object rests in the hand");
  EXPECT_EQ(classify_hold(held(s), s, limit, false).reason, "the hold time ran out");
  GraspRecord r = held(s);
  r.touching_left = false;
  EXPECT_EQ(classify_hold(r, s, limit, true).outcome, Outcome::dropped);
  r = held(s);
  r.lift_gain = 0.49 * s.lift_height;  // under half the lift: it stayed behind
  EXPECT_EQ(classify_hold(r, s, limit, true).outcome, Outcome::dropped);
  r.lift_gain = 0.51 * s.lift_height;
  EXPECT_EQ(classify_hold(r, s, limit, true).outcome, Outcome::success);
  r = held(s);
  r.slip = s.slip_limit * 1.01;
  EXPECT_EQ(classify_hold(r, s, limit, true).outcome, Outcome::slipped);
  r.slip = s.slip_limit;  // at the limit is not beyond it
  EXPECT_EQ(classify_hold(r, s, limit, true).outcome, Outcome::success);
  r = held(s);
  r.interference = limit * 1.01;
  EXPECT_EQ(classify_hold(r, s, limit, true).outcome, Outcome::interference);
}

TEST(GraspOutcome, DroppedComesBeforeSlippedBeforeInterference) {
  const SimulationSettings s;
  GraspRecord r = held(s);
  r.slip = 1;
  r.interference = 1;
  EXPECT_EQ(classify_hold(r, s, 0.05, true).outcome, Outcome::slipped);
  r.touching_right = false;
  EXPECT_EQ(classify_hold(r, s, 0.05, true).outcome, Outcome::dropped);
}

}  // namespace
}  // namespace glab
