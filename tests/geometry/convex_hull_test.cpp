#include "geometry/convex_hull.hpp"

#include <gtest/gtest.h>

#include <random>

#include "geometry/errors.hpp"

namespace glab {
namespace {

TEST(ConvexHull, CubeWithInteriorPointsHasSixSquareFacets) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 8; ++i) pts.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.1, 0.9);
  for (int i = 0; i < 50; ++i) pts.emplace_back(u(rng), u(rng), u(rng));
  const ConvexHull hull = convex_hull(pts);
  EXPECT_EQ(hull.facets.size(), 6u);
  EXPECT_NEAR(hull.volume, 1.0, 1e-12);
  for (const auto& f : hull.facets) {
    EXPECT_EQ(f.vertices.size(), 4u);
    for (const auto& p : pts) EXPECT_LE(f.normal.dot(p) + f.offset, 1e-12);  // everything on the inside
  }
}

TEST(ConvexHull, FlatInputIsRejected) {
  EXPECT_THROW(convex_hull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}), InputError);
}

}  // namespace
}  // namespace glab
