// Loading a task context (runner/context.hpp): the nominal grasp by default and as given, and its rules.
#include "runner/context.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.hpp"

namespace glab {
namespace {

// The original's taught side grasp (gripperz data/tasks/the_grasp.rwtask.xml): Rx(+90 deg), y_G up.
TEST(Context, TheDefaultNominalGraspIsTheOriginalsTaughtOrientationAtTheBoxCentre) {
  ContextSpec spec;
  spec.object = "box";
  spec.task = "side";
  spec.scene = "table";
  const LoadedContext c = load_context(spec);
  const Eigen::Isometry3d X_WG = c.scene.target.X_WO * c.nominal_X_OG;
  EXPECT_TRUE(X_WG.linear().col(0).isApprox(Eigen::Vector3d::UnitX(), 1e-12));   // closing along world x
  EXPECT_TRUE(X_WG.linear().col(1).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));   // y_G up
  EXPECT_TRUE(X_WG.linear().col(2).isApprox(-Eigen::Vector3d::UnitY(), 1e-12));  // approaching along world -y
  EXPECT_TRUE(c.nominal_X_OG.translation().isApprox(c.scene.target.mesh->bounding_box().center(), 1e-12));
  EXPECT_NEAR(X_WG.linear().determinant(), 1.0, 1e-12);
}

// The default grasp on the rotorcap (its box centre, 57.5 mm up) leaves the default body (0.1 m across y_G) 7.5 mm
// above the table, and its open fingers (faces 50 mm apart, 25 mm thick) inside the neighbours at +-50 mm.
TEST(Context, TheClearanceWarningFiresOnTheDefaultNominalGrasp) {
  ContextSpec spec;
  spec.object = "rotorcap";
  spec.task = "side";
  spec.scene = "rotor";
  const std::vector<std::string> w = nominal_clearance_warnings(load_context(spec));
  ASSERT_FALSE(w.empty());
  bool table = false, neighbour = false;
  for (const std::string& line : w) {
    table |= line.find("the gripper body is 7.5 mm from the table") != std::string::npos;
    neighbour |= line.find("the open fingers are 0.0 mm from the neighbour") != std::string::npos;
  }
  EXPECT_TRUE(table) << w.front();
  EXPECT_TRUE(neighbour) << w.front();
}

// experiments/fig22.yaml's set-up: the taught grasp 75 mm up, the PG70-like body, a 70 mm opening, neighbours at
// +-0.1 m. Every clearance is above 10 mm: the body's is 35 mm, the fingers' to a neighbour 25 mm.
TEST(Context, TheClearanceWarningIsSilentOnTheFig22SetUp) {
  ContextSpec spec;
  spec.object = "rotorcap";
  spec.task = "side";
  spec.scene = std::string(GRIPPERLAB_SOURCE_DIR) + "/experiments/scenes/rotor-pg70.yaml";
  spec.grasp = {0, 0, 0.075, 90, 0, 0};
  spec.design.file = std::string(GRIPPERLAB_SOURCE_DIR) + "/experiments/designs/a-standard.yaml";
  spec.design.overrides = {"cut_depth=0.0196", "cut_angle=94", "stroke=0.07", "force=30"};
  const LoadedContext c = load_context(spec);
  const std::vector<std::string> w = nominal_clearance_warnings(c);
  EXPECT_TRUE(w.empty()) << w.front();
  double least = INFINITY;
  for (const Clearance& k : gripper_clearances(c.scene, c.gripper, c.scene.target.X_WO * c.nominal_X_OG))
    least = std::min(least, k.distance);
  EXPECT_NEAR(least, 0.025, 1e-3);  // the open finger's back at 35 + 25 mm, the neighbour's surface at 100 - 15 mm
}

TEST(Context, AGivenGraspIsMetresAndDegrees) {
  ContextSpec spec;
  spec.object = "cylinder";
  spec.grasp = {0.01, 0, 0.03, 0, 0, 90};
  const LoadedContext c = load_context(spec);
  EXPECT_TRUE(c.nominal_X_OG.translation().isApprox(Eigen::Vector3d(0.01, 0, 0.03), 1e-15));
  EXPECT_TRUE((c.nominal_X_OG.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  spec.grasp = {1, 2, 3};
  EXPECT_NE(test::error_of([&] { load_context(spec); }).find("the nominal grasp: 3 numbers; rule: 6 numbers"),
            std::string::npos);
}

TEST(Context, TheMouldOpeningMustLieInTheJawRange) {
  ContextSpec spec;
  spec.object = "cylinder";
  spec.molded = true;
  spec.mould_opening = 0.2;  // the default jaw opens 0 to 0.05 m
  EXPECT_NE(test::error_of([&] { load_context(spec); }).find("the mould opening 0.2"), std::string::npos);
}

}  // namespace
}  // namespace glab
