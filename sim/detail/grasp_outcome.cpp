#include "sim/detail/grasp_outcome.hpp"

namespace glab {

StepStop classify_hold(const GraspRecord& rec, const SimulationSettings& settings, double interference_limit,
                       bool rested) {
  if (!rec.touching_right || !rec.touching_left || rec.lift_gain < 0.5 * settings.lift_height)
    return {Outcome::dropped, "the object is no longer held after the lift"};
  if (rec.slip > settings.slip_limit) return {Outcome::slipped, "the object slid in the hand beyond the slip limit"};
  if (rec.interference > interference_limit)
    return {Outcome::interference, "neighbours moved beyond the interference limit"};
  return {Outcome::success, rested ? "the object rests in the hand" : "the hold time ran out"};
}

}  // namespace glab
