// The indices on hand-built grasp records whose answers follow from the definitions (sim/quality_indices.hpp).
#include "sim/quality_indices.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/errors.hpp"
#include "sim/random.hpp"

namespace glab {
namespace {

GraspRecord record(Outcome o, double epsilon = 0) {
  GraspRecord r;
  r.outcome = o;
  r.wrench.epsilon = epsilon;
  return r;
}

Eigen::Isometry3d pose(const Eigen::Vector3d& p, const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

Eigen::Matrix3d turn(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

TEST(QualityIndices, WilsonIntervalMatchesItsClosedForm) {
  // 0 of 10: [0, z^2 / (n + z^2)]; 5 of 10: symmetric about 1/2.
  const double z2 = 1.959963984540054 * 1.959963984540054;
  const Interval none = wilson_interval(0, 10);
  EXPECT_EQ(none.value, 0);
  EXPECT_NEAR(none.low, 0, 1e-15);
  EXPECT_NEAR(none.high, z2 / (10 + z2), 1e-12);
  const Interval half = wilson_interval(5, 10);
  EXPECT_NEAR(half.low + half.high, 1.0, 1e-12);
  EXPECT_NEAR(half.high - half.low, 2 * 1.959963984540054 * std::sqrt(0.025 + z2 / 400) / (1 + z2 / 10), 1e-12);
  EXPECT_EQ(half.n, 10u);
  const Interval empty = wilson_interval(0, 0);
  EXPECT_EQ(empty.n, 0u);
  EXPECT_EQ(empty.high, 0);
}

TEST(QualityIndices, ObjectiveIsTheWeightedGeometricMeanAndZeroWhenAnyWeightedIndexIsZero) {
  const double q[7] = {0.9, 0.5, 0.2, 0.4, 0.7, 0.8, 0.6};
  const double ones[7] = {1, 1, 1, 1, 1, 1, 1};
  double product = 1;
  for (double v : q) product *= v;
  EXPECT_NEAR(objective(q, ones), std::pow(product, 1.0 / 7), 1e-14);
  // Weights act as exponents: (0.2^2 * 0.4)^(1/3).
  const double two_on_c[7] = {0, 0, 2, 1, 0, 0, 0};
  EXPECT_NEAR(objective(q, two_on_c), std::cbrt(0.2 * 0.2 * 0.4), 1e-14);
  // An index at 0 makes Q 0 only when it is weighted.
  double q0[7] = {0.9, 0.5, 0.2, 0.4, 0.0, 0.8, 0.6};
  EXPECT_EQ(objective(q0, ones), 0.0);
  const double no_a[7] = {1, 1, 1, 1, 0, 1, 1};
  EXPECT_GT(objective(q0, no_a), 0.0);
  // Equal indices give that value whatever the weights.
  const double same[7] = {0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3};
  const double odd[7] = {0.1, 3, 0, 1, 0.01, 2, 5};
  EXPECT_NEAR(objective(same, odd), 0.3, 1e-14);
}

TEST(QualityIndices, ObjectiveIntervalIsQAtTheIndicesIntervalEnds) {
  Indices x;
  x.S = {0.8, 0.7, 0.9};
  x.W = {0.05, 0.04, 0.06};
  x.A = {0.25, 0.2, 0.3};
  x.C = {0.5, 0.0, 1.0};  // unweighted below: its interval must not matter
  x.V = 0.5;
  x.zeta = 0.9;
  const Weights w{0, 0, 0, 1, 1, 0.01, 0.01};  // eq. 16
  x.Q = objective(x, w);
  const Interval q = objective_interval(x, w);
  EXPECT_EQ(q.value, x.Q);
  const double e = 1 / 2.02;
  EXPECT_NEAR(q.low, std::pow(0.04 * 0.2 * std::pow(0.5, 0.01) * std::pow(0.9, 0.01), e), 1e-14);
  EXPECT_NEAR(q.high, std::pow(0.06 * 0.3 * std::pow(0.5, 0.01) * std::pow(0.9, 0.01), e), 1e-14);
  EXPECT_LT(q.low, q.value);
  EXPECT_GT(q.high, q.value);
  // A weighted index whose interval reaches 0 takes Q's lower end to 0, not below.
  x.A.low = 0;
  EXPECT_EQ(objective_interval(x, w).low, 0.0);
}

TEST(QualityIndices, RatiosCountTheirSetsAsThePaperDefinesThem) {
  IndexInputs in;
  for (int i = 0; i < 6; ++i) in.grasps.push_back(record(Outcome::success, 0.11));
  in.grasps.push_back(record(Outcome::interference));
  in.grasps.push_back(record(Outcome::interference));
  in.grasps.push_back(record(Outcome::dropped));
  in.grasps.push_back(record(Outcome::unstable));  // discarded
  for (int i = 0; i < 6; ++i) in.perturbed.push_back(record(i < 3 ? Outcome::success : Outcome::slipped));
  in.filtered_samples = 20;
  in.V = 0.5;
  in.zeta = 0.25;
  const Indices x = compute_indices(in, Weights{});
  EXPECT_DOUBLE_EQ(x.S.value, 6.0 / 9);  // successes / (simulated - unstable), eq. 5
  EXPECT_EQ(x.S.n, 9u);
  EXPECT_DOUBLE_EQ(x.R.value, 0.5);       // eq. 6
  EXPECT_DOUBLE_EQ(x.C.value, 8.0 / 20);  // (successes + interferences) / filtered samples, eq. 7
  EXPECT_EQ(x.outcomes.unstable, 1u);
  EXPECT_EQ(x.outcomes.interference, 2u);
  EXPECT_LE(x.S.low, x.S.value);
  EXPECT_GE(x.S.high, x.S.value);
  EXPECT_EQ(x.V, 0.5);
  EXPECT_EQ(x.zeta, 0.25);
  EXPECT_NEAR(x.Q, objective(x, Weights{}), 0);
}

TEST(QualityIndices, WrenchIndexIsTheMeanEpsilonOverMuCappedAtOne) {
  IndexInputs in;
  in.friction = 0.11;
  in.grasps = {record(Outcome::success, 0.055), record(Outcome::success, 0.11), record(Outcome::success, 0.22),
               record(Outcome::dropped, 0.11)};  // only successes count
  const Indices x = compute_indices(in, Weights{});
  EXPECT_NEAR(x.W.value, (0.5 + 1 + 1) / 3, 1e-12);
  EXPECT_EQ(x.W.n, 3u);
  EXPECT_LE(x.W.low, x.W.value);
  EXPECT_GE(x.W.high, x.W.value);
  EXPECT_GE(x.W.low, 0.5 - 1e-12);  // a bootstrap mean lies between the smallest and largest value
  EXPECT_LE(x.W.high, 1.0 + 1e-12);
}

// A V groove cradles a cylinder: whatever its pose before, after the grasp its axis lies along the groove (turned
// about its own axis and slid along it at random). Flat fingers on a sphere leave it where it was: tilted 11-29 deg,
// well beyond the alignment kernel's 4 deg, so that the two are told apart.
struct Cradle {
  std::vector<Eigen::Isometry3d> before, after;
  explicit Cradle(int n, double aligned_share = 1.0) {
    GraspRng rng(7, 0);
    const Eigen::Vector3d groove = Eigen::Vector3d::UnitY();  // the groove's direction in the gripper frame
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d offset(rng.uniform(-2e-3, 2e-3), rng.uniform(-5e-3, 5e-3), rng.uniform(-5e-3, 5e-3));
      const Eigen::Matrix3d tilt = turn(Eigen::Vector3d(rng.uniform(-1, 1), 0, rng.uniform(-1, 1)), rng.uniform(0.2, 0.5));
      // The object's own axis is its z; it lies along the groove when aligned.
      const Eigen::Matrix3d lying = turn(Eigen::Vector3d::UnitX(), -M_PI / 2);  // object z -> gripper y
      const Eigen::Matrix3d spin = turn(Eigen::Vector3d::UnitZ(), rng.uniform(0, 2 * M_PI));
      const Eigen::Isometry3d b = pose(offset, tilt * lying * spin);
      before.push_back(b);
      if (i < aligned_share * n) {
        const Eigen::Isometry3d a = pose(Eigen::Vector3d(0, rng.uniform(-5e-3, 5e-3), -4e-3),
                                         turn(groove, rng.uniform(0, 2 * M_PI)) * lying * spin);
        after.push_back(a);
      } else {
        after.push_back(b);  // not moved
      }
    }
  }
  IndexInputs inputs() const {
    IndexInputs in;
    for (std::size_t i = 0; i < before.size(); ++i) {
      GraspRecord r = record(Outcome::success);
      r.X_GO_before = before[i];
      r.X_GO_after = after[i];
      in.grasps.push_back(r);
    }
    return in;
  }
};

TEST(QualityIndices, AlignmentIsNearOneWhenEveryGraspEndsInOnePoseFamily) {
  const Cradle cradle(60);
  const Indices x = compute_indices(cradle.inputs(), Weights{});
  ASSERT_FALSE(x.pose_models.empty());
  EXPECT_EQ(x.pose_models.front().members.size(), 60u);
  EXPECT_TRUE(x.pose_models.front().free_turn);
  EXPECT_NEAR(std::abs(x.pose_models.front().axis_G.dot(Eigen::Vector3d::UnitY())), 1.0, 1e-9);
  EXPECT_GT(x.A.value, 0.95);
  EXPECT_LE(x.A.value, 1.0);
  EXPECT_EQ(x.A.n, 60u);
  EXPECT_LE(x.A.low, x.A.value + 1e-12);
  EXPECT_GE(x.A.high, x.A.value - 1e-12);
}

TEST(QualityIndices, AlignmentIsZeroWhenTheGripperLeavesTheObjectWhereItWas) {
  const Cradle untouched(60, 0.0);
  const Indices x = compute_indices(untouched.inputs(), Weights{});
  EXPECT_EQ(x.A.value, 0.0);
  // No family removed any scatter in any resample: no error to studentise by, and the percentiles are all 0.
  EXPECT_EQ(x.A.low, 0.0);
  EXPECT_EQ(x.A.high, 0.0);
}

// A's resamples are refitted on any thread, each into its own slot: the interval is the same to the bit.
TEST(QualityIndices, AlignmentIntervalDoesNotDependOnTheThreadCount) {
  IndexInputs in = Cradle(80, 0.5).inputs();
  const Indices one = compute_indices(in, Weights{});
  in.threads = 3;
  const Indices three = compute_indices(in, Weights{});
  EXPECT_EQ(one.A.value, three.A.value);
  EXPECT_EQ(one.A.low, three.A.low);
  EXPECT_EQ(one.A.high, three.A.high);
  EXPECT_LT(one.A.low, one.A.value);
  EXPECT_GT(one.A.high, one.A.value);
}

TEST(QualityIndices, AlignmentCountsOnlyTheShareOfGraspsThatAligned) {
  const Cradle half(80, 0.5);
  const Indices x = compute_indices(half.inputs(), Weights{});
  EXPECT_NEAR(x.A.value, 0.5, 0.05);
  // Failures other than interference are not alignment data.
  IndexInputs in = half.inputs();
  for (int i = 0; i < 40; ++i) in.grasps[static_cast<std::size_t>(i)].outcome = Outcome::dropped;
  EXPECT_EQ(compute_indices(in, Weights{}).A.n, 40u);
}

TEST(QualityIndices, AlignmentToADesiredPoseCountsOnlyThatPose) {
  Cradle cradle(40);
  IndexInputs in = cradle.inputs();
  in.alignment.desired_X_GO = pose(Eigen::Vector3d(0, 0, -4e-3), turn(Eigen::Vector3d::UnitX(), -M_PI / 2));
  in.alignment.desired_axis_G = Eigen::Vector3d::UnitY();
  EXPECT_GT(compute_indices(in, Weights{}).A.value, 0.95);
  in.alignment.desired_X_GO = pose(Eigen::Vector3d(0, 0, 10e-3), turn(Eigen::Vector3d::UnitX(), -M_PI / 2));
  // The grasps all end 14 mm from it: their memberships are exp(-98)-small, not 0.
  EXPECT_LT(compute_indices(in, Weights{}).A.value, 1e-9);
}

TEST(QualityIndices, WeightsParseAndBadOnesSayWhy) {
  const Weights w = parse_weights("S=0,R=0,A=1,C=0,W=1,zeta=0.01,V=0.01");
  EXPECT_EQ(w.S, 0);
  EXPECT_EQ(w.A, 1);
  EXPECT_EQ(w.zeta, 0.01);
  auto message = [](const std::string& text) {
    try {
      parse_weights(text);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("S=1,Z=2").find("unknown index 'Z'"), std::string::npos);
  EXPECT_NE(message("S=-1").find("negative"), std::string::npos);
  EXPECT_NE(message("S=abc").find("not a number"), std::string::npos);
  EXPECT_NE(message("S=0,R=0,C=0,W=0,A=0,V=0,zeta=0").find("every weight is 0"), std::string::npos);
}

}  // namespace
}  // namespace glab
