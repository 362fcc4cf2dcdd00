// The molded baseline's fingers: the object's shape is exactly what each finger loses.
#include "geometry/molded_finger.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/errors.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/mesh_boolean.hpp"
#include "geometry/shapes.hpp"

namespace glab {
namespace {

// A long cylinder (radius R, axis along y_G, across the finger's breadth) at the TCP, moulded at opening 2h: each
// plain finger loses the circular segment beyond x = h times the finger's breadth.
TEST(MoldedFinger, EachFingerLosesTheObjectsSegmentBeyondItsFace) {
  const double R = 0.015, h = 0.001;
  const TriangleMesh cylinder_O = make_revolved({{R, -0.05}, {R, 0.05}}, 256);  // axis z_O
  Eigen::Isometry3d X_OG = Eigen::Isometry3d::Identity();
  X_OG.linear().col(0) = Eigen::Vector3d::UnitX();   // closing across the axis
  X_OG.linear().col(1) = Eigen::Vector3d::UnitZ();   // y_G along the cylinder's axis
  X_OG.linear().col(2) = -Eigen::Vector3d::UnitY();  // approaching across it
  FingerDesign design;  // 0.1 x 0.025 x 0.02, TCP 25 mm from the tip
  const CustomFingers fingers = molded_fingers(design, cylinder_O, X_OG, 2 * h);
  const double plain = design.length * design.width * design.depth;
  const double segment = R * R * std::acos(h / R) - h * std::sqrt(R * R - h * h);
  for (const TriangleMesh* m : {&fingers.right_F, &fingers.left_L}) {
    EXPECT_TRUE(count_edges(*m).watertight());
    const double removed = plain - compute_mass_properties(*m).volume;
    EXPECT_NEAR(removed / (segment * design.depth), 1.0, 2e-3);  // the 256-gon is 1e-4 short of the circle
  }
}

TEST(MoldedFinger, AnObjectThatDoesNotReachTheFingersIsAnError) {
  const TriangleMesh small_O = make_revolved({{0.005, -0.05}, {0.005, 0.05}}, 32);
  Eigen::Isometry3d X_OG = Eigen::Isometry3d::Identity();
  X_OG.linear().col(0) = Eigen::Vector3d::UnitX();
  X_OG.linear().col(1) = Eigen::Vector3d::UnitZ();
  X_OG.linear().col(2) = -Eigen::Vector3d::UnitY();
  EXPECT_THROW(molded_fingers(FingerDesign{}, small_O, X_OG, 0.02), InputError);  // faces at +-10 mm, radius 5
}

TEST(MeshBoolean, DifferenceOfOverlappingBoxesHasTheRightVolume) {
  const TriangleMesh a = make_box({0.02, 0.02, 0.02});
  TriangleMesh b = transformed(make_box({0.02, 0.02, 0.02}), Eigen::Affine3d(Eigen::Translation3d(0.01, 0.01, 0.01)));
  const TriangleMesh d = mesh_difference(a, b);
  EXPECT_NEAR(compute_mass_properties(d).volume, 8e-6 - 1e-6, 1e-15);
  EXPECT_TRUE(count_edges(d).watertight());
  TriangleMesh open = a;
  open.faces.pop_back();
  EXPECT_THROW(mesh_difference(open, b), InputError);
}

}  // namespace
}  // namespace glab
