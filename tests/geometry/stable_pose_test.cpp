#include "geometry/stable_pose.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/mass_properties.hpp"
#include "geometry/objects.hpp"
#include "geometry/shapes.hpp"

namespace glab {
namespace {

TEST(StablePose, BoxRestsOnItsLargestFace) {
  const TriangleMesh box = make_box({0.04, 0.03, 0.06});
  const auto poses = resting_poses(box, Eigen::Vector3d::Zero());
  ASSERT_EQ(poses.size(), 6u);  // every face of a box supports its centre
  EXPECT_NEAR(poses.front().com_height, 0.015, 1e-12);
  EXPECT_NEAR(poses.back().com_height, 0.03, 1e-12);
  const TriangleMesh placed = transformed(box, Eigen::Affine3d(poses.front().X_WO.matrix()));
  EXPECT_NEAR(placed.bounding_box().min().z(), 0.0, 1e-12);
  EXPECT_NEAR(placed.bounding_box().sizes().z(), 0.03, 1e-12);
  EXPECT_NEAR((poses.front().X_WO * Eigen::Vector3d::Zero()).head<2>().norm(), 0.0, 1e-12);
}

TEST(StablePose, CylinderLiesOnItsSideAtTheApothem) {
  const int n = 48;
  const TriangleMesh cyl = resolve_object("cylinder").mesh;
  const auto poses = resting_poses(cyl, compute_mass_properties(cyl).centroid);
  ASSERT_FALSE(poses.empty());
  EXPECT_NEAR(poses.front().com_height, 0.02 * std::cos(std::numbers::pi / n), 1e-12);
  // Standing on an end is a resting pose too, higher.
  EXPECT_NEAR(poses.back().com_height, 0.03, 1e-12);
}

TEST(StablePose, ATiltedFacetOverhangingTheCentreIsNotAPose) {
  // A leaning bar: its short bottom and top faces do not hold its centre of mass (x = 1.1 over [0, 0.2]); only the
  // two long sides and the two ends do.
  const std::vector<Eigen::Vector2d> profile = {{0, 0}, {0.2, 0}, {2.2, 1}, {2, 1}};
  const TriangleMesh bar = make_extruded(profile, 0, 1);
  const auto poses = resting_poses(bar, compute_mass_properties(bar).centroid);
  EXPECT_EQ(poses.size(), 4u);
  for (const auto& p : poses) EXPECT_GT(p.margin, 0);
}

}  // namespace
}  // namespace glab
