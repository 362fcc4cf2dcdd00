// Loading a task context (runner/context.hpp): the nominal grasp by default and as given, and its rules.
#include "runner/context.hpp"

#include <gtest/gtest.h>

#include "../test_support.hpp"

namespace glab {
namespace {

TEST(Context, TheDefaultNominalGraspApproachesAlongWorldYAtTheBoxCentre) {
  ContextSpec spec;
  spec.object = "box";
  spec.task = "side";
  spec.scene = "table";
  const LoadedContext c = load_context(spec);
  const Eigen::Isometry3d X_WG = c.scene.target.X_WO * c.nominal_X_OG;
  EXPECT_TRUE(X_WG.linear().col(0).isApprox(Eigen::Vector3d::UnitX(), 1e-12));  // closing along world x
  EXPECT_TRUE(X_WG.linear().col(2).isApprox(Eigen::Vector3d::UnitY(), 1e-12));  // approaching along world +y
  EXPECT_TRUE(c.nominal_X_OG.translation().isApprox(c.scene.target.mesh->bounding_box().center(), 1e-12));
  EXPECT_NEAR(X_WG.linear().determinant(), 1.0, 1e-12);
}

TEST(Context, AGivenGraspIsMetresAndDegrees) {
  ContextSpec spec;
  spec.object = "cylinder";
  spec.grasp = {0.01, 0, 0.03, 0, 0, 90};
  const LoadedContext c = load_context(spec);
  EXPECT_TRUE(c.nominal_X_OG.translation().isApprox(Eigen::Vector3d(0.01, 0, 0.03), 1e-15));
  EXPECT_TRUE((c.nominal_X_OG.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  spec.grasp = {1, 2, 3};
  EXPECT_NE(test::error_of([&] { load_context(spec); }).find("--grasp: expected 6 numbers"), std::string::npos);
}

TEST(Context, TheMouldOpeningMustLieInTheJawRange) {
  ContextSpec spec;
  spec.object = "cylinder";
  spec.molded = true;
  spec.mould_opening = 0.2;  // the default jaw opens 0 to 0.05 m
  EXPECT_NE(test::error_of([&] { load_context(spec); }).find("--mould-opening 0.2"), std::string::npos);
}

}  // namespace
}  // namespace glab
