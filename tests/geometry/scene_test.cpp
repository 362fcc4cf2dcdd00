#include "geometry/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../test_support.hpp"

#include "geometry/errors.hpp"
#include "geometry/objects.hpp"

namespace glab {
namespace {

using test::scene_object;
SceneObject object(const std::string& name) { return scene_object(name); }

TEST(Scene, RotorSceneIsThePapers) {
  const Scene s = builtin_scene("auto", object("rotorcap"));
  EXPECT_EQ(s.name, "rotor");
  ASSERT_EQ(s.neighbours.size(), 2u);
  EXPECT_NEAR(s.neighbours[0].X_WO.translation().x(), -0.05, 1e-12);
  EXPECT_NEAR(s.neighbours[1].X_WO.translation().x(), 0.05, 1e-12);
  EXPECT_NEAR(s.table.X_WB.translation().z() + s.table.size.z() / 2, 0.0, 1e-12);  // table top at z = 0
  EXPECT_TRUE(s.target.X_WO.linear().isIdentity(1e-12));                           // standing, as modelled
  EXPECT_NEAR(s.friction.finger_object, 0.11, 0);
  EXPECT_NEAR(s.friction.object_table, 0.26, 0);
}

TEST(Scene, BeltSceneLaysTheObjectDownWithNeighboursAtAnEighthOfAMetre) {
  const Scene s = builtin_scene("belt", object("housing"));
  ASSERT_EQ(s.neighbours.size(), 2u);
  EXPECT_NEAR(s.neighbours[1].X_WO.translation().x() - s.target.X_WO.translation().x(), 0.125, 1e-12);
  EXPECT_THROW(builtin_scene("kitchen", object("box")), InputError);
}

TEST(Task, ApproachConesOfThePaper) {
  const double deg = std::numbers::pi / 180;
  auto dir = [&](double elevation_deg) {  // approach direction, elevation below the horizon
    return Eigen::Vector3d(std::cos(elevation_deg * deg), 0, -std::sin(elevation_deg * deg));
  };
  const Task top = builtin_task("top"), side = builtin_task("side"), all = builtin_task("all");
  EXPECT_TRUE(top.allows(dir(90)));
  EXPECT_TRUE(top.allows(dir(46)));
  EXPECT_FALSE(top.allows(dir(44)));
  EXPECT_TRUE(side.allows(dir(0)));
  EXPECT_TRUE(side.allows(dir(44)));
  EXPECT_FALSE(side.allows(dir(46)));
  EXPECT_TRUE(all.allows(dir(-90)));
  Task cone;
  cone.approach = Task::Approach::cone;
  cone.cone_axis_W = Eigen::Vector3d::UnitX();
  cone.cone_half_angle = 10 * deg;
  EXPECT_TRUE(cone.allows(dir(9)));
  EXPECT_FALSE(cone.allows(dir(11)));
  EXPECT_THROW(builtin_task("sideways"), InputError);
}

}  // namespace
}  // namespace glab
