// The moves through free space (sim/detail/kinematic_moves.hpp), on boxes whose distances are known exactly.
#include "sim/detail/kinematic_moves.hpp"

#include <gtest/gtest.h>

#include "geometry/shapes.hpp"

namespace glab {
namespace {

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

// A 10 mm cube for the base at G's origin and one for each finger at x = +-20 mm; G approaches along its +z.
struct BoxGripper {
  CollisionShape cube = CollisionShape::box(Eigen::Vector3d::Constant(0.01));
  OpenGripperShapes shapes() const { return {&cube, &cube, &cube, at(0, 0, 0), at(0.02, 0, 0), at(-0.02, 0, 0)}; }
};

// The box gripper's approach to the grasp pose 0.1 m up, from a 0.3 m standoff with a 3 mm gap.
ApproachStart approach_in(const PlacedShapes& world) {
  return approach_start(BoxGripper().shapes(), at(0, 0, 0.1), world, 0.3, 3e-3);
}

TEST(KinematicMoves, TheApproachStartsTheGapBeforeTheFirstContact) {
  // A 20 mm cube centred on the grasp point: the base (half size 5 mm) touches it 15 mm back.
  const CollisionShape object = CollisionShape::box(Eigen::Vector3d::Constant(0.02));
  const ApproachStart s = approach_in({{&object, at(0, 0, 0.1)}});
  EXPECT_FALSE(s.blocked);
  // Bisection to 1 mm: the last free distance is in (15, 16] mm, plus the 3 mm gap.
  EXPECT_GT(s.back, 0.018);
  EXPECT_LE(s.back, 0.019 + 1e-9);
}

TEST(KinematicMoves, AnEmptyPathStartsAtTheGapAndABlockedOneIsSaid) {
  const CollisionShape far = CollisionShape::box(Eigen::Vector3d::Constant(0.01));
  const ApproachStart free = approach_in({{&far, at(1, 1, 1)}});
  EXPECT_FALSE(free.blocked);
  EXPECT_DOUBLE_EQ(free.back, 3e-3);
  // A wall across the standoff: the open gripper already touches it there.
  const CollisionShape wall = CollisionShape::box(Eigen::Vector3d(1, 1, 0.02));
  EXPECT_TRUE(approach_in({{&wall, at(0, 0, 0.1 - 0.3)}}).blocked);
}

// Fingers and objects are meshes in the simulator, as here.
CollisionShape cube_mesh(double size) { return CollisionShape::from_mesh(make_box(Eigen::Vector3d::Constant(size))); }

TEST(KinematicMoves, AFingerClosesToTheGapBeforeWhatItClosesOn) {
  const CollisionShape finger = cube_mesh(0.01);
  const CollisionShape object = cube_mesh(0.02);
  // The finger's face is 35 mm from the object's along -x: it moves 32 mm of at most 100 mm.
  const PlacedShapes others = {{&object, at(0, 0, 0)}};
  const double travel = free_close_travel(finger, at(0.05, 0, 0), Eigen::Vector3d(-1, 0, 0), others, 0.1, 3e-3);
  EXPECT_NEAR(travel, 0.032, 1e-9);
  // The travel asked for is the most it moves.
  EXPECT_NEAR(free_close_travel(finger, at(0.05, 0, 0), Eigen::Vector3d(-1, 0, 0), others, 0.01, 3e-3), 0.01, 1e-12);
}

TEST(KinematicMoves, ASurfaceAlongsideOrBehindDoesNotStopTheFinger) {
  const CollisionShape finger = cube_mesh(0.01);
  // A table 2 mm under the finger, inside the gap, and a block behind it: neither comes nearer as it moves.
  const CollisionShape table = CollisionShape::box(Eigen::Vector3d(1, 1, 0.01));
  const CollisionShape behind = cube_mesh(0.01);
  const PlacedShapes others = {{&table, at(0, 0, -0.012)}, {&behind, at(0.0615, 0, 0)}};
  const double travel = free_close_travel(finger, at(0.05, 0, 0), Eigen::Vector3d(-1, 0, 0), others, 0.02, 3e-3);
  EXPECT_NEAR(travel, 0.02, 1e-12);
  // A finger touching the table (friction with it must be simulated) does not move.
  EXPECT_EQ(free_close_travel(finger, at(0.05, 0, -0.0021), Eigen::Vector3d(-1, 0, 0), {{&table, at(0, 0, -0.012)}},
                              0.02, 3e-3),
            0.0);
}

}  // namespace
}  // namespace glab
