#include "geometry/ray_caster.hpp"

#include <gtest/gtest.h>

#include "geometry/shapes.hpp"

namespace glab {
namespace {

TEST(RayCaster, HitsTheNearFaceOfABoxExactly) {
  const TriangleMesh box = make_box({0.04, 0.03, 0.06});
  const RayCaster rays(box);
  const auto hit = rays.first_hit({-1.0, 0.001, 0.002}, {1, 0, 0});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 1.0 - 0.02, 1e-12);
  EXPECT_NEAR((hit->normal - Eigen::Vector3d(-1, 0, 0)).norm(), 0.0, 1e-12);
  // From inside, the first hit is where the ray leaves: the far face, normal along the ray.
  const auto exit = rays.first_hit({0.0, 0.0, 0.01}, {0, 1, 0});
  ASSERT_TRUE(exit);
  EXPECT_NEAR(exit->point.y(), 0.015, 1e-12);
  EXPECT_GT(exit->normal.y(), 0.999);
}

TEST(RayCaster, MissesAndRespectsTheRange) {
  const TriangleMesh box = make_box({1, 1, 1});
  const RayCaster rays(box);
  EXPECT_FALSE(rays.first_hit({-2, 2, 0}, {1, 0, 0}));
  EXPECT_FALSE(rays.first_hit({-2, 0, 0}, {1, 0, 0}, 0, 1.0));  // the box starts at distance 1.5
}

}  // namespace
}  // namespace glab
