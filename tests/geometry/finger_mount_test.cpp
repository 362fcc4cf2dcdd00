// The mount merged with the finger (geometry/finger_mount.hpp), checked as a slicer would: one closed, manifold,
// outward solid without self-intersections, of the hand-computed volume, each hole a through hole of its diameter
// by ray casts; and the rules a mount must keep.
#include "geometry/finger_mount.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../test_support.hpp"
#include "geometry/errors.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/mesh_boolean.hpp"
#include "geometry/ray_caster.hpp"
#include "geometry/scene.hpp"

namespace glab {
namespace {

// A 6 mm plate, 44 x 35 mm, under the standard finger (20 mm deep, 25 mm wide), with two M4 clearance holes beside
// it, counterbored for the heads, and a 2 mm locating step between them.
FingerMount plate() {
  FingerMount m;
  m.thickness = 0.006;
  m.footprint = Eigen::Vector2d(0.044, 0.035);
  m.hole_diameter = 0.0045;
  m.holes = {{-0.016, 0}, {0.016, 0}};
  m.counterbore_diameter = 0.008;
  m.counterbore_depth = 0.003;
  m.step_height = 0.002;
  m.step_footprint = Eigen::Vector2d(0.01, 0.02);
  return m;
}

double prism_area(double inscribed_diameter) {
  const int n = kHoleSegments;
  const double R = inscribed_diameter / 2 / std::cos(std::numbers::pi / n);
  return 0.5 * n * R * R * std::sin(2 * std::numbers::pi / n);
}

TEST(FingerMount, MountedFingerIsOneClosedOutwardSolidOfTheExpectedVolume) {
  const FingerDesign d;
  const FingerMount m = plate();
  const TriangleMesh solid = make_mounted_finger(d, m);
  EXPECT_TRUE(count_edges(solid).closed_manifold());
  EXPECT_FALSE(self_intersects(solid));
  const double finger = signed_volume(make_finger_mesh(d));
  const double expected = finger + 0.006 * 0.044 * 0.035 + 0.002 * 0.01 * 0.02 -
                          2 * (prism_area(0.0045) * 0.006 + (prism_area(0.008) - prism_area(0.0045)) * 0.003);
  EXPECT_NEAR(signed_volume(solid), expected, 1e-12);  // positive: outward
  EXPECT_NEAR(mount_volume(d, m), expected - finger, 1e-12);
  // It spans the plate, the step behind it, and the finger in front.
  EXPECT_NEAR(solid.bounding_box().min().x(), -0.008, 1e-12);
  EXPECT_NEAR(solid.bounding_box().max().x(), d.length, 1e-12);
}

// Rays along x through each hole: at its centre and at 99 % of its radius in 16 directions they pass the whole part;
// at 105 % (outside the circumscribing polygon) they hit the plate. The counterbore likewise, from the finger's side
// down to its depth.
TEST(FingerMount, EachHoleIsAThroughHoleOfItsDiameter) {
  const FingerDesign d;
  const FingerMount m = plate();
  const TriangleMesh solid = make_mounted_finger(d, m);
  const RayCaster rays(solid);
  const Eigen::Vector2d c = m.centre_for(d);
  for (const Eigen::Vector2d& h : m.holes) {
    const Eigen::Vector2d p = c + h;
    auto pass = [&](double radius, double angle, double x0, double x1) {
      const Eigen::Vector3d o(x0, p.x() + radius * std::cos(angle), p.y() + radius * std::sin(angle));
      return !rays.first_hit(o, Eigen::Vector3d::UnitX(), 0, x1 - x0).has_value();
    };
    EXPECT_TRUE(pass(0, 0, -0.02, 0.2));
    for (int k = 0; k < 16; ++k) {
      const double a = 2 * std::numbers::pi * k / 16 + 0.1;
      EXPECT_TRUE(pass(0.99 * 0.00225, a, -0.02, 0.2)) << k;
      EXPECT_FALSE(pass(1.05 * 0.00225, a, -0.02, 0.2)) << k;
      EXPECT_TRUE(pass(0.99 * 0.004, a, -0.006 + 0.003 + 1e-4, 0.2)) << k;  // the counterbore, from its floor
      EXPECT_FALSE(pass(0.99 * 0.004, a, -0.02, 0.2)) << k;                 // ends on its floor
    }
  }
}

// The database keeps a cell's mount as JSON for its design sheet: every field comes back to the bit, and the default
// centre (NaN: under the finger's base) stays the default.
TEST(FingerMount, ItsJsonGivesBackTheSameMount) {
  FingerMount m = plate();
  const FingerMount back = mount_from_json(nlohmann::json::parse(mount_to_json(m).dump()));
  EXPECT_EQ(back.thickness, m.thickness);
  EXPECT_EQ(back.footprint, m.footprint);
  EXPECT_TRUE(back.centre.hasNaN());
  EXPECT_EQ(back.hole_diameter, m.hole_diameter);
  EXPECT_EQ(back.holes, m.holes);
  EXPECT_EQ(back.counterbore_diameter, m.counterbore_diameter);
  EXPECT_EQ(back.counterbore_depth, m.counterbore_depth);
  EXPECT_EQ(back.step_height, m.step_height);
  EXPECT_EQ(back.step_footprint, m.step_footprint);
  m.centre = Eigen::Vector2d(0.001, 0.0125);
  EXPECT_EQ(mount_from_json(mount_to_json(m)).centre, m.centre);
  nlohmann::json damaged = mount_to_json(m);
  damaged.erase("holes");
  EXPECT_THROW(mount_from_json(damaged), nlohmann::json::exception);
}

TEST(FingerMount, MountsThatCannotBePrintedOrBoltedAreRefusedNamingTheRule) {
  const FingerDesign d;
  FingerMount m = plate();
  m.holes = {{0.0, 0.0}};  // under the finger's base: no bolt gets there
  EXPECT_NE(test::error_of([&] { validate(m, d); }).find("hole 1 at (0 mm, 0 mm)"), std::string::npos);
  EXPECT_NE(test::error_of([&] { validate(m, d); }).find("clear of the finger's base"), std::string::npos);
  m = plate();
  m.holes = {{0.021, 0}};  // through the plate's edge
  EXPECT_NE(test::error_of([&] { validate(m, d); }).find("inside the footprint with 1 mm of wall"), std::string::npos);
  m = plate();
  m.counterbore_diameter = 0.004;
  EXPECT_NE(test::error_of([&] { validate(m, d); }).find("wider than the hole"), std::string::npos);
  m = plate();
  m.footprint = Eigen::Vector2d(0.015, 0.035);  // narrower than the finger
  EXPECT_NE(test::error_of([&] { validate(m, d); }).find("it covers the finger's base, 20 mm x 25 mm"), std::string::npos);
  EXPECT_THROW(make_mounted_finger(d, m), InputError);
  m = plate();
  m.counterbore_diameter = 0;
  m.holes = {{-0.0165, 0}, {-0.016, 0}};  // 4.5 mm bores 0.5 mm apart run into each other
  const std::string err = test::error_of([&] { validate(m, d); });
  EXPECT_NE(err.find("mount holes 1 and 2 = 0.5 mm apart"), std::string::npos) << err;
  EXPECT_NE(err.find("at least 5.5 mm apart"), std::string::npos) << err;
  m.holes = {{-0.0165, 0}, {-0.0165, 0.0055}};  // 5.5 mm: a 1 mm wall
  EXPECT_NO_THROW(validate(m, d));
}

// Through the gripper, a mount's error names the gripper file it is written in.
TEST(FingerMount, AMountsErrorNamesItsGripperFile) {
  Gripper g;
  g.body.source = "grippers/pg.yaml";
  g.body.mount = plate();
  g.body.mount.holes = {{0.0, 0.0}};
  const std::string err = test::error_of([&] { validate(g); });
  EXPECT_EQ(err.rfind("grippers/pg.yaml: mount hole 1", 0), 0u) << err;
}

}  // namespace
}  // namespace glab
