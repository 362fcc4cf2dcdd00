// The linearly implicit step (sim/detail/implicit_forces.hpp) on the reference scene's multibody system: its mass
// block is Simbody's mass matrix, and on a linear law (a finger on its position servo, clear of contact) it is
// backward Euler exactly, stable at a step where the explicit step diverges.
#include "sim/detail/implicit_forces.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "sim/detail/grasp_system.hpp"
#include "sim/reference_scene.hpp"

namespace glab {
namespace {

// The reference scene's system with the gripper held still `height` above the table, its fingers open.
struct StillGripper {
  ReferenceSetup ref = reference_setup();
  GraspModel model;
  BasePath path;
  ServoCommand command;
  GraspSystem sys;
  explicit StillGripper(double height, double step)
      : model(ref.scene, ref.gripper, with_step(ref.settings, step), 10),
        path(still_path(height)),
        sys(model, X_WG(height), &path, &command) {}
  static SimulationSettings with_step(SimulationSettings s, double step) {
    s.step = step;
    return s;
  }
  static Eigen::Isometry3d X_WG(double height) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();  // the sliders along x_W: no weight along them
    X.translation() = Eigen::Vector3d(0, 0, height);
    return X;
  }
  static BasePath still_path(double height) {
    BasePath p;
    p.R_GW = Eigen::Matrix3d::Identity();
    p.start_W = p.grasp_W = X_WG(height).translation();
    p.move_time = 1;
    return p;
  }
};

TEST(ImplicitForces, ItsMassBlockIsSimbodysMassMatrixInAnyPose) {
  StillGripper g(0.3, 1e-3);
  SimTK::State s = g.sys.initial_state();
  // Turn the object and shift the fingers: the mass matrix changes with the object's orientation.
  g.sys.target.setQToFitRotation(s, SimTK::Rotation(SimTK::BodyRotationSequence, 0.4, SimTK::XAxis, -1.1,
                                                    SimTK::YAxis, 0.7, SimTK::ZAxis));
  g.sys.right.setOneQ(s, SimTK::MobilizerQIndex(0), 0.01);
  g.sys.system.realize(s, SimTK::Stage::Position);
  const int nu = s.getNU();
  std::vector<int> index_of_u(static_cast<std::size_t>(nu), -1);
  std::vector<int> free;
  for (SimTK::UIndex u : g.sys.matter.getFreeUIndex(s)) {
    index_of_u[static_cast<std::size_t>(int(u))] = static_cast<int>(free.size());
    free.push_back(int(u));
  }
  ASSERT_EQ(free.size(), 8u);  // the object's 6 and the two sliders; the base is prescribed
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(8, 8);
  g.sys.contact->add_mass(s, index_of_u, A);
  SimTK::Matrix M;
  g.sys.matter.calcM(s, M);
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      EXPECT_NEAR(A(i, j), M(free[i], free[j]), 1e-12 * (1 + std::abs(M(free[i], free[i])))) << i << ", " << j;
}

// One finger 1 mm past its servo's target (kp 1e4 N/m, kv 40 N s/m, under the force limit), both fingers alike so
// that the sideways damper has nothing to act on. Linearly implicit Euler on a linear law is backward Euler:
// (m + h c + h^2 k) (u1 - u0) = -h (k x0 + c u0) - h^2 k u0, x1 = x0 + h u1.
std::vector<double> finger_errors(double step, bool implicit, int steps, double& mass) {
  StillGripper g(0.3, step);
  SimTK::State s = g.sys.initial_state();
  g.command.open = g.sys.s_max - 1e-3;  // the target, held (the close never starts)
  mass = g.sys.right.getBodyMass(s);
  SimTK::SemiExplicitEulerIntegrator integrator(g.sys.system, step);
  integrator.setAllowInterpolation(false);
  integrator.initialize(s);
  SemiExplicitEulerStep direct(g.sys.system, integrator);
  ImplicitForces forces(g.sys.matter, *g.sys.contact, *g.sys.servo);
  direct.set_correction(implicit ? &forces : nullptr);
  g.sys.contact->set_implicit_step(implicit ? step : 0);
  std::vector<double> errors;
  for (int n = 0; n < steps; ++n) {
    const double error = g.sys.finger_q(integrator.getState(), 0) - g.command.open;
    errors.push_back(error);
    if (!(std::abs(error) < 1)) break;  // diverged
    try {
      direct.step_to(integrator.getState().getTime() + step);
    } catch (const std::exception&) {  // Simbody refuses the state a divergence reached
      errors.push_back(INFINITY);
      break;
    }
    g.sys.contact->commit(integrator.getState());
    EXPECT_EQ(g.sys.finger_q(integrator.getState(), 0), g.sys.finger_q(integrator.getState(), 1));
  }
  return errors;
}

TEST(ImplicitForces, OnTheFingersServoItIsBackwardEulerAndStableWhereTheExplicitStepIsNot) {
  constexpr double h = 5e-3, k = 1e4, c = 40;
  constexpr int kSteps = 60;
  double m = 0;
  const std::vector<double> implicit = finger_errors(h, true, kSteps, m);
  ASSERT_GT(m, 0.0);
  ASSERT_GT(k * h * h / m, 4.0);  // beyond the explicit step's stability bound for this law
  double x = 1e-3, u = 0;
  ASSERT_EQ(implicit.size(), static_cast<std::size_t>(kSteps));
  for (int n = 0; n < kSteps; ++n) {
    EXPECT_NEAR(implicit[static_cast<std::size_t>(n)], x, 1e-9 * 1e-3) << "step " << n;
    const double du = (-h * (k * x + c * u) - h * h * k * u) / (m + h * c + h * h * k);
    u += du;
    x += h * u;
  }
  EXPECT_LT(std::abs(implicit.back()), 1e-4 * 1e-3);  // settled
  const std::vector<double> explicit_errors = finger_errors(h, false, kSteps, m);
  EXPECT_FALSE(std::abs(explicit_errors.back()) < 1.0);  // the same law, stepped explicitly, blew up
}

}  // namespace
}  // namespace glab
