// The per-point contact law (sim/detail/contact_law.hpp) against forces computed by hand from its equations.
#include "sim/detail/contact_law.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>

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

// The linearization the implicit step uses (PointContact's k_nn, k_tt, c_nn, c_tt, along) against central differences
// of the law itself: df = -K dx - C dv for a displacement dx of this body at p (its depth changes by -n.dx, the
// anchor stays) and a change dv of the relative velocity, at stick, at slip and while separating. At slip the law's
// derivative also holds the cap's growth with the normal force, mu (df_n) a, which the linearization leaves out (it
// would make K unsymmetric): the difference must be exactly that.
SimTK::Mat33 coefficients_matrix(double nn, double tt, const SimTK::Vec3& n, const SimTK::Vec3& along) {
  SimTK::Mat33 out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      out(i, j) = nn * n[i] * n[j] + tt * ((i == j ? 1.0 : 0.0) - n[i] * n[j] - along[i] * along[j]);
  return out;
}

TEST(ContactLaw, ItsLinearizationIsItsDerivative) {
  const ContactMaterial m;
  struct Case {
    const char* name;
    SimTK::Vec3 v, anchor;
  };
  const Case cases[] = {
      {"stick", SimTK::Vec3(0.002, -0.001, -0.01), kP - SimTK::Vec3(2e-6, 1e-6, 0)},
      {"slip", SimTK::Vec3(0.03, 0.01, -0.02), kP - SimTK::Vec3(1e-3, 4e-4, 0)},
      {"separating", SimTK::Vec3(0.001, 0, 0.3), kP - SimTK::Vec3(1e-7, 0, 0)},
  };
  for (const Case& c : cases) {
    const PointContact at = point_contact(m, kW, kDepth, kP, kN, c.v, c.anchor, true);
    const SimTK::Mat33 K = coefficients_matrix(at.k_nn, at.k_tt, kN, at.along);
    const SimTK::Mat33 C = coefficients_matrix(at.c_nn, at.c_tt, kN, at.along);
    for (int axis = 0; axis < 3; ++axis) {
      SimTK::Vec3 e(0);
      e[axis] = 1;
      const double dx = 1e-9, dv = 1e-6;
      const auto force_at = [&](double sx, double sv) {
        const SimTK::Vec3 shift = sx * e;
        return point_contact(m, kW, kDepth - SimTK::dot(kN, shift), kP + shift, kN, c.v + sv * e, c.anchor).force;
      };
      const SimTK::Vec3 dfdx = (force_at(dx, 0) - force_at(-dx, 0)) / (2 * dx);
      const SimTK::Vec3 dfdv = (force_at(0, dv) - force_at(0, -dv)) / (2 * dv);
      // -mu (k_nn n_axis) a: the cap mu f_n, along a, as f_n grows with the depth (and likewise with v_n).
      const SimTK::Vec3 cap_x = -m.friction * at.k_nn * kN[axis] * at.along;
      const SimTK::Vec3 cap_v = -m.friction * at.c_nn * kN[axis] * at.along;
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(dfdx[i] - cap_x[i], -K(i, axis), 1e-6 * at.normal_stiffness)
            << c.name << " K(" << i << ", " << axis << ")";
        EXPECT_NEAR(dfdv[i] - cap_v[i], -C(i, axis), 1e-6 * (1 + C(axis, axis)))
            << c.name << " C(" << i << ", " << axis << ")";
      }
    }
    if (std::string(c.name) == "slip") EXPECT_NEAR(at.along.norm(), 1.0, 1e-12);
    else EXPECT_EQ(at.along, SimTK::Vec3(0));
  }
}

}  // namespace
}  // namespace glab
