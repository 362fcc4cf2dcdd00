#include "geometry/shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/mass_properties.hpp"

namespace glab {
namespace {

TEST(Shapes, ExtrudedLShapeHasItsArea) {
  // An L: 3 x 1 plus 1 x 2 on top of its left end = area 5.
  const std::vector<Eigen::Vector2d> l = {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};
  const TriangleMesh m = make_extruded(l, -1, 1);
  EXPECT_TRUE(count_edges(m).closed_manifold());
  EXPECT_NEAR(signed_volume(m), 10.0, 1e-12);
}

TEST(Shapes, RevolvedFrustumMatchesPolygonalFrustumVolume) {
  // Frustum with regular N-gon sections: V = (N sin(2pi/N) / 2) * h (R1^2 + R1 R2 + R2^2) / 3.
  const int n = 40;
  const TriangleMesh m = make_revolved({{2.0, 0.0}, {1.0, 3.0}}, n);
  const double k = n * std::sin(2 * std::numbers::pi / n) / 2;
  EXPECT_TRUE(count_edges(m).closed_manifold());
  EXPECT_NEAR(signed_volume(m), k * 3.0 * (4 + 2 + 1) / 3, 1e-12);
}

}  // namespace
}  // namespace glab
