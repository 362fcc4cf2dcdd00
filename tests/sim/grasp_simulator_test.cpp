// Physical validation of the grasp simulation against expectations from physics (not from other simulators).
#include "sim/grasp_simulator.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "geometry/molded_finger.hpp"
#include "geometry/objects.hpp"
#include "sim/grasp_planner.hpp"
#include "sim/grasp_batch.hpp"
#include "sim/reference_scene.hpp"

namespace glab {
namespace {

// The reference grasp of physics-measurements.md (sim/reference_scene.hpp), with a helper to run one grasp.
struct Reference : ReferenceSetup {
  Reference() : ReferenceSetup(reference_setup()) {}
  static Eigen::Isometry3d side_grasp(double z = 0.03) { return reference_grasp(0, 0, z); }
  GraspRecord run(const Eigen::Isometry3d& X_WG) const {
    return GraspSimulator(scene, gripper, settings, 10).simulate(X_WG);
  }
};

// The steps the physics tests hold at: the default (implicit, 1.5 ms), the largest docs/physics.md allows (implicit,
// 2 ms), and the explicit step (0.5 ms).
struct StepCase {
  const char* name;
  bool implicit;
  double step;
};
constexpr StepCase kSteps[] = {
    {"implicit 1.5 ms", true, 1.5e-3}, {"implicit 2 ms", true, 2e-3}, {"explicit 0.5 ms", false, 0.5e-3}};
Reference at(const StepCase& c) {
  Reference ref;
  ref.settings.implicit = c.implicit;
  ref.settings.step = c.step;
  return ref;
}

TEST(GraspSimulator, ReferenceGraspHoldsInForceBalance) {
  for (const StepCase& c : kSteps) {
    SCOPED_TRACE(c.name);
    const Reference ref = at(c);
    const GraspRecord r = ref.run(Reference::side_grasp());
    ASSERT_EQ(r.outcome, Outcome::success) << r.end_reason;
    EXPECT_NEAR(r.lift_gain, 0.1, 0.005);
    EXPECT_LT(r.max_penetration, 0.5e-3);
    EXPECT_LT(r.hold_creep, 0.1e-3);
    EXPECT_GT(r.hold_creep, 0.0);  // a measured drift, not a frozen state
    Eigen::Vector3d total = Eigen::Vector3d::Zero();
    int right = 0, left = 0;
    for (std::size_t i = 0; i < r.object_contacts.size(); ++i) {
      total += r.object_contacts[i].force_W;
      right += r.contact_finger[i] == 0;
      left += r.contact_finger[i] == 1;
    }
    EXPECT_GT(right, 0);
    EXPECT_GT(left, 0);
    // At rest in the hand the contact forces carry the weight: m g up, within 2 %, and nothing sideways.
    EXPECT_NEAR(total.z() / (0.1 * 9.81), 1.0, 0.02);
    EXPECT_LT(total.head<2>().norm(), 0.02 * 0.1 * 9.81);
    EXPECT_GT(r.wrench.epsilon, 0.0);  // pad contacts on both sides resist every wrench
    // The full script's phases: each takes at least its duration in whole steps (sub-steps only add), and together
    // they are every step taken.
    const double settle_and_approach = ref.settings.settle_time + ref.settings.standoff / ref.settings.approach_speed +
                                       ref.settings.dwell_time;
    const double durations[4] = {settle_and_approach, ref.settings.close_time,
                                 ref.settings.lift_height / ref.settings.lift_speed, ref.settings.hold_time};
    std::size_t sum = 0;
    for (int p = 0; p < 4; ++p) {
      EXPECT_GE(r.phase_steps[p], static_cast<std::size_t>(durations[p] / ref.settings.step - 1)) << "phase " << p;
      sum += r.phase_steps[p];
    }
    EXPECT_EQ(sum, r.steps);
  }
}

// Two fingers of force F hold a weight m g by friction when 2 mu F exceeds it: hold at 1.2 m g, drop at 0.8 m g.
TEST(GraspSimulator, FrictionLimitDecidesHoldOrDrop) {
  const double mg = 0.1 * 9.81, force = 30;
  for (const StepCase& c : kSteps) {
    for (const double ratio : {1.2, 0.8}) {
      SCOPED_TRACE(c.name);
      Reference ref = at(c);
      ref.scene.friction.finger_object = ratio * mg / (2 * force);
      const GraspRecord r = ref.run(Reference::side_grasp());
      if (ratio > 1) {
        EXPECT_NE(r.outcome, Outcome::dropped) << r.end_reason;
        EXPECT_GT(r.lift_gain, 0.05);
      } else {
        EXPECT_EQ(r.outcome, Outcome::dropped) << r.end_reason;
        EXPECT_LT(r.lift_gain, 0.05);
      }
    }
  }
}

TEST(GraspSimulator, EmptyAirIsMissed) {
  const Reference ref;
  const GraspRecord r = ref.run(Reference::side_grasp(0.2));  // well above the 60 mm cylinder
  EXPECT_EQ(r.outcome, Outcome::missed) << r.end_reason;
  EXPECT_LT(r.sim_time, 0.8);  // it ends after the close, without lifting
  EXPECT_GT(r.phase_steps[1], 0u);
  EXPECT_EQ(r.phase_steps[2] + r.phase_steps[3], 0u);
  EXPECT_EQ(r.phase_steps[0] + r.phase_steps[1], r.steps);
}

// Left alone on the table for over a second (the gripper grasps the air above it), the object drifts < 0.1 mm.
TEST(GraspSimulator, ObjectAtRestOnTheTableStaysPut) {
  for (const StepCase& c : kSteps) {
    SCOPED_TRACE(c.name);
    Reference ref = at(c);
    ref.settings.settle_time = 1.0;
    const GraspRecord r = ref.run(Reference::side_grasp(0.2));
    ASSERT_EQ(r.outcome, Outcome::missed);
    EXPECT_GT(r.sim_time, 1.0);
    EXPECT_LT(r.object_displacement, 0.1e-3);
    EXPECT_LT(r.max_penetration, 0.5e-3);
  }
}

// The table is a box, not a half-space: an object standing past its edge falls freely, 1/2 g t^2.
TEST(GraspSimulator, ObjectPastTheTableEdgeFallsFreely) {
  for (const StepCase& c : kSteps) {
    SCOPED_TRACE(c.name);
    Reference ref = at(c);
    ref.scene.table.X_WB.translation().x() += 1.0;  // the cylinder now stands over air
    const GraspRecord r = ref.run(Reference::side_grasp(0.2));
    ASSERT_EQ(r.outcome, Outcome::missed) << r.end_reason;
    const double fall = 0.5 * 9.81 * r.sim_time * r.sim_time;
    EXPECT_NEAR(r.object_displacement, fall, 0.01 * fall);
  }
}

// Fingers whose opening (20 mm) is narrower than the cylinder (40 mm) come down on its top face: the arm drives it
// into the table, which is a collision, not a physics failure.
// The same with the implicit step, which steps the approach explicitly (step_loop.cpp): a 1 ms step that took it
// implicitly blew up here.
TEST(GraspSimulator, PressingAnObjectIntoTheTableIsCollision) {
  for (const bool implicit : {false, true}) {
    Reference ref;
    ref.gripper.design.stroke = 0.02;
    ref.settings.implicit = implicit;
    if (!implicit) ref.settings.step = 0.5e-3;
    Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
    X_WG.linear().col(0) = Eigen::Vector3d::UnitY();   // closing along y
    X_WG.linear().col(1) = Eigen::Vector3d::UnitX();
    X_WG.linear().col(2) = -Eigen::Vector3d::UnitZ();  // approaching from above
    X_WG.translation() << 0, 0, 0.03;
    const GraspRecord r = ref.run(X_WG);
    const char* which = implicit ? "implicit, the default step" : "explicit 0.5 ms";
    EXPECT_EQ(r.outcome, Outcome::collision) << which << ", " << outcome_name(r.outcome) << ": " << r.end_reason;
    EXPECT_NE(r.end_reason.find("pressed the object '"), std::string::npos) << which << ": " << r.end_reason;
    EXPECT_NE(r.end_reason.find("' into the table"), std::string::npos) << which << ": " << r.end_reason;
    EXPECT_EQ(r.close_start, 0.0) << which;  // stopped during the approach
  }
}

// Fingers moulded around the cylinder touch it over a whole half-cylinder each: a contact far stiffer than the
// usual step integrates, which the simulator sub-steps. The grasp must hold, centred, without deep penetration.
TEST(GraspSimulator, MoldedFingersHoldTheirObjectWithoutBlowingUp) {
  for (const StepCase& c : kSteps) {
    SCOPED_TRACE(c.name);
    Reference ref = at(c);
    const Eigen::Isometry3d X_WG = Reference::side_grasp();
    const Eigen::Isometry3d X_OG = ref.scene.target.X_WO.inverse() * X_WG;
    ref.gripper.custom_fingers = std::make_shared<const CustomFingers>(
        molded_fingers(ref.gripper.design, *ref.scene.target.mesh, X_OG, 0.01));
    const GraspRecord r = ref.run(X_WG);
    ASSERT_EQ(r.outcome, Outcome::success) << r.end_reason;
    EXPECT_LT(r.max_penetration, 0.5e-3);
    // The cavities hold its axis through the TCP: no offset along the closing axis x or the approach z.
    EXPECT_LT(std::abs(r.X_GO_after.translation().x()), 1e-3);
    EXPECT_LT(std::abs(r.X_GO_after.translation().z()), 1e-3);
    EXPECT_LT(r.hold_creep, 0.1e-3);
  }
}

TEST(GraspSimulator, FingerDrivenIntoAFixedObstacleIsCollision) {
  Reference ref;
  FixedBox wall;  // in the right finger's path (it sweeps y = 0.03..0.05 along +x)
  wall.size = Eigen::Vector3d(0.01, 0.03, 0.1);
  wall.X_WB.translation() << -0.035, 0.04, 0.05;
  ref.scene.obstacles.push_back(wall);
  const GraspRecord r = ref.run(Reference::side_grasp());
  EXPECT_EQ(r.outcome, Outcome::collision) << r.end_reason;
  EXPECT_NE(r.end_reason.find("the right finger touched obstacle 1"), std::string::npos) << r.end_reason;  // what touched what
}

TEST(GraspSimulator, ShovingANeighbourIsInterference) {
  Reference ref;
  SceneObject neighbour = ref.scene.target;  // a second cylinder beside the target, in the right finger's path
  neighbour.X_WO.translation() << 0, 0.046, 0;
  ref.scene.neighbours.push_back(neighbour);
  const GraspSimulator sim(ref.scene, ref.gripper, ref.settings, 0.005);  // 5 mm + rad of disturbance allowed
  const GraspRecord r = sim.simulate(Reference::side_grasp());
  EXPECT_GT(r.interference, 0.005);  // the neighbour was pushed (measured: 0.16 m + rad)
  EXPECT_EQ(r.outcome, Outcome::interference) << outcome_name(r.outcome) << ": " << r.end_reason;
  // With the paper's rotor-scene limit (10) the same grasp is a success: the limit decides, not the physics.
  const GraspRecord lenient = GraspSimulator(ref.scene, ref.gripper, ref.settings, 10).simulate(Reference::side_grasp());
  EXPECT_EQ(lenient.outcome, Outcome::success) << lenient.end_reason;
}

// Interference (eq. 4) is measured when the lift ends (docs/physics.md, "Protocol"). A neighbour standing past the
// table's edge falls freely from the start, without turning: the record's sum is its fall by then, 1/2 g t^2 at the
// hold's start, not at the run's end (the reference script holds 0.5 s: another metre or so of fall).
TEST(GraspSimulator, InterferenceIsMeasuredWhenTheLiftEnds) {
  Reference ref;
  SceneObject neighbour = ref.scene.target;
  neighbour.X_WO.translation() << 0, 2.0, 0;  // over air, far past the table's edge
  ref.scene.neighbours.push_back(neighbour);
  const GraspRecord r = GraspSimulator(ref.scene, ref.gripper, ref.settings, 1e6).simulate(Reference::side_grasp());
  ASSERT_EQ(r.outcome, Outcome::success) << r.end_reason;
  const double at_lift_end = 0.5 * 9.81 * r.hold_start * r.hold_start;
  const double at_end = 0.5 * 9.81 * r.sim_time * r.sim_time;
  EXPECT_NEAR(r.interference, at_lift_end, 0.01 * at_lift_end);
  EXPECT_GT(at_end - at_lift_end, 0.5);
}

// A neighbour too heavy to push (static friction 0.4 x 50 kg x g = 196 N, far beyond what a finger's contact gives at
// the press limit) does not give way: the arm's path drives the finger into it, a collision, not an interference.
TEST(GraspSimulator, DrivingIntoANeighbourThatCannotGiveWayIsCollision) {
  Reference ref;
  SceneObject neighbour = ref.scene.target;  // as in the interference test, but 50 kg
  neighbour.X_WO.translation() << 0, 0.046, 0;
  neighbour.mass = 50;
  ref.scene.neighbours.push_back(neighbour);
  const GraspRecord r = GraspSimulator(ref.scene, ref.gripper, ref.settings, 10).simulate(Reference::side_grasp());
  EXPECT_EQ(r.outcome, Outcome::collision) << r.end_reason;
  EXPECT_NE(r.end_reason.find("could not give way"), std::string::npos) << r.end_reason;
  EXPECT_LT(r.interference, 0.005);  // it hardly moved
}

// A 90 deg V groove 8 mm deep cradles a cylinder grasped 4 mm off its centre along the approach: by symmetry the
// cylinder's axis ends in the groove's centre plane (the TCP plane, z_G = 0). Flat fingers leave it where it was.
TEST(GraspSimulator, VGrooveCentresAnOffCentreCylinderAndFlatFingersDoNot) {
  const double offset = 0.004;
  Eigen::Isometry3d X_WG = Reference::side_grasp();
  X_WG.translation().x() -= offset;  // the TCP 4 mm short of the axis: the cylinder sits 4 mm deep along +z_G
  for (const StepCase& c : kSteps) {
    for (const bool groove : {true, false}) {
      SCOPED_TRACE(c.name);
      Reference ref = at(c);
      if (groove) {
        ref.gripper.design.cut_depth = 0.008;
        ref.gripper.design.cut_angle = 90 * 3.14159265358979 / 180;
      }
      const GraspRecord r = ref.run(X_WG);
      ASSERT_EQ(r.outcome, Outcome::success) << (groove ? "groove: " : "flat: ") << r.end_reason;
      const double z_before = r.X_GO_before.translation().z(), z_after = r.X_GO_after.translation().z();
      EXPECT_NEAR(z_before, offset, 1e-4);
      if (groove) EXPECT_NEAR(z_after, 0.0, 1e-3) << "the groove did not centre the cylinder";
      else EXPECT_NEAR(z_after, offset, 1e-3) << "flat fingers moved the cylinder";
    }
  }
}

// Stability as the step grows (the implicit step, sim/detail/implicit_forces.hpp): the reference grasp, with flat
// fingers and with the V groove 4 mm off centre, ends the same at 0.5, 1 and 2 ms steps: the same outcome, the object
// in the hand within 1 mm and 1 deg of the 0.5 ms run's pose (half the alignment index's kernel, 2 mm and 4 deg), the
// difference shrinking with the step (the step is first order), and the 2 ms run's close, lift and hold in a quarter
// of the steps (its approach is explicit, in the same steps as the 0.5 ms run's).
TEST(GraspSimulator, TheSameGraspEndsTheSameAtHalfOneAndTwoMillisecondSteps) {
  for (const bool groove : {false, true}) {
    Eigen::Isometry3d X_WG = Reference::side_grasp();
    if (groove) X_WG.translation().x() -= 0.004;
    GraspRecord r[3];
    const double steps[3] = {0.5e-3, 1e-3, 2e-3};
    for (int i = 0; i < 3; ++i) {
      Reference ref;
      ref.settings.implicit = true;
      ref.settings.step = steps[i];
      if (groove) {
        ref.gripper.design.cut_depth = 0.008;
        ref.gripper.design.cut_angle = 90 * 3.14159265358979 / 180;
      }
      r[i] = ref.run(X_WG);
      ASSERT_EQ(r[i].outcome, Outcome::success) << steps[i] << " s: " << r[i].end_reason;
    }
    double moved_by[3] = {0, 0, 0};
    for (int i = 1; i < 3; ++i) {
      const double moved = (r[i].X_GO_after.translation() - r[0].X_GO_after.translation()).norm();
      const double turned = Eigen::AngleAxisd(r[i].X_GO_after.rotation().transpose() * r[0].X_GO_after.rotation()).angle();
      moved_by[i] = moved;
      EXPECT_LT(moved, 1e-3) << (groove ? "groove, " : "flat, ") << steps[i] << " s";
      EXPECT_LT(turned, 1 * 3.14159265358979 / 180) << (groove ? "groove, " : "flat, ") << steps[i] << " s";
    }
    EXPECT_LT(moved_by[1], moved_by[2]) << (groove ? "groove" : "flat");
    // The approach is stepped explicitly at any step (step_loop.cpp); the close, lift and hold are the implicit ones.
    auto after_approach = [](const GraspRecord& g) { return g.phase_steps[1] + g.phase_steps[2] + g.phase_steps[3]; };
    EXPECT_LT(after_approach(r[2]), after_approach(r[0]) / 3)
        << r[2].phase_steps[0] << " " << r[2].phase_steps[1] << " " << r[2].phase_steps[2] << " " << r[2].phase_steps[3];
  }
}

// The direct step (sim/detail/semi_explicit_euler.hpp) is Simbody's SemiExplicitEulerIntegrator without its
// bookkeeping: every record field must match the integrator's to the bit, over a run with the kinematic jumps (each
// restarts the integration) and over one whose stiff moulded contact is sub-stepped.
TEST(GraspSimulator, DirectStepIsSimbodysSemiExplicitEulerBitForBit) {
  for (const bool molded : {false, true}) {
    Reference ref;
    ref.settings.kinematic_close = true;  // GripperLab's own protocol: the fingers jump, the integration restarts
    ref.settings.early_stop = true;
    ref.settings.hold_time = 0.15;
    const Eigen::Isometry3d X_WG = Reference::side_grasp();
    if (molded)
      ref.gripper.custom_fingers = std::make_shared<const CustomFingers>(molded_fingers(
          ref.gripper.design, *ref.scene.target.mesh, ref.scene.target.X_WO.inverse() * X_WG, 0.01));
    GraspRecord r[2];
    ref.settings.implicit = false;  // Simbody's integrator steps explicitly
    ref.settings.step = 0.5e-3;
    for (const Stepper stepper : {Stepper::direct, Stepper::simbody_integrator}) {
      ref.settings.stepper = stepper;
      r[stepper == Stepper::direct ? 0 : 1] = ref.run(X_WG);
    }
    const std::string which = molded ? "moulded fingers" : "box fingers";
    ASSERT_EQ(r[0].outcome, Outcome::success) << which << ": " << r[0].end_reason;
    EXPECT_EQ(r[0].outcome, r[1].outcome) << which;
    EXPECT_EQ(r[0].end_reason, r[1].end_reason) << which;
    EXPECT_EQ(r[0].steps, r[1].steps) << which;
    EXPECT_EQ(r[0].phase_steps, r[1].phase_steps) << which;
    EXPECT_EQ(r[0].sim_time, r[1].sim_time) << which;
    EXPECT_EQ(r[0].close_start, r[1].close_start) << which;
    EXPECT_TRUE(r[0].X_GO_before.matrix() == r[1].X_GO_before.matrix()) << which;
    EXPECT_TRUE(r[0].X_GO_after.matrix() == r[1].X_GO_after.matrix()) << which;
    EXPECT_EQ(r[0].max_penetration, r[1].max_penetration) << which;
    EXPECT_EQ(r[0].hold_creep, r[1].hold_creep) << which;
    EXPECT_EQ(r[0].wrench.epsilon, r[1].wrench.epsilon) << which;
    EXPECT_EQ(r[0].wrench.volume, r[1].wrench.volume) << which;
    ASSERT_EQ(r[0].object_contacts.size(), r[1].object_contacts.size()) << which;
    for (std::size_t i = 0; i < r[0].object_contacts.size(); ++i)
      EXPECT_TRUE(r[0].object_contacts[i].force_W == r[1].object_contacts[i].force_W) << which << ", contact " << i;
    if (molded) {
      EXPECT_GT(r[0].steps, r[0].sim_time / ref.settings.step + 10) << "no sub-steps: not the stiff case";
    }
  }
}

// A neighbour knocked over in the approach tumbles on the table at about 13 rad/s, and in one implicit step a new part
// of its rim goes 1.2 mm into the table. The next step must be chosen, and its first piece sub-stepped, on the forces
// at its own start (step_loop.cpp): chosen on those of the step before, it saw neither that contact's speed nor its
// stiffness, took one explicit sub-step of 0.5 ms, and flung the neighbour at 111 rad/s. No force in the scene can
// spin a part up that fast, so a run that ends `unstable` here is the step's failure. The grasp is Fig. 14's side
// task, design b (chamfered), planner index 35028, one of three such grasps at the 1.5 ms step.
TEST(GraspSimulator, AStepIsChosenOnTheForcesAtItsStart) {
  RotorcapSideSetup setup = rotorcap_side_setup();
  setup.gripper.design.chamfer_depth = 1;  // experiments/designs/b-chamfered.yaml
  setup.gripper.design.chamfer_angle = std::numbers::pi / 4;
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  X_WG.linear() = Eigen::Quaterniond(0.7262396631503412, 0.6829500946127329, -0.06371772250490691,
                                     -0.0457730463758478).toRotationMatrix();
  X_WG.translation() << -3.34541216015791e-05, -0.00022552936854200564, 0.0713145322526757;
  const GraspRecord r = GraspSimulator(setup.scene, setup.gripper, SimulationSettings{}, 10).simulate(X_WG);
  EXPECT_NE(r.outcome, Outcome::unstable) << r.end_reason;
  EXPECT_GT(r.lift_start, r.close_start);  // the run reached the lift: the tumble is after the close
}

// The skin lists only choose which sample points each force evaluation looks at: records are the same to the bit
// for any skin. Among these rotorcap grasps the open base starts resting on a neighbour (the 15th); while the lists
// were built before the base was placed at its start, its first forces depended on the skin (2 mm missed a point).
TEST(GraspSimulator, RecordsDoNotDependOnTheContactSkin) {
  const RotorcapSideSetup setup = rotorcap_side_setup();
  const Scene& scene = setup.scene;
  const Gripper& gripper = setup.gripper;
  const Task& task = setup.task;
  PlannerSettings ps;
  ps.target_count = 40;
  const GraspPlan plan = plan_grasps(scene, gripper, task, ps);
  ASSERT_GE(plan.filtered_targets.size(), 16u);
  std::vector<Eigen::Isometry3d> poses;
  for (std::size_t i = 0; i < 16; ++i) poses.push_back(scene.target.X_WO * plan.filtered_targets[i].X_OG);
  SimulationSettings narrow, wide;
  narrow.contact_skin = 2e-3;
  wide.contact_skin = 5e-3;
  const auto a = simulate_grasps(GraspSimulator(scene, gripper, narrow, task.interference_limit), poses, 2);
  const auto b = simulate_grasps(GraspSimulator(scene, gripper, wide, task.interference_limit), poses, 2);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].outcome, b[i].outcome) << i;
    EXPECT_EQ(a[i].steps, b[i].steps) << i;
    EXPECT_TRUE(a[i].X_GO_after.matrix() == b[i].X_GO_after.matrix()) << i;
    EXPECT_EQ(a[i].max_penetration, b[i].max_penetration) << i;
    EXPECT_EQ(a[i].interference, b[i].interference) << i;
  }
}

// The body decides which offset grasps strike the table. The rotorcap's nominal side grasp (its bounding box's centre,
// 57.5 mm up, closing along x, approaching along y) is turned about its approach axis (roll) and about its closing
// axis (yaw), each in the direction that lowers the body. By hand geometry, the gripper first reaches the table at
// the angle where the lowest corner of the body box, or the lowest vertex of a finger, comes down to z = 0. The
// grasp starts 0.1 mm back from its pose (no approach path to sweep lower). Half a degree short of that angle the
// simulation has nothing touch the table; half a degree past it, the body touches it: a collision. Two bodies: the
// default box, 0.1 m tall, and a 0.07 m one.
TEST(GraspSimulator, BodyToleratesRollAndYawUntilItReachesTheTable) {
  RotorcapSideSetup setup = rotorcap_side_setup();
  setup.scene.neighbours.clear();  // the table alone: the open fingers would start in the rotor scene's neighbours
  setup.scene.table.size.y() = 0.6;  // and wide enough that the body is over it (the rotor table ends at y = -0.1)
  Eigen::Isometry3d X_OG = Eigen::Isometry3d::Identity();
  X_OG.linear().col(0) = Eigen::Vector3d::UnitX();
  X_OG.linear().col(2) = Eigen::Vector3d::UnitY();
  X_OG.linear().col(1) = X_OG.linear().col(2).cross(X_OG.linear().col(0));
  X_OG.linear() = setup.scene.target.X_WO.linear().transpose() * X_OG.linear();
  X_OG.translation() = setup.scene.target.mesh->bounding_box().center();
  const Eigen::Isometry3d X_WG0 = setup.scene.target.X_WO * X_OG;
  SimulationSettings settings;
  settings.kinematic_approach = false;
  settings.standoff = 1e-4;
  for (double height : {0.1, 0.07}) {
    Gripper gripper = setup.gripper;
    gripper.body.parts.front().size.y() = height;
    const TriangleMesh body = gripper.body_G();
    const FingerPair open = gripper.finger_pair(gripper.design.max_opening());
    const TriangleMesh right = open.right_G(), left = open.left_G();
    const GraspSimulator sim(setup.scene, gripper, settings, setup.task.interference_limit);
    for (const auto& [name, axis] : {std::pair{"roll", Eigen::Vector3d::UnitZ()}, std::pair{"yaw", Eigen::Vector3d::UnitX()}}) {
      auto lowest = [&, &axis = axis](double angle) {  // clang 14 cannot capture a structured binding
        const Eigen::Isometry3d X = X_WG0 * Eigen::AngleAxisd(angle, axis);
        double z = INFINITY;
        for (const TriangleMesh* m : {&body, &right, &left})
          for (const Eigen::Vector3d& v : m->vertices) z = std::min(z, (X * v).z());
        return z;
      };
      const double sign = lowest(0.1) < lowest(-0.1) ? 1 : -1;  // the direction that lowers the gripper's back
      ASSERT_GT(lowest(0), 0) << name;
      double lo = 0, hi = 0.8;  // rad; the table is reached within 45 degrees
      ASSERT_LT(lowest(sign * hi), 0) << name;
      for (int i = 0; i < 60; ++i) (lowest(sign * (lo + hi) / 2) > 0 ? lo : hi) = (lo + hi) / 2;
      const double reach = lo, half_degree = 0.5 * std::numbers::pi / 180;
      const GraspRecord before = sim.simulate(X_WG0 * Eigen::AngleAxisd(sign * (reach - half_degree), axis));
      const GraspRecord after = sim.simulate(X_WG0 * Eigen::AngleAxisd(sign * (reach + half_degree), axis));
      SCOPED_TRACE(std::string(name) + " with a body " + std::to_string(height) + " m tall, the table reached at " +
                   std::to_string(reach * 180 / std::numbers::pi) + " deg");
      EXPECT_EQ(before.end_reason.find("touched the table"), std::string::npos) << before.end_reason;
      EXPECT_EQ(after.outcome, Outcome::collision) << after.end_reason;
      EXPECT_NE(after.end_reason.find("the gripper base touched the table"), std::string::npos) << after.end_reason;
    }
  }
}

// Results do not depend on the thread count: bit-identical records for 1 and 2 threads.
TEST(GraspSimulator, BatchIsBitIdenticalForAnyThreadCount) {
  Reference ref;
  ref.settings.hold_time = 0.1;  // short: this is about determinism
  const GraspSimulator sim(ref.scene, ref.gripper, ref.settings, 10);
  std::vector<Eigen::Isometry3d> poses;
  for (int k = 0; k < 4; ++k) {
    Eigen::Isometry3d X = Reference::side_grasp(0.025 + 0.003 * k);
    X.translation().y() = 0.002 * (k - 1.5);
    poses.push_back(X);
  }
  const auto one = simulate_grasps(sim, poses, 1);
  const auto two = simulate_grasps(sim, poses, 2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].outcome, two[i].outcome);
    EXPECT_EQ(one[i].steps, two[i].steps);
    EXPECT_TRUE(one[i].X_GO_after.matrix() == two[i].X_GO_after.matrix()) << i;
    EXPECT_EQ(one[i].wrench.epsilon, two[i].wrench.epsilon);
  }
}

}  // namespace
}  // namespace glab
