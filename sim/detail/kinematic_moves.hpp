// Internal to sim: the moves a grasp skips through free space, by collision queries only (FCL, no Simbody). The arm
// approaches from a standoff and the fingers close from open; the simulation starts each move `gap` before its first
// contact, so the steps go to the contact itself.
#pragma once

#include <Eigen/Geometry>
#include <utility>
#include <vector>

#include "geometry/collision.hpp"

namespace glab {

using PlacedShapes = std::vector<std::pair<const CollisionShape*, Eigen::Isometry3d>>;  // shapes in the world

// The open gripper: its base and fingers in the gripper frame G.
struct OpenGripperShapes {
  const CollisionShape *base, *right, *left;
  Eigen::Isometry3d X_GBase, X_GR, X_GL;
};

struct ApproachStart {
  double back = 0;       // m back along the approach (G's z) from the grasp pose where the simulated path starts
  bool blocked = false;  // the open gripper at the standoff already touches something
};

// Walking in from `standoff` along the approach in 5 mm steps, then bisecting to 1 mm: the last free distance plus
// `gap`, at most the standoff; `gap` when nothing is met.
ApproachStart approach_start(const OpenGripperShapes& gripper, const Eigen::Isometry3d& X_WG, const PlacedShapes& world,
                             double standoff, double gap);

// How far a finger at X_WF can move along the unit direction `move_W` (at most `travel`) and still be `gap` from
// every shape of `others` it closes in on, by sphere tracing. Within the gap, a shape is passed only while the
// distance does not shrink over each 0.5 mm probe and the finger does not touch it: it lies behind the finger (a
// neighbour shoved aside) or alongside (the table).
double free_close_travel(const CollisionShape& finger, const Eigen::Isometry3d& X_WF, const Eigen::Vector3d& move_W,
                         const PlacedShapes& others, double travel, double gap);

}  // namespace glab
