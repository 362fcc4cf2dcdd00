// sim/detail/semi_explicit_euler.cpp: the direct step must produce SemiExplicitEulerIntegrator's states to the bit.
// Whole grasps are compared in grasp_simulator_test.cpp; here two fast-spinning free bodies make Simbody normalize
// their quaternions every few steps, so the step's skipping of the position projection is checked right at the
// threshold where Simbody starts projecting.
#include "sim/detail/semi_explicit_euler.hpp"

#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>

namespace glab {
namespace {

struct Spinners {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::State state;
  Spinners() {
    SimTK::Force::Gravity gravity(forces, matter, -SimTK::ZAxis, 9.81);
    // Unequal principal moments, off the body origin: the angular velocity wanders (gyroscopic torque).
    const SimTK::Body::Rigid body(SimTK::MassProperties(0.2, SimTK::Vec3(0.01, -0.004, 0.002),
                                                        SimTK::Inertia(4e-4, 6e-4, 9e-4)));
    SimTK::MobilizedBody::Free a(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
    SimTK::MobilizedBody::Free b(matter.Ground(), SimTK::Transform(SimTK::Vec3(1, 0, 0)), body, SimTK::Transform());
    state = system.realizeTopology();
    a.setUToFitAngularVelocity(state, SimTK::Vec3(3, 20, -7));   // rad/s
    b.setUToFitAngularVelocity(state, SimTK::Vec3(-6, 2, 9));
    b.setUToFitLinearVelocity(state, SimTK::Vec3(0.1, 0, 0.5));  // m/s
  }
};

TEST(SemiExplicitEulerStep, MatchesTheIntegratorThroughQuaternionNormalizations) {
  Spinners sys;
  constexpr double h = 5e-4;
  constexpr int kSteps = 400;
  SimTK::SemiExplicitEulerIntegrator reference(sys.system, h), stepped(sys.system, h);
  for (auto* integ : {&reference, &stepped}) {
    integ->setAllowInterpolation(false);
    integ->initialize(sys.state);
  }
  reference.stepTo(0);  // the first stepTo only reports the start
  SemiExplicitEulerStep step(sys.system, stepped);
  int normalizations = 0;
  double previous_error = 0;
  for (int k = 1; k <= kSteps; ++k) {
    reference.stepTo(k * h);
    step.step_to(k * h);
    const SimTK::State& r = reference.getState();
    const SimTK::State& s = stepped.getState();
    ASSERT_EQ(r.getTime(), s.getTime());
    for (int i = 0; i < r.getNQ(); ++i) ASSERT_EQ(r.getQ()[i], s.getQ()[i]) << "q " << i << " at step " << k;
    for (int i = 0; i < r.getNU(); ++i) ASSERT_EQ(r.getU()[i], s.getU()[i]) << "u " << i << " at step " << k;
    // The first body's quaternion norm error only grows between normalizations (each step adds h^2 |qdot|^2).
    const double error = std::abs(r.getQ()(0, 4).norm() - 1);
    if (error < previous_error) ++normalizations;
    previous_error = error;
  }
  // About h^2 |w|^2 / 8 = 1.4e-5 a step against the 1e-4 tolerance: dozens of normalizations, and most steps skip.
  EXPECT_GT(normalizations, 20);
  EXPECT_GT(step.projections_skipped(), kSteps / 2);
  EXPECT_LT(step.projections_skipped(), kSteps - normalizations);
}

}  // namespace
}  // namespace glab
