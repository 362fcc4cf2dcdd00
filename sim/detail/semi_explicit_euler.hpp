// Internal to sim: the step of Simbody's SemiExplicitEulerIntegrator, taken directly on its advanced state.
//
// Simbody's fixed-step SemiExplicitEulerIntegrator takes, per step, u1 = u0 + h udot0 and q1 = q0 + h N(q0) u1,
// applies the prescribed motion at t1, projects q and u when their constraint errors (here: the quaternions' norms)
// exceed its tolerance, and leaves the new state realized through Velocity: its forces are evaluated when the next
// step starts. Around that it does bookkeeping this simulator does not use (a tenth of a grasp's instructions):
// copies of the previous state and its derivatives, an extra position realization at the old q and new time (only
// to prescribe velocities that the new time then overwrites), event witness scans and step-size control. This step
// does the same arithmetic, through the same Simbody calls (its forward dynamics, prescribeQ/U, projectQ/U with the
// integrator's own tolerance and options), without the rest: the states it produces are bit for bit those of
// SemiExplicitEulerIntegrator::stepTo (a test checks a whole grasp). Three of the integrator's calls are left out
// where they cannot change the state: prescribing u a second time after the position projection, the velocity
// projection when there are no velocity constraints, and the position projection while the quaternions' norm errors
// are below its threshold.
// It relies on what holds for the grasp systems: no events, no auxiliary (z) states, and prescribed motions that
// depend on time only.
#pragma once

#include <Simbody.h>

#include <vector>

namespace glab {

// A change of the step's new speeds before the positions are advanced with them: the linearly implicit treatment of
// stiff forces (implicit_forces.hpp).
class SpeedCorrection {
 public:
  virtual ~SpeedCorrection() = default;
  // `s` is the step's start, realized through Acceleration; `u1` holds u0 + h udot0.
  virtual void correct(const SimTK::State& s, double h, SimTK::Vector& u1) = 0;
};

class SemiExplicitEulerStep {
 public:
  // `integrator` was initialized on `system`; its advanced state is the one stepped. Its initialization (realize,
  // prescribe, project) is still used to start and restart runs.
  SemiExplicitEulerStep(const SimTK::System& system, SimTK::Integrator& integrator)
      : system_(system), integrator_(integrator) {}

  // Advances the integrator's advanced state to time t1 > its time, as one step; it is left realized through Velocity.
  // Throws what Simbody's realizations throw, and std::runtime_error when a projection fails.
  void step_to(double t1);
  // With a correction, u1 = u0 + h udot0 is corrected before q1 = q0 + h N(q0) u1 (null: none, Simbody's step).
  void set_correction(SpeedCorrection* correction) { correction_ = correction; }
  // Steps that left out the position projection (see quaternions_within): for tests.
  long projections_skipped() const { return projections_skipped_; }

 private:
  // qdot = N(q) u per mobilizer, for the mobilizers of the grasp systems: sliders and translations (qdot = u) and
  // free bodies with quaternions (Simbody's own N of the quaternion, the same expression, so the same bits). It
  // saves the per-step cost of System::multiplyByN (which fills a state digest); with any other
  // mobilizer in the system, that is called instead.
  struct Mobility {
    int q, u, nq;  // first q and u, and the number of q (nq 7: a free body's quaternion and translation)
  };
  void find_mobilities(const SimTK::State& s);
  // Simbody's projectQ, with the integrator's options and no position constraints, normalizes the quaternions when
  // the RMS of their norm errors (the state's qErr) exceeds the tolerance, and otherwise leaves the state as it is.
  // Steps whose RMS is under kSkipFraction of the tolerance skip the call and its error checks; the margin covers
  // rounding in the two RMS computations many times over (a test compares whole grasps with the integrator's).
  static constexpr double kSkipFraction = 0.9;
  bool quaternions_within(const SimTK::State& s, double limit) const;
  void multiply_by_n(const SimTK::State& s, const double* u, double* qdot) const;

  const SimTK::System& system_;
  SimTK::Integrator& integrator_;
  SimTK::Vector u1_, qdot_, q1_, no_error_estimate_;  // kept between steps: no allocation per step
  std::vector<Mobility> mobilities_;
  bool mobilities_known_ = false, mobilities_direct_ = false;
  int quaternions_ = 0;  // free bodies with quaternions, when mobilities_direct_
  long projections_skipped_ = 0;
  SpeedCorrection* correction_ = nullptr;
};

}  // namespace glab
