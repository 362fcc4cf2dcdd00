#include "sim/detail/step_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "geometry/errors.hpp"

namespace glab {
std::string one_line(const char* text) {
  std::string out;
  for (const char* c = text; *c && out.size() < 300; ++c)
    if (*c != '\n') out += *c;
    else if (!out.empty() && out.back() != ' ') out += ' ';
  return out;
}

StepLoop::StepLoop(GraspSystem& system, const ServoCommand& command, const SimTK::State& start)
    : sys_(system),
      command_(command),
      set_(system.model.settings),
      integrator_(system.system, set_.step),
      direct_step_(system.system, integrator_),
      implicit_(system.matter, *system.contact, *system.servo) {
  integrator_.setAllowInterpolation(false);  // sub-steps must be real steps, not interpolated states
  GLAB_ASSERT(!set_.implicit || set_.stepper == Stepper::direct);
  sys_.contact->set_impact_horizon(set_.implicit ? set_.step : 0);
  restart(start);
}

void StepLoop::restart(const SimTK::State& s) {
  integrator_.initialize(s);
  // The integrator's first stepTo() after an initialization only reports the start of a continuous interval,
  // without stepping: it is taken here, so that every step() advances.
  if (set_.stepper == Stepper::simbody_integrator) {
    const double t = integrator_.getState().getTime();
    integrator_.stepTo(t);
    GLAB_ASSERT(integrator_.getState().getTime() == t && integrator_.getNumStepsTaken() == 0);
  }
}

namespace {
std::string mm(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f mm", metres * 1e3);
  return buf;
}
std::string seconds(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f s", t);
  return buf;
}
}  // namespace

std::string StepLoop::pair_text(int pair, const char* verb) const {
  const auto& n = sys_.pairs.names[static_cast<std::size_t>(pair)];
  return n[0] + verb + n[1];
}

bool StepLoop::stop_with(Outcome o, std::string why) {
  stop_ = {o, std::move(why)};
  return false;
}

bool StepLoop::step() {
  // With `implicit`, two kinds of step stay explicit. An impact (a touching point approaching faster than
  // impact_speed, or one about to touch), so that the contact law, resolved in sub-steps, sets its restitution. And
  // every step before the close: there the arm's prescribed path drives free bodies into one another and the table,
  // and the guards judge the peaks of those transients (press_limit, jam_limit), which a step longer than the
  // contact's own time damps (backward Euler) and samples too coarsely. The close, lift and hold go implicitly, a
  // step each, neighbours included: interference is measured when the lift ends (grasp_simulator.cpp), and Fig. 14's
  // interference counts are the explicit step's (docs/performance.md).
  const bool after_close = set_.implicit && now().getTime() >= command_.close_start;
  // After the close, the choice is made on the forces at this step's start, evaluated with the implicit terms: the
  // step reuses that evaluation (Simbody's cache), implicit or explicit, since a point's force does not depend on
  // whether it is linearized. Without it the choice, and the first piece's sub-steps, would take the approach
  // speed and the stiffness from the previous step's start, which in one implicit step a tumbling neighbour can
  // outrun (docs/physics.md, "Where the step stays explicit").
  if (after_close) {
    sys_.contact->set_implicit_step(set_.step);
    sys_.system.realize(now(), SimTK::Stage::Dynamics);
  }
  const bool implicit = after_close && sys_.contact->approach_speed() <= set_.impact_speed;
  direct_step_.set_correction(implicit ? &implicit_ : nullptr);
  sys_.contact->set_implicit_step(implicit ? set_.step : 0);
  // An explicit step goes in pieces of at most explicit_step, each split into equal sub-steps where the contact is
  // stiffer than the piece integrates (omega h <= 1.2: semi-explicit Euler diverges at 2 undamped, and earlier with
  // the contact's damping): conforming contact such as a molded finger's, or a light part squeezed far from its
  // centre of mass. The rate is held, decaying over ~35 ms, after a stiff contact: one that chatters on and off
  // would otherwise be re-entered at the full step at every impact.
  const int pieces =
      implicit ? 1 : steps_spanning(set_.step, set_.explicit_step);
  const double t0 = now().getTime();
  const double length = set_.step / pieces;
  for (int piece = 1; piece <= pieces; ++piece) {
    const double p0 = t0 + set_.step * (piece - 1) / pieces;
    const double p1 = piece == pieces ? t0 + set_.step : t0 + set_.step * piece / pieces;
    stiffness_rate_ = std::max(sys_.contact->stiffness_rate(), 0.99 * stiffness_rate_);
    const double omega_h = std::sqrt(stiffness_rate_) * length;
    // With `implicit`, an impact's sub-steps after the close begins also keep each one's travel into contact within
    // kImpactDepth: the contact it strikes is not yet among those whose stiffness sets omega_h.
    const double into = after_close ? sys_.contact->approach_speed() * length / kImpactDepth : 0;
    const int substeps =
        implicit ? 1 : std::clamp(static_cast<int>(std::ceil(std::max(omega_h / 1.2, into))), 1, kMaxSubsteps);
    for (int k = 1; k <= substeps; ++k) {
      const double t1 = k == substeps ? p1 : p0 + length * k / substeps;
      try {
        if (set_.stepper == Stepper::direct) direct_step_.step_to(t1);
        else integrator_.stepTo(t1);
        ++steps_;
      } catch (const std::exception& e) {  // Simbody rejects a state gone wild (e.g. an inertia off its rules)
        failed_at_ = t0;
        return stop_with(Outcome::unstable, "the integrator failed: " + one_line(e.what()));
      }
      sys_.contact->commit(now());
    }
    // The guards look at every piece's end, so that a transient is judged as often as at an explicit step.
    if (piece < pieces && !guards_pass()) return false;
  }
  if (!guards_pass()) return false;
  if (recorder_) recorder_->after_step(now());
  return true;
}

bool StepLoop::guards_pass() {
  const SimTK::Vector& q = now().getQ();
  for (int i = 0; i < q.size(); ++i)
    if (!std::isfinite(q[i])) return stop_with(Outcome::unstable, "the state became non-finite");
  // Nothing in a grasp moves at 100 m/s or spins at 100 rad/s (a dropped part reaches ~1.5 m/s): a body flung that
  // fast was launched by a contact the step could not resolve.
  const SimTK::Vector& u = now().getU();
  for (int i = 0; i < u.size(); ++i)
    if (!(std::abs(u[i]) < kMaxSpeed))
      return stop_with(Outcome::unstable, "energy blow-up: a speed of " + std::to_string(std::abs(u[i])) +
                                              " m/s or rad/s (the limit is 100)");
  const ContactForces& contact = *sys_.contact;
  const GraspPairs& pairs = sys_.pairs;
  // Before the close only the gripper moves things: an object pressed deep into the table or an obstacle was driven
  // there by the arm, which a real arm's force limit would stop. The same seen from the gripper: an object that
  // cannot give way lets the arm's prescribed path drive the gripper into it.
  if (now().getTime() < command_.close_start) {
    for (int p : pairs.support)
      if (contact.pair_depth(p) > set_.press_limit)
        return stop_with(Outcome::collision, "the gripper pressed " + pair_text(p, " into ") + " " +
                                                 mm(contact.pair_depth(p)) + " deep");
    for (int p : pairs.gripper_free)
      if (contact.pair_depth(p) > set_.jam_limit)
        return stop_with(Outcome::collision, pair_text(p, " pressed into ") + " " + mm(contact.pair_depth(p)) +
                                                 " deep, which could not give way");
  }
  if (contact.max_penetration() > set_.unstable_penetration) {
    // An object falling out of the hand lands hard on the (soft) table: that is a drop, not an instability.
    if (command_.close_start < now().getTime() && contact.deepest_pair() == pairs.target_table)
      return stop_with(Outcome::dropped, "the object fell onto the table at " + seconds(now().getTime()));
    return stop_with(Outcome::unstable, "penetration beyond " + mm(set_.unstable_penetration) + " (" +
                                            pair_text(contact.deepest_pair(), " in ") + ")");
  }
  for (int p : pairs.gripper_fixed)
    if (contact.pair_touching(p)) return stop_with(Outcome::collision, pair_text(p, " touched "));
  return true;
}

void StepLoop::begin_phase(std::size_t next) {
  phase_steps_[phase_] = steps_ - phase_began_;
  phase_began_ = steps_;
  phase_ = next;
}

std::array<std::size_t, 4> StepLoop::phase_steps() const {
  std::array<std::size_t, 4> out = phase_steps_;
  out[phase_] = steps_ - phase_began_;
  return out;
}

}  // namespace glab
