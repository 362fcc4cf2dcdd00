#include "geometry/collision.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/shapes.hpp"

namespace glab {
namespace {

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() << x, y, z;
  return X;
}

TEST(Collision, BoxesTouchExactlyWhenTheirExtentsOverlap) {
  const CollisionShape a = CollisionShape::box({1, 1, 1}), b = CollisionShape::box({1, 1, 1});
  EXPECT_TRUE(collide(a, at(0, 0, 0), b, at(0.99, 0, 0)));
  EXPECT_FALSE(collide(a, at(0, 0, 0), b, at(1.01, 0, 0)));
}

TEST(Collision, MeshAgainstBoxAndMesh) {
  const CollisionShape cyl = CollisionShape::from_mesh(make_revolved({{0.02, 0}, {0.02, 0.06}}, 48));
  const CollisionShape table = CollisionShape::box({0.5, 0.2, 0.02});
  EXPECT_FALSE(collide(cyl, at(0, 0, 0.001), table, at(0, 0, -0.01)));
  EXPECT_TRUE(collide(cyl, at(0, 0, -0.001), table, at(0, 0, -0.01)));
  const CollisionShape other = CollisionShape::from_mesh(make_box({0.01, 0.01, 0.01}));
  EXPECT_TRUE(collide(cyl, at(0, 0, 0), other, at(0.02, 0, 0.03)));   // straddles the wall
  EXPECT_FALSE(collide(cyl, at(0, 0, 0), other, at(0.04, 0, 0.03)));  // clear of it
}

TEST(Collision, DistanceIsTheGapBetweenSurfaces) {
  // Unit boxes 0.3 apart along x, then offset diagonally: the gap is the distance between the nearest corners.
  const CollisionShape a = CollisionShape::box({1, 1, 1}), b = CollisionShape::box({1, 1, 1});
  EXPECT_NEAR(distance(a, at(0, 0, 0), b, at(1.3, 0, 0)), 0.3, 1e-9);
  EXPECT_NEAR(distance(a, at(0, 0, 0), b, at(1.3, 1.4, 0)), std::hypot(0.3, 0.4), 1e-9);
  EXPECT_EQ(distance(a, at(0, 0, 0), b, at(0.5, 0, 0)), 0.0);
  // A cylinder of radius 0.02 standing 5 mm above a table top; a box mesh 7 mm beside the cylinder wall (the
  // 48-gon's flat sides are at 0.02 cos(pi/48) from the axis when facing a side, 0.02 at a vertex: x = 0.02 is one).
  const CollisionShape cyl = CollisionShape::from_mesh(make_revolved({{0.02, 0}, {0.02, 0.06}}, 48));
  const CollisionShape table = CollisionShape::box({0.5, 0.2, 0.02});
  EXPECT_NEAR(distance(cyl, at(0, 0, 0.005), table, at(0, 0, -0.01)), 0.005, 1e-9);
  const CollisionShape cube = CollisionShape::from_mesh(make_box({0.01, 0.01, 0.01}));
  EXPECT_NEAR(distance(cyl, at(0, 0, 0), cube, at(0.02 + 0.007 + 0.005, 0, 0.03)), 0.007, 1e-6);
}

}  // namespace
}  // namespace glab
