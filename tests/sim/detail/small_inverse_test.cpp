// sim/detail/small_inverse.cpp: the 6x6 inverse that stands in for Simbody's LAPACK calls. It must give LAPACK's
// bits (so every simulated state is unchanged), and Simbody's forward dynamics must actually reach it (or it saves
// nothing).
#include "sim/detail/small_inverse.hpp"

#include <gtest/gtest.h>

#include <Simbody.h>
#include <SimTKlapack.h>

#include <cstring>
#include <random>

namespace glab {
namespace {

using Mat66 = SimTK::Mat<6, 6, double, 6, 1>;

// Element by element: Simbody's diagonal constructors trip GCC 12's array-bounds warning.
template <class M>
M zeros() {
  M m;
  for (int i = 0; i < M::NRows; ++i)
    for (int j = 0; j < M::NCols; ++j) m(i, j) = 0;
  return m;
}

// LAPACK's own inverse, called as SimTK::lapackInverse does (getrf, then getri with the minimal workspace).
bool lapack_inverse(const Mat66& m, Mat66& inv) {
  inv = m;
  int n = 6, lda = 6, lwork = 6, ipiv[6], info = 0;
  double work[6];
  dgetrf_(n, n, &inv(0, 0), lda, ipiv, info);
  if (info != 0) return false;
  dgetri_(n, &inv(0, 0), lda, ipiv, work, lwork, info);
  return info == 0;
}

// A spatial inertia about a point away from the centre of mass, [I, m[c]x; -m[c]x, m 1], as Simbody's articulated
// inertias of free bodies are: symmetric, with exact zeros in the mass block.
Mat66 spatial_inertia(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1), pos(0.01, 2);
  const double mass = pos(rng);
  const SimTK::Vec3 c(0.05 * u(rng), 0.05 * u(rng), 0.05 * u(rng));
  const SimTK::Rotation R(SimTK::BodyRotationSequence, u(rng) * 3, SimTK::XAxis, u(rng) * 3, SimTK::YAxis,
                          u(rng) * 3, SimTK::ZAxis);
  SimTK::Mat33 principal = zeros<SimTK::Mat33>();
  for (int i = 0; i < 3; ++i) principal(i, i) = 1e-4 * pos(rng);
  const SimTK::Mat33 I_c = R * principal * ~R;
  const SimTK::Mat33 cx = SimTK::crossMat(c);
  const SimTK::Mat33 I_o = I_c - mass * cx * cx;  // parallel axis
  Mat66 m = zeros<Mat66>();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      m(i, j) = I_o(i, j);
      m(i, j + 3) = mass * cx(i, j);
      m(i + 3, j) = -mass * cx(i, j);
    }
  for (int i = 3; i < 6; ++i) m(i, i) = mass;
  return m;
}

TEST(SmallInverse, GivesLapacksBitsOnGeneralSpatialAndPivotingMatrices) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int compared = 0;
  for (int trial = 0; trial < 30000; ++trial) {
    Mat66 m;
    switch (trial % 4) {
      case 0:  // general
        for (int i = 0; i < 6; ++i)
          for (int j = 0; j < 6; ++j) m(i, j) = u(rng);
        break;
      case 1:  // what Simbody inverts
        m = spatial_inertia(rng);
        break;
      case 2:  // a scrambled spatial inertia: every pivot step swaps rows
        m = spatial_inertia(rng);
        for (int i = 0; i < 6; ++i) m(i, (i + 2) % 6) *= 1e3;
        break;
      default:  // wide range of magnitudes and exact zeros
        for (int i = 0; i < 6; ++i)
          for (int j = 0; j < 6; ++j) m(i, j) = (u(rng) > 0.3 ? std::ldexp(u(rng), static_cast<int>(20 * u(rng))) : 0.0);
        for (int i = 0; i < 6; ++i) m(i, (i * 5 + trial) % 6) += 1;
    }
    Mat66 expected;
    if (!lapack_inverse(m, expected)) continue;  // singular: covered below
    const Mat66 got = SimTK::lapackInverse(m);
    ASSERT_EQ(std::memcmp(&got(0, 0), &expected(0, 0), sizeof(double) * 36), 0) << "trial " << trial;
    ++compared;
  }
  EXPECT_GT(compared, 29000);
}

TEST(SmallInverse, ASingularMatrixThrowsAsSimbodysDoes) {
  Mat66 m = zeros<Mat66>();
  for (int i = 0; i < 6; ++i) m(i, i) = i == 4 ? 0 : 1;
  Mat66 ignored;
  ASSERT_FALSE(lapack_inverse(m, ignored));
  EXPECT_THROW(SimTK::lapackInverse(m), SimTK::Exception::ErrorCheck);
}

// A free body falling under gravity: Simbody's forward dynamics inverts its articulated inertia through the
// definition here (the count shows it), and the acceleration is g.
TEST(SmallInverse, SimbodysForwardDynamicsReachesIt) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Force::Gravity gravity(forces, matter, -SimTK::ZAxis, 9.81);
  const SimTK::Vec3 com(0.01, -0.02, 0.03);
  SimTK::Body::Rigid body(SimTK::MassProperties(0.3, com, SimTK::Inertia(1e-4, 2e-4, 3e-4).shiftFromMassCenter(com, 0.3)));
  SimTK::MobilizedBody::Free free(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
  SimTK::State state = system.realizeTopology();
  free.setQToFitTransform(state, SimTK::Transform(SimTK::Rotation(0.7, SimTK::XAxis), SimTK::Vec3(0.1, 0.2, 0.3)));
  const std::uint64_t before = small_inverse_calls();
  system.realize(state, SimTK::Stage::Acceleration);
  EXPECT_GE(small_inverse_calls(), before + 1);
  const SimTK::Vec3 a = free.getBodyOriginAcceleration(state);
  EXPECT_NEAR(a[0], 0, 1e-12);
  EXPECT_NEAR(a[1], 0, 1e-12);
  EXPECT_NEAR(a[2], -9.81, 1e-12);
}

}  // namespace
}  // namespace glab
