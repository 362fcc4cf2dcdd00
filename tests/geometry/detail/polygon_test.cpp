#include "geometry/detail/polygon.hpp"

#include <gtest/gtest.h>

namespace glab::detail {
namespace {

double covered_area(const std::vector<Eigen::Vector2d>& poly, const std::vector<std::array<int, 3>>& tris) {
  double a = 0;
  for (const auto& t : tris) a += twice_signed_area({poly[t[0]], poly[t[1]], poly[t[2]]}) / 2;
  return a;
}

TEST(Polygon, TrianglesCoverSimplePolygonsExactly) {
  const std::vector<std::vector<Eigen::Vector2d>> polys = {
      {{0, 0}, {1, 0}, {1, 1}, {0, 1}},
      {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}},        // L
      {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {0, 1}},        // collinear corners
      {{0, 0}, {4, 0}, {4, 4}, {2, 1}, {0, 4}},                // deep notch
  };
  for (const auto& p : polys) {
    const auto tris = triangulate_polygon(p);
    ASSERT_TRUE(tris.has_value());
    EXPECT_EQ(tris->size(), p.size() - 2);
    EXPECT_NEAR(covered_area(p, *tris), twice_signed_area(p) / 2, 1e-12);
    for (const auto& t : *tris) EXPECT_GT(twice_signed_area({p[t[0]], p[t[1]], p[t[2]]}), 0);
  }
}

TEST(Polygon, RefusesWhatItCannotCover) {
  EXPECT_FALSE(triangulate_polygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}}).has_value());  // bow tie
  EXPECT_FALSE(triangulate_polygon({{0, 0}, {0, 1}, {1, 1}, {1, 0}}).has_value());  // clockwise
  EXPECT_FALSE(triangulate_polygon({{0, 0}, {1, 0}, {2, 0}}).has_value());          // no area
}

}  // namespace
}  // namespace glab::detail
