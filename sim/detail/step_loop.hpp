// Internal to sim: the fixed-step loop of a grasp with its guards. Each step is Simbody's semi-explicit Euler step
// (`Stepper`), split into equal sub-steps when the contact is stiffer than the step can integrate, or with
// `implicit` the linearly implicit step (implicit_forces.hpp) except at impacts; each is followed by the contact's
// commit. After each step the guards end the run: a non-finite state, an energy blow-up, the gripper driving an
// object into the table or into one that cannot give way (before the close), too deep a penetration, and the
// gripper touching the table or a fixed obstacle.
#pragma once

#include <Simbody.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "sim/detail/grasp_system.hpp"
#include "sim/detail/implicit_forces.hpp"
#include "sim/detail/keyframe_recorder.hpp"
#include "sim/detail/semi_explicit_euler.hpp"

namespace glab {

// Simbody's exception texts run over several lines: one line of at most 300 characters for a record.
std::string one_line(const char* text);

struct StepStop {
  Outcome outcome = Outcome::unstable;
  std::string reason;
};

class StepLoop {
 public:
  static constexpr double kMaxSpeed = 100;  // m/s or rad/s, any generalized speed: above it the run blew up
  static constexpr int kMaxSubsteps = 16;
  static constexpr double kImpactDepth = 0.1e-3;  // m: an explicit sub-step's longest travel into contact
  // The fewest steps of length `step` that span `duration` (at least one), exact multiples not rounded up by the
  // division's round-off: 4 of 1.5 ms span 5 ms, 5 of 1 ms.
  static int steps_spanning(double duration, double step) {
    return std::max(1, static_cast<int>(std::ceil(duration / step * (1 - 1e-12))));
  }

  StepLoop(GraspSystem& system, const ServoCommand& command, const SimTK::State& start);

  const SimTK::State& now() const { return integrator_.getState(); }
  // Starts the integration again at `s` (a kinematic move changed the state).
  void restart(const SimTK::State& s);
  // One step of the settings' step size; false when a guard ended the run (stop() says why).
  bool step();
  // Steps until `t_end` or until done() after a step; false when a guard ended the run.
  template <class Done>
  bool run_until(double t_end, Done&& done) {
    while (now().getTime() < t_end - 1e-12) {
      if (!step()) return false;
      if (done()) return true;
    }
    return true;
  }
  bool run_until(double t_end) {
    return run_until(t_end, [] { return false; });
  }

  // Shown every state a step ends in that the guards passed (may be null).
  void set_recorder(KeyframeRecorder* recorder) { recorder_ = recorder; }

  const StepStop& stop() const { return stop_; }
  bool failed() const { return failed_at_ >= 0; }  // the integrator threw: now() is not to be read
  double time() const { return failed() ? failed_at_ : now().getTime(); }
  std::size_t steps() const { return steps_; }  // sub-steps included
  // Phases (GraspRecord::phase_steps): the steps since the current one began are its own.
  void begin_phase(std::size_t next);
  std::array<std::size_t, 4> phase_steps() const;

 private:
  bool guards_pass();
  bool stop_with(Outcome o, std::string why);
  std::string pair_text(int pair, const char* verb) const;  // "the right finger touched the table"

  GraspSystem& sys_;
  const ServoCommand& command_;
  const SimulationSettings& set_;
  SimTK::SemiExplicitEulerIntegrator integrator_;
  SemiExplicitEulerStep direct_step_;
  ImplicitForces implicit_;
  std::size_t steps_ = 0;
  std::size_t phase_ = 0, phase_began_ = 0;
  std::array<std::size_t, 4> phase_steps_{};
  double stiffness_rate_ = 0;  // 1/s^2, held (step())
  double failed_at_ = -1;
  StepStop stop_;
  KeyframeRecorder* recorder_ = nullptr;
};

}  // namespace glab
