// Internal to sim: the linearly implicit part of a grasp's step. The contact's and the fingers' forces are stiff
// (a conforming contact's rate sqrt(k/m) reaches several thousand per second), and an explicit step of them is stable
// only while that rate times the step stays below about 2. This takes their derivatives at the step's start, K (of
// the positions) and C (of the speeds), and solves for the new speeds of the free mobilities as backward Euler does
// with the forces linearized (docs/physics.md, "The step"):
//   (M + h C + h^2 K) du = h f0 - h^2 K u0,   q1 = q0 + h N u1,
// written as a correction to the explicit step's u0 + h udot0. For a linear spring-damper this is stable for every h
// (its amplification is 1 / (1 + h c/m + h^2 k/m) in magnitude below 1), so the step no longer depends on the contact
// stiffness. The forces themselves stay those of the contact law at the step's start.
#pragma once

#include <Simbody.h>

#include <Eigen/Core>
#include <vector>

#include "sim/detail/contact_forces.hpp"
#include "sim/detail/gripper_forces.hpp"
#include "sim/detail/semi_explicit_euler.hpp"

namespace glab {

class ImplicitForces : public SpeedCorrection {
 public:
  ImplicitForces(const SimTK::SimbodyMatterSubsystem& matter, const ContactForces& contact, const FingerServo& servo)
      : matter_(matter), contact_(contact), servo_(servo) {}
  // `s` realized through Acceleration at the step's start; `u1` = u0 + h udot0, corrected in place.
  void correct(const SimTK::State& s, double h, SimTK::Vector& u1) override;

 private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  const ContactForces& contact_;
  const FingerServo& servo_;
  // Scratch kept between steps: no allocation per step.
  std::vector<int> index_of_u_;  // per speed, its place among the solved ones, or -1
  std::vector<int> active_;      // the solved speeds
  std::vector<char> mark_, is_free_;
  int finger_u_[2] = {-1, -1};
  Eigen::MatrixXd A_;
  Eigen::VectorXd rhs_;
};

}  // namespace glab
