// The two-sample energy tests of grasp poses (sim/pose_comparison.hpp): each block's statistic against closed forms,
// the size under the null hypothesis (a test at 5 % must reject about 5 % of same-distribution pairs, or fewer) and
// the power against a family moved by half a kernel width, also under a spread of tens of widths along the finger.
#include "sim/pose_comparison.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "pose_family_mixtures.hpp"

namespace glab {
namespace {

using test::Family;
using test::kDegree;
using test::Mixture;

Eigen::Isometry3d at(const Eigen::Vector3d& p, double turn_z = 0) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = p;
  X.linear() = Eigen::AngleAxisd(turn_z, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

const PoseBlockTest& block(const PoseComparison& c, const std::string& name) {
  for (const PoseBlockTest& b : c.blocks)
    if (b.name == name) return b;
  ADD_FAILURE() << "no block " << name;
  static const PoseBlockTest none;
  return none;
}

TEST(PoseComparison, TwoPosesApartByOneKernelWidthGiveTOneInThatCoordinate) {
  // One grasp each: T = (1 * 1 / 2) * 2 |a - b| = |a - b| in kernel widths (2 mm); 0 in every other block.
  const PoseComparison c = compare_pose_samples({{}, {at({0, 0, 0})}}, {{}, {at({2e-3, 0, 0})}}, AlignmentSettings{});
  ASSERT_EQ(c.blocks.size(), 4u);  // after x, y, z, orientation
  EXPECT_NEAR(block(c, "after x").statistic, 1.0, 1e-12);
  EXPECT_NEAR(block(c, "after y").statistic, 0.0, 1e-12);
  EXPECT_NEAR(block(c, "after orientation").statistic, 0.0, 1e-12);
  EXPECT_EQ(c.p_value, 1.0);  // the only other labelling swaps them, and gives the same T
}

TEST(PoseComparison, ATurnCountsItsChordalAngleInKernelWidths) {
  // |R_a - R_b|_F = 2 sqrt(2) sin(theta / 2), over sqrt(2) times the 4 deg width.
  const AlignmentSettings kernel;
  const double theta = 3 * kDegree;
  const PoseComparison c = compare_pose_samples({{}, {at({0, 0, 0})}}, {{}, {at({0, 0, 0}, theta)}}, kernel);
  EXPECT_NEAR(block(c, "after orientation").statistic, 2 * std::sin(theta / 2) / kernel.angle_tolerance, 1e-12);
  EXPECT_NEAR(block(c, "after orientation").statistic, 0.75, 1e-3);  // about theta over the width
}

TEST(PoseComparison, ScalarBlocksMatchThePairwiseSum) {
  // The sorted O(N) sums against the definition: a = {0, 1}, b = {3} widths.
  // E = 2 (3 + 2) / 2 - (2 * 1) / 4 - 0 = 4.5, T = 2 / 3 * 4.5 = 3.
  const double w = 2e-3;
  const PoseComparison c =
      compare_pose_samples({{}, {at({0, 0, 0}), at({w, 0, 0})}}, {{}, {at({3 * w, 0, 0})}}, AlignmentSettings{});
  EXPECT_NEAR(block(c, "after x").statistic, 3.0, 1e-12);
}

TEST(PoseComparison, OneSampleAgainstItselfIsNoChangeAndSymmetric) {
  const Mixture m({Family{}}, 80, 3);
  const GraspPoses sample{m.before, m.after};
  const GraspPoses reversed{{m.before.rbegin(), m.before.rend()}, {m.after.rbegin(), m.after.rend()}};
  const PoseComparison same = compare_pose_samples(sample, reversed, AlignmentSettings{});
  ASSERT_EQ(same.blocks.size(), 12u);  // after, before and move
  for (const PoseBlockTest& b : same.blocks) EXPECT_NEAR(b.statistic, 0.0, 1e-9) << b.name;
  EXPECT_EQ(same.p_value, 1.0);
  const Mixture other({Family{}}, 60, 4);
  const PoseComparison ab = compare_pose_samples(sample, {other.before, other.after}, AlignmentSettings{});
  const PoseComparison ba = compare_pose_samples({other.before, other.after}, sample, AlignmentSettings{});
  for (std::size_t k = 0; k < ab.blocks.size(); ++k) {
    EXPECT_NEAR(ab.blocks[k].statistic, ba.blocks[k].statistic, 1e-9 * (1 + ab.blocks[k].statistic));
    EXPECT_GE(ab.blocks[k].statistic, -1e-12);
  }
  EXPECT_EQ(compare_pose_samples({}, sample, AlignmentSettings{}).p_value, 1.0);
}

TEST(PoseComparison, RejectsAboutItsLevelOfSameDistributionPairs) {
  // 200 pairs drawn from one two-family mixture. At 5 % the rejections are Binomial(200, 0.05) (mean 10, sd 3.1) or
  // fewer (a permutation test is exact, conservative with ties): more than 21 has probability under 0.1 %, in any
  // block or combined.
  Family f1, f2;
  f1.share = 0.6;
  f2.share = 0.4;
  f2.p_GO = Eigen::Vector3d(8e-3, 0, 0);
  PoseComparisonSettings s;
  s.permutations = 99;
  int rejected = 0;
  std::vector<int> by_block(12, 0);
  for (std::uint64_t draw = 0; draw < 200; ++draw) {
    const Mixture a({f1, f2}, 60, 1000 + 2 * draw), b({f1, f2}, 60, 1001 + 2 * draw);
    s.seed = draw;
    const PoseComparison c = compare_pose_samples({a.before, a.after}, {b.before, b.after}, AlignmentSettings{}, s);
    if (c.p_value <= 0.05) ++rejected;
    for (std::size_t k = 0; k < c.blocks.size(); ++k) by_block[k] += c.blocks[k].p_value <= 0.05;
  }
  EXPECT_LE(rejected, 21);
  for (int r : by_block) {
    EXPECT_LE(r, 21);
    EXPECT_GE(r, 2);  // a block that never rejects has no power either (probability of under 2: 0.05 %)
  }
}

TEST(PoseComparison, DetectsAFamilyMovedByHalfAKernelWidth) {
  // 1 mm is half the kernel's width: the families overlap, but 200 grasps each show the shift.
  Family moved;
  moved.p_GO = Eigen::Vector3d(0, 1e-3, 0);
  const Mixture a({Family{}}, 200, 7), b({moved}, 200, 8), c({Family{}}, 200, 9);
  const PoseComparison ab = compare_pose_samples({{}, a.after}, {{}, b.after}, AlignmentSettings{});
  EXPECT_LE(ab.p_value, 0.01);
  EXPECT_EQ(ab.smallest()->name, "after y");
  EXPECT_GT(compare_pose_samples({{}, a.after}, {{}, c.after}, AlignmentSettings{}).p_value, 0.01);
}

TEST(PoseComparison, DetectsAShiftAcrossTheFingerUnderATurnAndASpreadAlongIt) {
  // As on a real slice: grasps anywhere along 150 mm of the object and at any turn about z, and 1 mm deeper in z.
  // The blocks see the shift; one 12-D distance would be dominated by the spread of ~40 widths along y.
  std::vector<Eigen::Isometry3d> a, b;
  GraspRng rng(5, 0);
  for (int i = 0; i < 300; ++i) {
    const double y = rng.uniform(-75e-3, 75e-3), turn = rng.uniform(-M_PI, M_PI);
    a.push_back(at({rng.normal() * 0.5e-3, y, rng.normal() * 0.5e-3}, turn));
    const double y2 = rng.uniform(-75e-3, 75e-3), turn2 = rng.uniform(-M_PI, M_PI);
    b.push_back(at({rng.normal() * 0.5e-3, y2, 1e-3 + rng.normal() * 0.5e-3}, turn2));
  }
  const PoseComparison c = compare_pose_samples({{}, a}, {{}, b}, AlignmentSettings{});
  EXPECT_LE(c.p_value, 0.01);
  EXPECT_EQ(c.smallest()->name, "after z");
  EXPECT_GT(block(c, "after y").p_value, 0.01);
}

TEST(PoseComparison, DetectsAChangedMoveWhereNeitherPoseDistributionChanges) {
  // Before: uniform in x over +-10 mm in both. The grasp leaves one sample where it was and mirrors the other's x:
  // the before and after distributions are the same in both samples, the moves are not.
  std::vector<Eigen::Isometry3d> before_a, before_b, after_a, after_b;
  GraspRng rng(6, 0);
  for (int i = 0; i < 200; ++i) {
    const double xa = rng.uniform(-10e-3, 10e-3), xb = rng.uniform(-10e-3, 10e-3);
    before_a.push_back(at({xa, 0, 0}));
    after_a.push_back(at({xa, 0, 0}));
    before_b.push_back(at({xb, 0, 0}));
    after_b.push_back(at({-xb, 0, 0}));
  }
  const PoseComparison c = compare_pose_samples({before_a, after_a}, {before_b, after_b}, AlignmentSettings{});
  EXPECT_LE(c.p_value, 0.01);
  EXPECT_EQ(c.smallest()->name, "move x");
  EXPECT_GT(block(c, "after x").p_value, 0.01);
  EXPECT_GT(block(c, "before x").p_value, 0.01);
}

TEST(PoseComparison, ThinsLargeSamplesToEveryKthGrasp) {
  const Mixture a({Family{}}, 200, 11);
  PoseComparisonSettings s;
  s.max_poses = 50;
  s.permutations = 9;
  const PoseComparison c = compare_pose_samples({a.before, a.after}, {a.before, a.after}, AlignmentSettings{}, s);
  EXPECT_EQ(c.poses_a, 50u);
  EXPECT_EQ(c.poses_b, 50u);
}

}  // namespace
}  // namespace glab
