#include "geometry/signed_distance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/objects.hpp"
#include "geometry/shapes.hpp"

namespace glab {
namespace {

TEST(SignedDistance, PointTriangleDistanceByRegion) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_NEAR(point_triangle_distance({0.2, 0.2, 0.5}, a, b, c), 0.5, 1e-15);               // face
  EXPECT_NEAR(point_triangle_distance({-1, -1, 0}, a, b, c), std::sqrt(2.0), 1e-15);        // vertex a
  EXPECT_NEAR(point_triangle_distance({0.5, -2, 0}, a, b, c), 2.0, 1e-15);                  // edge ab
  EXPECT_NEAR(point_triangle_distance({1, 1, 0}, a, b, c), std::sqrt(0.5), 1e-15);          // edge bc
}

// Inside a box the distance is minus the distance to the nearest face, outside (near a face) plus it.
TEST(SignedDistance, BoxDistancesAndGradients) {
  const Eigen::Vector3d size(0.04, 0.03, 0.06);
  const SignedDistanceField f = SignedDistanceField::build(make_box(size), 0.5e-3, 4e-3);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Vector3d p(u(rng) * 0.023, u(rng) * 0.018, u(rng) * 0.033);
    const Eigen::Vector3d q = p.cwiseAbs() - size / 2;  // per-axis signed gap to the faces
    double exact;
    if ((q.array() <= 0).all()) exact = q.maxCoeff();
    else exact = q.cwiseMax(0.0).norm();
    if (std::abs(exact) > 3e-3) continue;  // within the band
    Eigen::Vector3d grad;
    const double d = f.distance(p, &grad);
    // Trilinear interpolation of a distance field is exact on planes, and off by at most ~cell/2 near edges.
    EXPECT_NEAR(d, exact, 0.3e-3) << p.transpose();
    if (exact < -0.6e-3 && (q.array() < -0.6e-3).count() == 2) {  // near one face only: gradient = its normal
      Eigen::Index axis;
      q.maxCoeff(&axis);
      EXPECT_NEAR(std::abs(grad[axis]), 1.0, 1e-3);
      EXPECT_NEAR(d, exact, 1e-6);
    }
  }
  EXPECT_EQ(f.distance({1, 1, 1}), f.band());  // outside the grid
}

TEST(SignedDistance, CylinderRadialDistance) {
  const TriangleMesh cyl = resolve_object("cylinder").mesh;
  const SignedDistanceField f = SignedDistanceField::build(cyl, 0.5e-3, 3e-3);
  const double apothem = 0.02 * std::cos(3.14159265358979 / 48);
  for (double r : {0.018, 0.019, 0.0195, 0.0205, 0.021}) {
    // Through the middle of a side facet, the polygon's distance is r - apothem.
    const double a = 3.14159265358979 / 48;
    const Eigen::Vector3d p(r * std::cos(a), r * std::sin(a), 0.03);
    Eigen::Vector3d g;
    EXPECT_NEAR(f.distance(p, &g), r - apothem, 2e-5) << r;
    if (r < apothem) {  // the gradient is given inside, where contact needs it: the facet's outward normal
      EXPECT_NEAR(g.normalized().dot(Eigen::Vector3d(std::cos(a), std::sin(a), 0)), 1.0, 1e-3);
    } else {
      EXPECT_EQ(g.norm(), 0.0);
    }
  }
}

}  // namespace
}  // namespace glab
