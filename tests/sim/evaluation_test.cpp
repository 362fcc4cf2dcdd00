// A whole design evaluation: the indices on simulated grasps, reproducibility, and the perturbations.
#include "sim/evaluation.hpp"

#include <gtest/gtest.h>

#include "geometry/objects.hpp"
#include "sim/reference_scene.hpp"

namespace glab {
namespace {

TEST(Evaluation, PerturbationsStayInTheTasksBoundsAndDependOnlyOnSeedAndIndex) {
  Task task;
  task.position_spread = 0.01;
  task.angle_spread = 0.2;
  double max_t = 0;
  for (std::uint64_t i = 0; i < 500; ++i) {
    const Eigen::Isometry3d X = pose_perturbation(task, 3, i);
    EXPECT_LE(X.translation().cwiseAbs().maxCoeff(), 0.01);
    EXPECT_LE(Eigen::AngleAxisd(X.rotation()).angle(), 0.2 * std::sqrt(3.0) + 1e-12);
    max_t = std::max(max_t, X.translation().cwiseAbs().maxCoeff());
  }
  EXPECT_GT(max_t, 0.009);  // it fills the range
  EXPECT_TRUE(pose_perturbation(task, 3, 17).isApprox(pose_perturbation(task, 3, 17), 0));
  EXPECT_FALSE(pose_perturbation(task, 3, 17).isApprox(pose_perturbation(task, 4, 17)));
}

// On the reference cylinder, grasps offset along the approach (the planner's and the robot's imprecision): a 90 deg
// V groove centres every one of them (A near 1), flat fingers leave each where it was (A near 0).
TEST(Evaluation, VGrooveAlignsSimulatedGraspsAndFlatFingersDoNot) {
  for (const bool groove : {true, false}) {
    ReferenceSetup ref = reference_setup();
    if (groove) {
      ref.gripper.design.cut_depth = 0.008;
      ref.gripper.design.cut_angle = 90 * 3.14159265358979 / 180;
    }
    const GraspSimulator sim(ref.scene, ref.gripper, ref.settings, 10);
    IndexInputs in;
    for (const double offset : {-0.004, -0.002, 0.0, 0.002, 0.004, 0.003}) {
      Eigen::Isometry3d X_WG = reference_grasp(0, 0, 0.03 + offset * 2);  // heights vary too: free along the axis
      X_WG.translation().x() -= offset;
      in.grasps.push_back(sim.simulate(X_WG));
      ASSERT_EQ(in.grasps.back().outcome, Outcome::success) << in.grasps.back().end_reason;
    }
    const Indices x = compute_indices(in, Weights{});
    if (groove) EXPECT_GT(x.A.value, 0.8) << "groove";
    else EXPECT_LT(x.A.value, 0.2) << "flat";
  }
}

TEST(Evaluation, IsBitIdenticalForAnyThreadCount) {
  SceneObject cyl;
  cyl.name = "cylinder";
  cyl.mesh = std::make_shared<const TriangleMesh>(*builtin_object("cylinder"));
  const Scene scene = builtin_scene("table", cyl);
  const Task task = builtin_task("side");
  Gripper gripper;
  EvaluationSettings s;
  s.grasps = 4;
  s.seed = 5;
  s.threads = 1;
  const Evaluation one = evaluate_design(scene, gripper, task, s);
  s.threads = 2;
  const Evaluation two = evaluate_design(scene, gripper, task, s);
  ASSERT_EQ(one.records.size(), 4u);
  ASSERT_EQ(one.perturbed.size(), two.perturbed.size());
  EXPECT_EQ(one.perturbed.size(), one.indices.outcomes.success);
  for (std::size_t i = 0; i < one.records.size(); ++i) {
    EXPECT_EQ(one.records[i].outcome, two.records[i].outcome);
    EXPECT_TRUE(one.records[i].X_GO_after.isApprox(two.records[i].X_GO_after, 0)) << i;
    EXPECT_EQ(one.records[i].wrench.epsilon, two.records[i].wrench.epsilon);
  }
  EXPECT_EQ(one.indices.S.value, two.indices.S.value);
  EXPECT_EQ(one.indices.R.value, two.indices.R.value);
  EXPECT_EQ(one.indices.W.value, two.indices.W.value);
  EXPECT_EQ(one.indices.A.value, two.indices.A.value);
  EXPECT_EQ(one.indices.Q, two.indices.Q);
  EXPECT_EQ(one.indices.S.n, 4u - one.indices.outcomes.unstable);
}

}  // namespace
}  // namespace glab
