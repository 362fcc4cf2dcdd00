#include "geometry/finger.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <set>

#include "geometry/errors.hpp"
#include "geometry/mass_properties.hpp"

#include "../test_support.hpp"

namespace glab {
namespace {

using test::kDeg;

double volume_of(const FingerDesign& d, double resolution = 2e-3) {
  const TriangleMesh m = make_finger_mesh(d, {resolution});
  EXPECT_TRUE(count_edges(m).closed_manifold());
  return signed_volume(m);
}

std::string finger_error_of(const FingerDesign& d) {
  try {
    validate(d);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Finger, PlainBoxHasTheBoxVolume) {
  const FingerDesign d;
  EXPECT_NEAR(volume_of(d), d.length * d.width * d.depth, 1e-15);
}

TEST(Finger, ChamferRemovesItsTriangularPrism) {
  FingerDesign d;
  d.chamfer_depth = 0.6;
  d.chamfer_angle = 30 * kDeg;
  const double leg_z = d.chamfer_depth * d.width, leg_x = leg_z * std::tan(d.chamfer_angle);
  EXPECT_NEAR(volume_of(d), d.length * d.width * d.depth - 0.5 * leg_z * leg_x * d.depth, 1e-15);
}

TEST(Finger, KnifeEdgeChamferIsStillClosed) {
  FingerDesign d;  // the paper's design b: chamfer through the whole width at 45 deg
  d.chamfer_depth = 1;
  d.chamfer_angle = 45 * kDeg;
  EXPECT_NEAR(volume_of(d), d.length * d.width * d.depth - 0.5 * d.width * d.width * d.depth, 1e-15);
}

TEST(Finger, FullLengthChamferAtNinetyDegreesThinsTheFinger) {
  FingerDesign d;
  d.chamfer_depth = 0.4;
  d.chamfer_angle = 90 * kDeg;
  EXPECT_NEAR(volume_of(d), d.length * 0.6 * d.width * d.depth, 1e-12);
}

TEST(Finger, CutoutRemovesItsWedgePrism) {
  FingerDesign d;
  d.cut_depth = 0.01;
  d.cut_angle = 90 * kDeg;
  // Section of the wedge: a triangle of height cut_depth and half-width cut_depth tan(cut_angle / 2).
  const double wedge = d.cut_depth * d.cut_depth * std::tan(d.cut_angle / 2);
  EXPECT_NEAR(volume_of(d), d.length * d.width * d.depth - wedge * d.depth, 1e-15);
}

TEST(Finger, TiltedCutoutIsLongerBy1OverCosTilt) {
  FingerDesign d;
  d.cut_depth = 0.008;
  d.cut_angle = 60 * kDeg;
  d.cut_tilt = 30 * kDeg;
  d.tcp_offset = 0.04;
  const double wedge = d.cut_depth * d.cut_depth * std::tan(d.cut_angle / 2);
  EXPECT_NEAR(volume_of(d), d.length * d.width * d.depth - wedge * d.depth / std::cos(d.cut_tilt), 1e-15);
}

TEST(Finger, ChamferedFingerWithCutoutIsClosed) {
  FingerDesign d;  // the paper's design d
  d.chamfer_depth = 1;
  d.chamfer_angle = 45 * kDeg;
  d.cut_depth = 0.02;
  d.cut_angle = 90 * kDeg;
  EXPECT_GT(volume_of(d), 0);
}

// Every valid random design gives a closed, outward mesh whose volume is the integral of its thickness.
TEST(Finger, RandomValidDesignsAreClosedAndOutward) {
  std::mt19937 rng(12345);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  int valid = 0;
  for (int trial = 0; trial < 400 && valid < 120; ++trial) {
    FingerDesign d;
    d.length = uniform(0.01, 0.2);
    d.width = uniform(0.003, 0.05);
    d.depth = uniform(0.003, 0.05);
    d.chamfer_depth = trial % 5 == 0 ? 1.0 : uniform(0, 1);
    d.chamfer_angle = uniform(0, 90) * kDeg;
    d.tcp_offset = uniform(0, d.length);
    d.cut_depth = trial % 7 == 0 ? 0.0 : uniform(0, d.width);
    d.cut_angle = uniform(0, 179) * kDeg;
    d.cut_tilt = uniform(-90, 90) * kDeg;
    if (!finger_error_of(d).empty()) continue;
    ++valid;
    const TriangleMesh m = make_finger_mesh(d, {uniform(0.5e-3, 5e-3)});
    const EdgeCounts e = count_edges(m);
    ASSERT_TRUE(e.closed_manifold()) << "trial " << trial << ": " << e.boundary_edges << " open, "
                                     << e.nonmanifold_edges << " non-manifold, " << e.misoriented_edges
                                     << " misoriented";
    const double v = signed_volume(m);
    ASSERT_GT(v, 0) << "trial " << trial;
    ASSERT_LE(v, d.length * d.width * d.depth * (1 + 1e-12));
    // Midpoint quadrature of back(x) - face(x, y) over the face.
    const int nx = 600, ny = 150;
    double integral = 0;
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j) {
        const double x = d.length * (i + 0.5) / nx, y = d.depth * ((j + 0.5) / ny - 0.5);
        integral += finger_back(d, x) - finger_face(d, x, y);
      }
    integral *= d.length * d.depth / (nx * ny);
    EXPECT_NEAR(v / integral, 1.0, 2e-3) << "trial " << trial;
  }
  EXPECT_GE(valid, 100);
}

// Every design validate() accepts at the least sizes builds a closed mesh (a failed invariant would end the test).
TEST(Finger, DesignsAtTheLeastSizeAreClosed) {
  std::mt19937 rng(7);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  int valid = 0;
  for (int trial = 0; trial < 600; ++trial) {
    FingerDesign d;
    const double sizes[] = {kMinFingerSize, 1.2 * kMinFingerSize, 2 * kMinFingerSize};
    d.length = sizes[trial % 3];
    d.width = sizes[(trial / 3) % 3];
    d.depth = sizes[(trial / 9) % 3];
    d.chamfer_depth = trial % 2 ? uniform(0, 1) : 0.0;
    d.chamfer_angle = uniform(0, 90) * kDeg;
    d.tcp_offset = uniform(0, d.length);
    d.cut_depth = trial % 4 < 2 ? uniform(0, d.width) : 0.0;
    d.cut_angle = uniform(0, 179) * kDeg;
    d.cut_tilt = uniform(-90, 90) * kDeg;
    if (!finger_error_of(d).empty()) continue;
    ++valid;
    const TriangleMesh m = make_finger_mesh(d, {uniform(0.2e-3, 2e-3)});
    ASSERT_TRUE(count_edges(m).closed_manifold()) << "trial " << trial;
    ASSERT_GT(signed_volume(m), 0) << "trial " << trial;
  }
  EXPECT_GE(valid, 150);
}

TEST(Finger, FaceResolutionRefinesOnlyTheGraspingFace) {
  const FingerDesign d;
  auto count = [&](double res, bool face) {
    const TriangleMesh m = make_finger_mesh(d, {res});
    int n = 0;
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
      const Eigen::Vector3d nrm = m.face_normal(f);
      if (face ? nrm.z() < -0.99 : nrm.z() > 0.99) ++n;
    }
    return n;
  };
  EXPECT_EQ(count(2e-3, true), 2 * 50 * 10);  // 50 x 10 cells of 2 mm, two triangles each
  EXPECT_EQ(count(1e-3, true), 2 * 100 * 20);
  EXPECT_LT(count(1e-3, false), 2 * (100 + 20) + 4);  // the back only splits along the outline
}

TEST(Finger, InvalidDesignsNameTheParameterValueAndRule) {
  FingerDesign d;
  d.tcp_offset = 0.12;
  EXPECT_NE(finger_error_of(d).find("tcp_offset = 0.12 m is not less than length = 0.1 m"), std::string::npos);
  d = {};
  d.cut_depth = 0.03;
  EXPECT_NE(finger_error_of(d).find("cut_depth = 0.03 m"), std::string::npos);
  d = {};
  d.chamfer_depth = 0.5;  // the back is 12.5 mm at the tip and 13.5 mm at the apex; the cut is 15 mm deep
  d.chamfer_angle = 45 * kDeg;
  d.cut_depth = 0.015;
  d.cut_angle = 60 * kDeg;
  d.tcp_offset = 0.001;
  const std::string wall = finger_error_of(d);
  EXPECT_NE(wall.find("cut_depth = 0.015 m with chamfer_depth = 0.5"), std::string::npos) << wall;
  EXPECT_NE(wall.find("after the chamfer"), std::string::npos) << wall;
  d = {};
  d.length = -0.1;
  EXPECT_NE(finger_error_of(d).find("length = -0.1 m is out of range; rule: 1 mm <= length"), std::string::npos);
  // Too small to print (and, below the weld tolerance, to mesh): refused with the rule, never an internal invariant.
  d = {};
  d.depth = 1e-10;
  EXPECT_NE(finger_error_of(d).find("depth = 1e-10 m is out of range; rule: 1 mm <= depth"), std::string::npos) << finger_error_of(d);
  d = {};
  d.width = 1e-300;  // once blamed on the chamfer
  EXPECT_NE(finger_error_of(d).find("width = 1e-300 m is out of range; rule: 1 mm <= width"), std::string::npos) << finger_error_of(d);
  d = {};
  d.cut_angle = 180 * kDeg;
  EXPECT_NE(finger_error_of(d).find("cut_angle = 180 deg"), std::string::npos);
  d = {};
  d.force = std::nan("");
  EXPECT_NE(finger_error_of(d).find("force"), std::string::npos);
  d = {};
  d.chamfer_depth = 1;
  d.chamfer_angle = 90 * kDeg;
  EXPECT_NE(finger_error_of(d).find("no material at the base"), std::string::npos);
  EXPECT_THROW(make_finger_mesh(d), InputError);
}

TEST(Finger, PairSitsAroundTheTcpInTheGripperFrame) {
  FingerDesign d;
  d.jawdist = 0.01;
  const FingerPair pair = make_finger_pair(d, 0.04);
  const Eigen::AlignedBox3d right = pair.right_G().bounding_box(), left = pair.left_G().bounding_box();
  EXPECT_NEAR(right.min().x(), 0.02, 1e-15);  // grasping faces at +-opening/2
  EXPECT_NEAR(right.max().x(), 0.02 + d.width, 1e-15);
  EXPECT_NEAR(left.max().x(), -0.02, 1e-15);
  EXPECT_NEAR(right.max().z(), d.tcp_offset, 1e-15);  // the tip is tcp_offset beyond the TCP along the approach
  EXPECT_NEAR(right.min().z(), -(d.length - d.tcp_offset), 1e-15);
  EXPECT_NEAR(std::abs(pair.X_GR.linear().determinant() - 1), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(pair.X_GL.linear().determinant() - 1), 0.0, 1e-15);
  EXPECT_GT(signed_volume(pair.left_G()), 0);
  EXPECT_THROW(make_finger_pair(d, 0.005), InputError);  // below jawdist
  EXPECT_THROW(make_finger_pair(d, 0.07), InputError);   // beyond jawdist + stroke
}

TEST(Finger, LeftFingerIsTheMirrorImageSoTiltedGroovesStayParallel) {
  FingerDesign d;
  d.cut_depth = 0.01;
  d.cut_angle = 80 * kDeg;
  d.cut_tilt = 25 * kDeg;
  const FingerPair pair = make_finger_pair(d, 0.03);
  auto key = [](const Eigen::Vector3d& v) {
    return std::array<long long, 3>{std::llround(v.x() * 1e9), std::llround(v.y() * 1e9), std::llround(v.z() * 1e9)};
  };
  std::set<std::array<long long, 3>> left;
  for (const auto& v : pair.left_G().vertices) left.insert(key(v));
  for (const auto& v : pair.right_G().vertices) EXPECT_TRUE(left.count(key(Eigen::Vector3d(-v.x(), v.y(), v.z()))));
}

}  // namespace
}  // namespace glab
