#include "geometry/mass_properties.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/shapes.hpp"

namespace glab {
namespace {

TEST(MassProperties, BoxFarFromOriginMatchesFormulas) {
  const double a = 0.04, b = 0.03, c = 0.06;
  Eigen::Affine3d X = Eigen::Affine3d::Identity();
  X.translation() << 100.0, -50.0, 20.0;  // far away: exercises the conditioning
  const MassProperties mp = compute_mass_properties(transformed(make_box({a, b, c}), X));
  EXPECT_NEAR(mp.volume, a * b * c, 1e-12 * a * b * c);
  EXPECT_NEAR((mp.centroid - X.translation()).norm(), 0.0, 1e-12);
  const double m = 2.0;
  const Eigen::Matrix3d I = mp.inertia_for_mass(m);
  EXPECT_NEAR(I(0, 0), m * (b * b + c * c) / 12, 1e-9 * I(0, 0));
  EXPECT_NEAR(I(1, 1), m * (a * a + c * c) / 12, 1e-9 * I(1, 1));
  EXPECT_NEAR(I(2, 2), m * (a * a + b * b) / 12, 1e-9 * I(2, 2));
  EXPECT_NEAR(I(0, 1), 0.0, 1e-12);
  EXPECT_NEAR(I(1, 2), 0.0, 1e-12);
}

TEST(MassProperties, RotatedBoxInertiaTransformsAsATensor) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Eigen::Affine3d X = Eigen::Affine3d::Identity();
  X.linear() = R;
  const MassProperties local = compute_mass_properties(make_box({1, 2, 3}));
  const MassProperties rotated = compute_mass_properties(transformed(make_box({1, 2, 3}), X));
  EXPECT_NEAR((rotated.inertia_per_density - R * local.inertia_per_density * R.transpose()).norm(), 0.0, 1e-12);
}

// A regular N-gon prism: A = N r^2 sin(2 pi / N) / 2, Izz = m r^2 (2 + cos(2 pi / N)) / 6, Ixx = m h^2 / 12 + Izz / 2.
TEST(MassProperties, PolygonalCylinderMatchesPrismFormulas) {
  const double r = 0.02, h = 0.06;
  const int n = 48;
  const MassProperties mp = compute_mass_properties(make_revolved({{r, 0.0}, {r, h}}, n));
  const double area = n * r * r * std::sin(2 * std::numbers::pi / n) / 2;
  EXPECT_NEAR(mp.volume, area * h, 1e-12 * area * h);
  EXPECT_NEAR(mp.centroid.z(), h / 2, 1e-12);
  const double m = 0.1;
  const Eigen::Matrix3d I = mp.inertia_for_mass(m);
  const double izz = m * r * r * (2 + std::cos(2 * std::numbers::pi / n)) / 6;
  EXPECT_NEAR(I(2, 2), izz, 1e-9 * izz);
  EXPECT_NEAR(I(0, 0), m * h * h / 12 + izz / 2, 1e-9 * izz);
  EXPECT_NEAR(I(1, 1), I(0, 0), 1e-9 * izz);
  // And it converges to the round cylinder: within 0.3 % at 48 segments.
  EXPECT_NEAR(mp.volume / (std::numbers::pi * r * r * h), 1.0, 3e-3);
}

TEST(MassProperties, InsideOutMeshHasNegativeVolume) {
  TriangleMesh box = make_box({1, 1, 1});
  box.flip_orientation();
  EXPECT_NEAR(compute_mass_properties(box).volume, -1.0, 1e-12);
}

}  // namespace
}  // namespace glab
