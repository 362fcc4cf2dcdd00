#include "sim/grasp_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../test_support.hpp"

#include "geometry/objects.hpp"

namespace glab {
namespace {

using test::scene_object;
SceneObject object(const std::string& name) { return scene_object(name); }

// The box standing as modelled, alone on the table.
Scene standing_box() {
  Scene s = builtin_scene("table", object("box"));
  s.target.X_WO = standing_pose(*s.target.mesh);
  return s;
}

PlannerSettings settings(std::size_t n, int threads = 1) {
  PlannerSettings p;
  p.target_count = n;
  p.threads = threads;
  p.seed = 42;
  return p;
}

TEST(GraspPlanner, TargetsObeyTheAntipodalAndWidthRules) {
  const Scene scene = builtin_scene("rotor", object("rotorcap"));
  Gripper g;
  const GraspPlan plan = plan_grasps(scene, g, builtin_task("all"), settings(300));
  ASSERT_EQ(plan.filtered_targets.size(), 300u);
  for (const Grasp& t : plan.filtered_targets) {
    EXPECT_LE(t.n1_O.dot(t.n2_O), std::cos(130 * std::numbers::pi / 180) + 1e-12);  // 130..230 deg apart
    EXPECT_GE(t.width, g.design.min_opening());
    EXPECT_LE(t.width, g.design.max_opening());
    EXPECT_NEAR((t.p2_O - t.p1_O).norm(), t.width, 1e-12);
    EXPECT_NEAR((t.X_OG.translation() - (t.p1_O + t.p2_O) / 2).norm(), 0, 1e-12);  // eq. 1
    EXPECT_NEAR(t.X_OG.linear().col(0).dot((t.p2_O - t.p1_O).normalized()), 1.0, 1e-12);
    EXPECT_FALSE(t.collides);
  }
  EXPECT_GT(plan.stats.filtered_samples, plan.stats.filtered_targets);  // colliding samples still count
}

TEST(GraspPlanner, TargetsObeyTheApproachConstraint) {
  const Scene scene = builtin_scene("rotor", object("rotorcap"));
  for (const char* name : {"top", "side"}) {
    const Task task = builtin_task(name);
    const GraspPlan plan = plan_grasps(scene, Gripper{}, task, settings(200));
    ASSERT_EQ(plan.filtered_targets.size(), 200u) << name;
    EXPECT_GT(plan.stats.rejected[static_cast<int>(Rejection::approach)], 0u) << name;
    for (const Grasp& t : plan.filtered_targets) {
      const Eigen::Vector3d approach_W = scene.target.X_WO.linear() * t.X_OG.linear().col(2);
      if (task.approach == Task::Approach::top) EXPECT_LE(approach_W.z(), -std::cos(std::numbers::pi / 4) + 1e-12);
      else EXPECT_LE(std::abs(approach_W.z()), std::sin(std::numbers::pi / 4) + 1e-12);
    }
  }
}

// A 40 x 30 x 60 mm box and a 0..50 mm opening: by hand, grasps pair the two x faces (width 40 mm) or the two y faces
// (width 30 mm), never the z faces (60 mm), with the axis within the ray jitter (0.1 rad) of the face normal.
TEST(GraspPlanner, BoxGivesTheTwoFamiliesDerivedByHand) {
  const GraspPlan plan = plan_grasps(standing_box(), Gripper{}, builtin_task("all"), settings(200));
  ASSERT_EQ(plan.filtered_targets.size(), 200u);
  int across_x = 0, across_y = 0;
  for (const Grasp& t : plan.filtered_targets) {
    const Eigen::Vector3d axis = t.X_OG.linear().col(0);
    if (std::abs(axis.x()) >= std::cos(0.1) - 1e-9) {
      ++across_x;
      EXPECT_NEAR(std::abs(t.p1_O.x()), 0.02, 1e-9);
      EXPECT_NEAR(std::abs(t.p2_O.x()), 0.02, 1e-9);
      EXPECT_GE(t.width, 0.04 - 1e-9);
      EXPECT_LE(t.width, 0.04 / std::cos(0.1) + 1e-9);
    } else {
      ASSERT_GE(std::abs(axis.y()), std::cos(0.1) - 1e-9) << "a grasp outside both families";
      ++across_y;
      EXPECT_NEAR(std::abs(t.p1_O.y()), 0.015, 1e-9);
      EXPECT_LE(t.width, 0.03 / std::cos(0.1) + 1e-9);
    }
  }
  EXPECT_GT(across_x, 20);
  EXPECT_GT(across_y, 20);
  EXPECT_GT(plan.stats.rejected[static_cast<int>(Rejection::too_wide)], 0u);  // the z pairs
}

// Independent of FCL: no target puts a finger below the table top.
TEST(GraspPlanner, VerifiedTargetsKeepTheFingersAboveTheTable) {
  const Scene scene = standing_box();
  Gripper g;
  const GraspPlan plan = plan_grasps(scene, g, builtin_task("side"), settings(150));
  const FingerPair pair = make_finger_pair(g.design, g.design.max_opening());
  for (const Grasp& t : plan.filtered_targets) {
    const Eigen::Isometry3d X_WG = scene.target.X_WO * t.X_OG;
    for (const auto& v : pair.right_G().vertices) ASSERT_GE((X_WG * v).z(), -1e-9);
    for (const auto& v : pair.left_G().vertices) ASSERT_GE((X_WG * v).z(), -1e-9);
  }
  EXPECT_GT(plan.stats.collisions, 0u);  // and some samples do go under it
}

TEST(GraspPlanner, TooNarrowAJawGivesNoTargetsAndSaysWhy) {
  Gripper g;
  g.design.stroke = 0.02;  // opens to 20 mm; the box's narrowest width is 30 mm
  PlannerSettings s = settings(50);
  s.max_tries = 3000;
  const GraspPlan plan = plan_grasps(standing_box(), g, builtin_task("all"), s);
  EXPECT_EQ(plan.filtered_targets.size(), 0u);
  EXPECT_TRUE(plan.stats.budget_exhausted);
  EXPECT_EQ(plan.stats.tries, 3000u);
  EXPECT_EQ(plan.stats.dominant_rejection(), "too_wide");
}

TEST(GraspPlanner, SameSetsForAnyThreadCount) {
  const Scene scene = builtin_scene("rotor", object("rotorcap"));
  const GraspPlan one = plan_grasps(scene, Gripper{}, builtin_task("side"), settings(250, 1));
  const GraspPlan three = plan_grasps(scene, Gripper{}, builtin_task("side"), settings(250, 3));
  ASSERT_EQ(one.filtered_targets.size(), three.filtered_targets.size());
  ASSERT_EQ(one.filtered_samples.size(), three.filtered_samples.size());
  EXPECT_EQ(one.stats.tries, three.stats.tries);
  for (std::size_t i = 0; i < one.filtered_targets.size(); ++i) {
    EXPECT_EQ(one.filtered_targets[i].index, three.filtered_targets[i].index);
    EXPECT_TRUE(one.filtered_targets[i].X_OG.matrix() == three.filtered_targets[i].X_OG.matrix());  // bitwise
  }
  for (std::size_t i = 0; i < one.filtered_samples.size(); ++i)
    EXPECT_EQ(one.filtered_samples[i].index, three.filtered_samples[i].index);
  // A different seed gives different grasps.
  PlannerSettings other = settings(250, 1);
  other.seed = 43;
  const GraspPlan reseeded = plan_grasps(scene, Gripper{}, builtin_task("side"), other);
  EXPECT_FALSE(reseeded.filtered_targets[0].X_OG.matrix() == one.filtered_targets[0].X_OG.matrix());
}

}  // namespace
}  // namespace glab
