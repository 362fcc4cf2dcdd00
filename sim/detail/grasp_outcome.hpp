// Internal to sim: the outcome of a grasp that reached the end of its hold, by the rules in their order
// (docs/physics.md, "Outcomes"): not held after the lift (a finger off the object, or under half the lift gained) is
// dropped; then slid in the hand past the slip limit is slipped; then neighbours moved past the limit is
// interference; else success. The runs that end earlier get their outcome from the step guards (step_loop.hpp) or
// from the close (missed).
#pragma once

#include "sim/detail/step_loop.hpp"

namespace glab {

StepStop classify_hold(const GraspRecord& rec, const SimulationSettings& settings, double interference_limit,
                       bool rested);

}  // namespace glab
