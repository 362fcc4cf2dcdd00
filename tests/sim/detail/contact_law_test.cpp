// The per-point contact law (sim/detail/contact_law.hpp) against forces computed by hand from its equations.
#include "sim/detail/contact_law.hpp"

#include <gtest/gtest.h>

#include <random>

namespace glab {
namespace {

// k = 1e9 N/m^3, d0 = 2 mm, c = 1 s/m, mu = 0.5, k_t = 2e8 N/m^3, c_t = 1.5e5 N s/m^3 (the defaults), on 1 mm^2 at
// 0.1 mm deep: f_n = k w d (1 + d/d0) = 1e9 * 1e-6 * 1e-4 * 1.05 = 0.105 N.
constexpr double kW = 1e-6, kDepth = 1e-4, kRestingNormal = 0.105;
const SimTK::Vec3 kP(0.01, 0.02, 0.0), kN(0, 0, 1);

TEST(ContactLaw, NormalPressureAtRestAndItsStiffness) {
  const ContactMaterial m;
  const PointContact c = point_contact(m, kW, kDepth, kP, kN, SimTK::Vec3(0), kP);
  EXPECT_NEAR(c.normal_force, kRestingNormal, 1e-15);
  EXPECT_NEAR(c.normal_stiffness, 1e9 * kW * (1 + 2 * kDepth / 2e-3), 1e-9);  // 1100 N/m
  EXPECT_NEAR(c.force[2], kRestingNormal, 1e-15);
  EXPECT_EQ(c.force[0], 0.0);
  EXPECT_EQ(c.force[1], 0.0);
  EXPECT_EQ(c.anchor, kP);  // a fresh point anchors where it is
}

TEST(ContactLaw, NormalDampingGrowsApproachingAndNeverPulls) {
  const ContactMaterial m;
  // Approaching at 0.1 m/s: (1 - c v_n) = 1.1.
  EXPECT_NEAR(point_contact(m, kW, kDepth, kP, kN, SimTK::Vec3(0, 0, -0.1), kP).normal_force, 0.1155, 1e-15);
  // Separating at 0.5 m/s: 0.5 of the resting force; at 2 m/s the factor would be negative: no pull, zero.
  EXPECT_NEAR(point_contact(m, kW, kDepth, kP, kN, SimTK::Vec3(0, 0, 0.5), kP).normal_force, 0.0525, 1e-15);
  const PointContact fast = point_contact(m, kW, kDepth, kP, kN, SimTK::Vec3(0, 0, 2), kP);
  EXPECT_EQ(fast.normal_force, 0.0);
  EXPECT_EQ(fast.force.norm(), 0.0);
}

TEST(ContactLaw, BristleAtStickIsASpringOnTheTangentialStretch) {
  const ContactMaterial m;
  // Anchor 1 um behind in x and 5 um off along the normal: only the tangential part stretches the bristle.
  const SimTK::Vec3 anchor = kP - SimTK::Vec3(1e-6, 0, 5e-6);
  const PointContact c = point_contact(m, kW, kDepth, kP, kN, SimTK::Vec3(0), anchor);
  // -k_t w s = -2e-4 N, under the cap of 0.0525 N (the stretch is a difference of coordinates near 0.01 m: its
  // rounding, 2e-18 m, is 4e-16 N here).
  EXPECT_NEAR(c.force[0], -2e8 * kW * 1e-6, 1e-15);
  EXPECT_NEAR(c.force[1], 0.0, 1e-15);
  EXPECT_NEAR(c.force[2], kRestingNormal, 1e-15);
  EXPECT_EQ(c.anchor, anchor);  // sticking: the anchor stays
}

TEST(ContactLaw, BristleDampingOpposesTheTangentialSpeed) {
  const ContactMaterial m;
  // A fresh point sliding at 10 mm/s in y: f_t = -c_t w v_t = -1.5e-3 N, under the cap.
  const PointContact c = point_contact(m, kW, kDepth, kP, kN, SimTK::Vec3(0, 0.01, 0), kP);
  EXPECT_NEAR(c.force[1], -1.5e5 * kW * 0.01, 1e-15);
  EXPECT_NEAR(c.force[0], 0.0, 1e-18);
}

TEST(ContactLaw, AtSlipTheForceIsOnTheCoulombCapAndTheAnchorFollows) {
  const ContactMaterial m;
  // Stretched 1 mm: the spring would give 0.2 N, past mu f_n = 0.0525 N.
  const SimTK::Vec3 anchor = kP - SimTK::Vec3(1e-3, 0, 0);
  const PointContact c = point_contact(m, kW, kDepth, kP, kN, SimTK::Vec3(0), anchor);
  const double cap = 0.5 * kRestingNormal;
  EXPECT_NEAR(c.force[0], -cap, 1e-15);
  EXPECT_NEAR(c.force[2], kRestingNormal, 1e-15);
  // The anchor slides to where the spring alone carries the cap: |s| = mu f_n / (k_t w) = 0.2625 mm behind p.
  EXPECT_NEAR(c.anchor[0], kP[0] - cap / (2e8 * kW), 1e-15);
  EXPECT_NEAR(c.anchor[1], kP[1], 1e-15);
}

TEST(ContactLaw, FrictionNeverExceedsMuTimesTheNormalForce) {
  ContactMaterial m;
  m.friction = 0.3;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 1000; ++i) {
    const SimTK::Vec3 v(u(rng), u(rng), 0.2 * u(rng)), anchor = kP + 1e-3 * SimTK::Vec3(u(rng), u(rng), u(rng));
    const PointContact c = point_contact(m, kW, kDepth * (1 + u(rng)), kP, kN, v, anchor);
    const double tangential = std::hypot(c.force[0], c.force[1]);
    EXPECT_LE(tangential, m.friction * c.normal_force * (1 + 1e-12)) << i;
    EXPECT_GE(c.normal_force, 0.0);
  }
}

}  // namespace
}  // namespace glab
