#include "geometry/feasibility.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../test_support.hpp"
#include "geometry/errors.hpp"

namespace glab {
namespace {

using test::kDeg;

TEST(Feasibility, RectangularSectionHasBhCubedOver12) {
  const FingerDesign d;
  const Section s = section_at(make_finger_mesh(d), 0.0437);
  EXPECT_NEAR(s.area, d.width * d.depth, 1e-15);
  EXPECT_NEAR(s.centroid_z, d.width / 2, 1e-15);
  EXPECT_NEAR(s.second_moment, d.depth * std::pow(d.width, 3) / 12, 1e-18);
  EXPECT_NEAR(s.extreme_fibre, d.width / 2, 1e-15);
}

TEST(Feasibility, PlainBoxFingerMatchesTheCantileverFormula) {
  FingerDesign d;
  d.force = 30;
  const StressProfile p = stress_profile(make_finger_mesh(d), d.length, d.force);
  const double expected = 6 * d.force * d.length / (d.depth * d.width * d.width);  // 6 F L / (b h^2), at the base
  EXPECT_NEAR(p.max_stress / expected, 1.0, 1e-6);
  EXPECT_LT(p.x_at_max, 1e-6);
}

TEST(Feasibility, CutoutApexCarriesTheHighestStress) {
  FingerDesign d;
  d.cut_depth = 0.02;
  d.cut_angle = 90 * kDeg;
  const Feasibility f = evaluate_feasibility(d, make_finger_mesh(d));
  // At the apex the section is depth x (width - cut_depth), the arm tcp_offset.
  const double expected = 6 * d.force * d.tcp_offset / (d.depth * std::pow(d.width - d.cut_depth, 2));
  EXPECT_NEAR(f.max_stress / expected, 1.0, 1e-6);
  EXPECT_NEAR(f.x_at_max, d.length - d.tcp_offset, 1e-6);
}

TEST(Feasibility, TiltedCutoutSectionAreaIsTheIntegralOfThickness) {
  FingerDesign d;
  d.cut_depth = 0.012;
  d.cut_angle = 70 * kDeg;
  d.cut_tilt = 35 * kDeg;
  const double x = d.length - d.tcp_offset + 0.0031;
  const Section s = section_at(make_finger_mesh(d, {1e-3}), x);
  double area = 0;
  const int n = 20000;
  for (int j = 0; j < n; ++j) {
    const double y = d.depth * ((j + 0.5) / n - 0.5);
    area += (finger_back(d, x) - finger_face(d, x, y)) * d.depth / n;
  }
  EXPECT_NEAR(s.area / area, 1.0, 1e-6);
}

TEST(Feasibility, ChamferedSectionHeightFollowsThePlane) {
  FingerDesign d;
  d.chamfer_depth = 0.8;
  d.chamfer_angle = 40 * kDeg;
  const double x = d.length - 0.005;
  const Section s = section_at(make_finger_mesh(d), x);
  const double h = (1 - d.chamfer_depth) * d.width + 0.005 / std::tan(d.chamfer_angle);
  EXPECT_NEAR(s.area, h * d.depth, 1e-15);
  EXPECT_NEAR(s.second_moment, d.depth * h * h * h / 12, 1e-18);
}

TEST(Feasibility, IndicesFollowEquations11And14) {
  const FingerDesign d;  // 50 cm^3, 1.2 MPa
  FeasibilityLimits limits;
  limits.max_volume = 80e-6;
  limits.stress_limit = 10e6;
  const Feasibility f = evaluate_feasibility(d, make_finger_mesh(d), limits);
  EXPECT_NEAR(f.V, 1 - 50.0 / 80.0, 1e-12);
  EXPECT_NEAR(f.zeta, 1 - 1.2e6 / 10e6, 1e-6);
  // The defaults: the paper's 100 cm^3, and printed plastic's 25 MPa, which the 1.2 MPa finger meets.
  const Feasibility defaults = evaluate_feasibility(d, make_finger_mesh(d));
  EXPECT_NEAR(defaults.V, 0.5, 1e-12);
  EXPECT_NEAR(defaults.zeta, 1 - 1.2e6 / 25e6, 1e-6);
  // The paper's stated 100 kPa, which it exceeds.
  FeasibilityLimits paper;
  paper.stress_limit = 100e3;
  EXPECT_EQ(evaluate_feasibility(d, make_finger_mesh(d), paper).zeta, 0.0);
  EXPECT_EQ(volume_index(120e-6, 100e-6), 0.0);
}

TEST(Feasibility, NonPositiveLimitsAreRejected) {
  const FingerDesign d;
  FeasibilityLimits bad;
  bad.stress_limit = 0;
  EXPECT_THROW(evaluate_feasibility(d, make_finger_mesh(d), bad), InputError);
}

}  // namespace
}  // namespace glab
