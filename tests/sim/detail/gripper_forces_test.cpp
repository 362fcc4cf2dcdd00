// The gripper's laws (sim/detail/gripper_forces.hpp): servo, stops and ramp against values by hand, and the base's
// path.
#include "sim/detail/gripper_forces.hpp"

#include <gtest/gtest.h>

namespace glab {
namespace {

TEST(GripperForces, TheServoIsAPdLawClampedAtTheForceLimit) {
  // Kp = 1e4 N/m, Kv = 40 N s/m: 1 mm short is 10 N toward the target; 0.1 m/s toward it takes 4 N off.
  EXPECT_NEAR(finger_servo_force(0.020, 0, 0.019, 0, 100), 10.0, 1e-12);
  EXPECT_NEAR(finger_servo_force(0.020, 0, 0.019, 0.1, 100), 6.0, 1e-12);
  EXPECT_NEAR(finger_servo_force(0.020, -0.1, 0.020, 0, 100), -4.0, 1e-12);
  // Far from the target the force is the limit, both ways.
  EXPECT_EQ(finger_servo_force(0.0, 0, 0.02, 0, 25), -25.0);
  EXPECT_EQ(finger_servo_force(0.04, 0, 0.02, 0, 25), 25.0);
}

TEST(GripperForces, TheStopsPushBackBeyondTheirBoundsAndNeverPull) {
  const double s_min = 0.01, s_max = 0.03;
  EXPECT_EQ(finger_stop_force(0.02, 0.5, s_min, s_max), 0.0);  // between the stops: nothing
  // 1 mm beyond: k x = 100 N back; moving on outward at 0.1 m/s, k x (1 + d u) = 110 N.
  EXPECT_NEAR(finger_stop_force(s_max + 1e-3, 0, s_min, s_max), -100.0, 1e-9);
  EXPECT_NEAR(finger_stop_force(s_max + 1e-3, 0.1, s_min, s_max), -110.0, 1e-9);
  EXPECT_NEAR(finger_stop_force(s_min - 1e-3, 0, s_min, s_max), 100.0, 1e-9);
  // Leaving the stop fast (d u < -1): the law would pull; it gives zero.
  EXPECT_EQ(finger_stop_force(s_max + 1e-3, -2.0, s_min, s_max), 0.0);
  EXPECT_EQ(finger_stop_force(s_min - 1e-3, 2.0, s_min, s_max), 0.0);
}

TEST(GripperForces, TheCloseRampRunsAtItsSpeedDownToItsEnd) {
  ServoCommand cmd;
  cmd.open = 0.04;
  cmd.target_min = 0.01;
  cmd.speed = 0.1;
  double q, v;
  cmd.target_at(1.0, q, v);  // before the close starts: open, at rest
  EXPECT_EQ(q, 0.04);
  EXPECT_EQ(v, 0.0);
  cmd.close_start = 1.0;
  cmd.target_at(1.1, q, v);
  EXPECT_NEAR(q, 0.03, 1e-12);
  EXPECT_EQ(v, -0.1);
  cmd.target_at(2.0, q, v);  // past the ramp's end: held there
  EXPECT_EQ(q, 0.01);
  EXPECT_EQ(v, 0.0);
}

TEST(GripperForces, TheBasePathApproachesThenLiftsAndItsSpeedIsItsSlope) {
  BasePath path;
  path.R_GW.setIdentity();
  path.start_W = Eigen::Vector3d(0, 0, 0.3);
  path.grasp_W = Eigen::Vector3d(0, 0, 0.1);
  path.t_move = 0.05;
  path.move_time = 0.2 / 0.24;
  path.lift_start = 2.0;
  path.lift_height = 0.1;
  path.lift_speed = 0.24;
  EXPECT_TRUE(path.position_W(0.0).isApprox(path.start_W));
  EXPECT_TRUE(path.position_W(path.t_move + path.move_time / 2).isApprox(Eigen::Vector3d(0, 0, 0.2)));
  EXPECT_TRUE(path.position_W(1.5).isApprox(path.grasp_W));
  EXPECT_NEAR(path.position_W(2.1).z(), 0.1 + 0.024, 1e-12);
  EXPECT_NEAR(path.position_W(5.0).z(), 0.2, 1e-12);  // the lift ends at its height
  for (double t : {0.3, 0.6, 2.2}) {
    const double h = 1e-6;
    const Eigen::Vector3d slope = (path.position_W(t + h) - path.position_W(t - h)) / (2 * h);
    EXPECT_TRUE(slope.isApprox(path.velocity_W(t), 1e-6)) << t;
  }
  EXPECT_EQ(path.velocity_W(1.5).norm(), 0.0);
  EXPECT_EQ(path.velocity_W(5.0).norm(), 0.0);
}

}  // namespace
}  // namespace glab
