#include "sim/grasp_filter.hpp"

#include <gtest/gtest.h>

#include <random>

namespace glab {
namespace {

std::vector<Eigen::Isometry3d> random_poses(std::size_t n, unsigned seed, double extent) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Eigen::Isometry3d> poses(n);
  for (auto& X : poses) {
    X = Eigen::Isometry3d::Identity();
    X.translation() << u(rng) * extent, u(rng) * extent * 0.2, u(rng) * extent * 0.2;
    X.linear() = Eigen::Quaterniond(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5).normalized()
                     .toRotationMatrix();
  }
  return poses;
}

TEST(GraspFilter, DistanceIsTheWeightedInfinityNorm) {
  FilterSettings s;
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity(), b = a;
  b.translation() << 0.0005, -0.002, 0;
  EXPECT_NEAR(grasp_distance(a, b, s), 2.0, 1e-12);  // 2 mm over d = 1 mm
  // Same axis: only the angle term differs.
  a = Eigen::Isometry3d(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  b = Eigen::Isometry3d(Eigen::AngleAxisd(0.5 + 0.1309, Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(grasp_distance(a, b, s), 0.1309 / s.angle, 1e-9);
  // Different axes: the axis components count too (z vs x: a difference of 1 in two components).
  b = Eigen::Isometry3d(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(grasp_distance(a, b, s), 1.0 / s.angle, 1e-9);
}

// Independent expectation: the plain O(n^2) greedy filter.
TEST(GraspFilter, EqualsTheBruteForceGreedyAndHasItsProperties) {
  const FilterSettings s;
  const auto poses = random_poses(3000, 5, 0.01);
  std::vector<double> quality(poses.size());
  std::mt19937 rng(9);
  for (auto& q : quality) q = std::uniform_real_distribution<double>(0, 1)(rng);
  const auto kept = filter_grasps(poses, quality, s);

  std::vector<std::size_t> order(poses.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return quality[a] > quality[b]; });
  std::vector<char> gone(poses.size(), 0);
  std::vector<std::size_t> expected;
  for (auto i : order) {
    if (gone[i]) continue;
    expected.push_back(i);
    for (std::size_t j = 0; j < poses.size(); ++j)
      if (!gone[j] && j != i && grasp_distance(poses[i], poses[j], s) < 1) gone[j] = 1;
    gone[i] = 1;
  }
  EXPECT_EQ(kept, expected);
  EXPECT_LT(kept.size(), poses.size());  // the set is dense enough that the filter removes some

  std::vector<char> is_kept(poses.size(), 0);
  for (auto i : kept) is_kept[i] = 1;
  for (std::size_t a = 0; a < kept.size(); ++a)
    for (std::size_t b = a + 1; b < kept.size(); ++b) ASSERT_GE(grasp_distance(poses[kept[a]], poses[kept[b]], s), 1);
  for (std::size_t j = 0; j < poses.size(); ++j) {
    if (is_kept[j]) continue;
    bool covered = false;
    for (auto i : kept) covered |= grasp_distance(poses[i], poses[j], s) < 1;
    ASSERT_TRUE(covered) << j;
  }
}

}  // namespace
}  // namespace glab
