#include "geometry/collision.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace glab
