#include "sim/detail/semi_explicit_euler.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "geometry/errors.hpp"

namespace glab {

namespace {

// The options SemiExplicitEulerIntegrator projects with during a step: its constraint tolerance, local only, no
// exception (a failure is reported instead), projection only when the error exceeds the tolerance.
SimTK::ProjectOptions step_projection(double tolerance) {
  SimTK::ProjectOptions options;
  options.setRequiredAccuracy(tolerance);
  options.setProjectionLimit(SimTK::Infinity);
  options.setOption(SimTK::ProjectOptions::LocalOnly);
  options.setOption(SimTK::ProjectOptions::DontThrow);
  return options;
}

}  // namespace

void SemiExplicitEulerStep::find_mobilities(const SimTK::State& s) {
  mobilities_known_ = true;
  mobilities_direct_ = true;
  mobilities_.clear();
  quaternions_ = 0;
  int covered = 0;
  const SimTK::SimbodyMatterSubsystem& matter = SimTK::MultibodySystem::downcast(system_).getMatterSubsystem();
  for (SimTK::MobilizedBodyIndex b(1); b < matter.getNumBodies(); ++b) {
    const SimTK::MobilizedBody& mobod = matter.getMobilizedBody(b);
    const int nq = mobod.getNumQ(s), nu = mobod.getNumU(s);
    if (nq == 0 && nu == 0) continue;  // welded
    const bool identity = (SimTK::MobilizedBody::Slider::isInstanceOf(mobod) ||
                           SimTK::MobilizedBody::Translation::isInstanceOf(mobod)) && nq == nu;
    const bool quaternion_free = SimTK::MobilizedBody::Free::isInstanceOf(mobod) && nq == 7 && nu == 6;
    if (!identity && !quaternion_free) {
      mobilities_direct_ = false;
      return;
    }
    mobilities_.push_back({mobod.getFirstQIndex(s), mobod.getFirstUIndex(s), nq});
    if (quaternion_free) ++quaternions_;
    covered += nq;
  }
  GLAB_ASSERT(covered == s.getNQ());  // every q has its mobilizer's rate
}

bool SemiExplicitEulerStep::quaternions_within(const SimTK::State& s, double limit) const {
  // Only when the quaternion norms are the system's only position constraints (no Constraint elements).
  if (!mobilities_direct_ || s.getNQErr() != quaternions_ || quaternions_ == 0) return false;
  const SimTK::Vector& q_err = s.getQErr();
  GLAB_ASSERT(q_err.hasContiguousData());
  const double* e = q_err.getContiguousScalarData();
  double sum = 0;
  for (int i = 0; i < quaternions_; ++i) sum += e[i] * e[i];
  return std::sqrt(sum / quaternions_) <= limit;
}

void SemiExplicitEulerStep::multiply_by_n(const SimTK::State& s, const double* u, double* qdot) const {
  const double* q = s.getQ().getContiguousScalarData();
  for (const Mobility& m : mobilities_) {
    if (m.nq == 7) {
      // As Simbody's free mobilizer: N of the unnormalized quaternion times the angular velocity, then v as is.
      SimTK::Vec4::updAs(qdot + m.q) =
          SimTK::Rotation::calcUnnormalizedNForQuaternion(SimTK::Vec4::getAs(q + m.q)) * SimTK::Vec3::getAs(u + m.u);
      SimTK::Vec3::updAs(qdot + m.q + 4) = SimTK::Vec3::getAs(u + m.u + 3);
    } else {
      for (int i = 0; i < m.nq; ++i) qdot[m.q + i] = u[m.u + i];
    }
  }
}

void SemiExplicitEulerStep::step_to(double t1) {
  SimTK::State& s = integrator_.updAdvancedState();
  // The forces (and the contact anchors they propose) are evaluated here, at the start of the step, after the caller
  // has committed the previous step's anchors, as the integrator does.
  system_.realize(s, SimTK::Stage::Acceleration);
  GLAB_ASSERT(s.getNZ() == 0);  // no auxiliary states: their update is not taken
  const double t0 = s.getTime(), h = t1 - t0;
  GLAB_ASSERT(h > 0);
  const SimTK::Vector& q0 = s.getQ();
  const SimTK::Vector& u0 = s.getU();
  const SimTK::Vector& udot0 = s.getUDot();
  const int nq = s.getNQ(), nu = s.getNU();
  u1_.resize(nu);
  qdot_.resize(nq);
  q1_.resize(nq);
  // Element loops on the raw arrays: Vector's operator[] is an out-of-line call in Simbody's library.
  GLAB_ASSERT(q0.hasContiguousData() && u0.hasContiguousData() && udot0.hasContiguousData() &&
              u1_.hasContiguousData() && qdot_.hasContiguousData() && q1_.hasContiguousData());
  {
    const double *u0p = u0.getContiguousScalarData(), *udot0p = udot0.getContiguousScalarData();
    double* u1p = u1_.updContiguousScalarData();
    for (int i = 0; i < nu; ++i) u1p[i] = u0p[i] + h * udot0p[i];
  }
  if (correction_) correction_->correct(s, h, u1_);
  // qdot = N(q0) u1 while the state still holds q0 at Position stage. The prescribed mobilities' u are not yet
  // those of t1, but N is block diagonal per mobilizer and their q are prescribed at t1 below.
  if (!mobilities_known_) find_mobilities(s);
  if (mobilities_direct_) multiply_by_n(s, u1_.getContiguousScalarData(), qdot_.updContiguousScalarData());
  else system_.multiplyByN(s, u1_, qdot_);
  {
    const double *q0p = q0.getContiguousScalarData(), *qdotp = qdot_.getContiguousScalarData();
    double* q1p = q1_.updContiguousScalarData();
    for (int i = 0; i < nq; ++i) q1p[i] = q0p[i] + h * qdotp[i];
  }
  s.updTime() = t1;
  s.updQ() = q1_;
  s.updU() = u1_;
  system_.realize(s, SimTK::Stage::Time);
  system_.prescribeQ(s);
  system_.realize(s, SimTK::Stage::Position);
  system_.prescribeU(s);
  const double tolerance = integrator_.getConstraintToleranceInUse();
  const SimTK::ProjectOptions options = step_projection(tolerance);
  SimTK::ProjectResults results;
  if (quaternions_within(s, kSkipFraction * tolerance)) {
    ++projections_skipped_;
  } else {
    system_.projectQ(s, no_error_estimate_, options, results);
    if (results.getExitStatus() != SimTK::ProjectResults::Succeeded)
      throw std::runtime_error("the position projection failed at t = " + std::to_string(t1) + " s");
  }
  // The integrator prescribes u again here, after the position projection; the prescribed motions depend on time
  // only (a premise of this step, see the header), so the values written above stand and this call is not repeated.
  system_.realize(s, SimTK::Stage::Velocity);
  // Without velocity constraints (quaternions constrain positions only) the velocity projection has nothing to do.
  if (s.getNUErr() > 0) {
    results.clear();
    system_.projectU(s, no_error_estimate_, options, results);
    if (results.getExitStatus() != SimTK::ProjectResults::Succeeded)
      throw std::runtime_error("the velocity projection failed at t = " + std::to_string(t1) + " s");
  }
}

}  // namespace glab
