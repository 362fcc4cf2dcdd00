#include "geometry/signed_distance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "geometry/objects.hpp"
#include "geometry/shapes.hpp"

namespace glab {
namespace {

TEST(SignedDistance, PointTriangleDistanceByRegion) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_NEAR(point_triangle_distance({0.2, 0.2, 0.5}, a, b, c), 0.5, 1e-15);               // face
  EXPECT_NEAR(point_triangle_distance({-1, -1, 0}, a, b, c), std::sqrt(2.0), 1e-15);        // vertex a
  EXPECT_NEAR(point_triangle_distance({0.5, -2, 0}, a, b, c), 2.0, 1e-15);                  // edge ab
  EXPECT_NEAR(point_triangle_distance({1, 1, 0}, a, b, c), std::sqrt(0.5), 1e-15);          // edge bc
}

// Inside a box the distance is minus the distance to the nearest face, outside (near a face) plus it.
TEST(SignedDistance, BoxDistancesAndGradients) {
  const Eigen::Vector3d size(0.04, 0.03, 0.06);
  const SignedDistanceField f = SignedDistanceField::build(make_box(size), 0.5e-3, 4e-3);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Vector3d p(u(rng) * 0.023, u(rng) * 0.018, u(rng) * 0.033);
    const Eigen::Vector3d q = p.cwiseAbs() - size / 2;  // per-axis signed gap to the faces
    double exact;
    if ((q.array() <= 0).all()) exact = q.maxCoeff();
    else exact = q.cwiseMax(0.0).norm();
    if (std::abs(exact) > 3e-3) continue;  // within the band
    Eigen::Vector3d grad;
    const double d = f.distance(p, &grad);
    // Trilinear interpolation of a distance field is exact on planes, and off by at most ~cell/2 near edges.
    EXPECT_NEAR(d, exact, 0.3e-3) << p.transpose();
    if (exact < -0.6e-3 && (q.array() < -0.6e-3).count() == 2) {  // near one face only: gradient = its normal
      Eigen::Index axis;
      q.maxCoeff(&axis);
      EXPECT_NEAR(std::abs(grad[axis]), 1.0, 1e-3);
      EXPECT_NEAR(d, exact, 1e-6);
    }
  }
  EXPECT_EQ(f.distance({1, 1, 1}), f.band());  // outside the grid
}

TEST(SignedDistance, CylinderRadialDistance) {
  const TriangleMesh cyl = resolve_object("cylinder").mesh;
  const SignedDistanceField f = SignedDistanceField::build(cyl, 0.5e-3, 3e-3);
  const double apothem = 0.02 * std::cos(3.14159265358979 / 48);
  for (double r : {0.018, 0.019, 0.0195, 0.0205, 0.021}) {
    // Through the middle of a side facet, the polygon's distance is r - apothem.
    const double a = 3.14159265358979 / 48;
    const Eigen::Vector3d p(r * std::cos(a), r * std::sin(a), 0.03);
    Eigen::Vector3d g;
    EXPECT_NEAR(f.distance(p, &g), r - apothem, 2e-5) << r;
    if (r < apothem) {  // the gradient is given inside, where contact needs it: the facet's outward normal
      EXPECT_NEAR(g.normalized().dot(Eigen::Vector3d(std::cos(a), std::sin(a), 0)), 1.0, 1e-3);
    } else {
      EXPECT_EQ(g.norm(), 0.0);
    }
  }
}

// Characterisation of the interpolation error, which contact depths inherit. Trilinear interpolation is exact for
// one plane's distance. Just outside a concave crease the exact distance is min(d1, d2) of the two faces' planes,
// = (d1 + d2) / 2 - |d1 - d2| / 2: the interpolant reads deeper there, by at most half the interpolation error of
// |l| for the linear l = d1 - d2 (gradient n1 - n2), i.e. |n1 - n2| sqrt(3) h / 4. At convex features it reads
// farther, never deeper. The rotorcap's profile has concave creases at z = 7.5 mm (45 degrees, |n1 - n2| = 0.765)
// and z = 35 mm (9.5 degrees); points within 0.2 mm outside its faces must read deeper than exact by more than
// 3 um only near those, within the bound, and (not suspiciously exact) by more than 10 um somewhere.
TEST(SignedDistance, ReadsDeeperOnlyAtConcaveCreasesWithinTheirBound) {
  const TriangleMesh mesh = resolve_object("rotorcap").mesh;
  const double h = 0.5e-3;
  const SignedDistanceField f = SignedDistanceField::build(mesh, h, 4e-3);
  const double bound = 2 * std::sin(3.14159265358979 / 8) * std::sqrt(3.0) * h / 4;  // 0.166 mm
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0, 1);
  double deepest = 0;
  for (int sample = 0; sample < 10000; ++sample) {
    const auto& t = mesh.faces[static_cast<std::size_t>(unit(rng) * static_cast<double>(mesh.faces.size())) %
                               mesh.faces.size()];
    const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    double u = unit(rng), v = unit(rng);
    if (u + v > 1) {
      u = 1 - u;
      v = 1 - v;
    }
    const Eigen::Vector3d p = a + u * (b - a) + v * (c - a) + 0.2e-3 * unit(rng) * (b - a).cross(c - a).normalized();
    double exact = INFINITY;
    for (const auto& q : mesh.faces)
      exact = std::min(exact, point_triangle_distance(p, mesh.vertices[q[0]], mesh.vertices[q[1]], mesh.vertices[q[2]]));
    const double error = f.distance(p) - exact;
    deepest = std::min(deepest, error);
    if (error < -3e-6) {
      const double z = p.z();
      EXPECT_LT(std::min(std::abs(z - 7.5e-3), std::abs(z - 35e-3)), 1.5e-3) << p.transpose() << " error " << error;
    }
    EXPECT_GT(error, -bound) << p.transpose();
  }
  EXPECT_LT(deepest, -10e-6);
}

// The build visits only nodes near each triangle: at every node its value must still be the brute-force least
// distance to all triangles (clamped to the band), signed. A revolved profile has tilted triangles of many sizes.
TEST(SignedDistance, NodeValuesEqualTheBruteForceDistance) {
  const TriangleMesh mesh = make_revolved({{0.004, 0}, {0.012, 0.003}, {0.009, 0.011}, {0.003, 0.016}}, 20);
  const double cell = 0.5e-3, band = 2e-3;
  const SignedDistanceField f = SignedDistanceField::build(mesh, cell, band);
  std::mt19937 rng(7);
  int inside = 0, in_band = 0;
  for (int n = 0; n < 3000; ++n) {
    const Eigen::Vector3i ijk(std::uniform_int_distribution<int>(1, f.dims().x() - 3)(rng),
                              std::uniform_int_distribution<int>(1, f.dims().y() - 3)(rng),
                              std::uniform_int_distribution<int>(1, f.dims().z() - 3)(rng));
    // Nudged into the cell so the lookup's floor lands on this node.
    const Eigen::Vector3d p = f.origin() + cell * ijk.cast<double>() + Eigen::Vector3d::Constant(1e-9);
    double d = INFINITY;
    for (const auto& t : mesh.faces)
      d = std::min(d, point_triangle_distance(p, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]));
    const double value = f.distance(p);
    EXPECT_NEAR(std::abs(value), std::min(d, band), 1e-6) << p.transpose();
    inside += value < 0;
    in_band += d < band;
  }
  EXPECT_GT(inside, 50);    // the sample reaches inside,
  EXPECT_GT(in_band, 300);  // and the band
}

// Nodes are stored in bricks that repeat their shared faces: the interpolant must not jump where a lookup passes from
// one brick to the next (it is continuous, 1-Lipschitz up to the node rounding).
TEST(SignedDistance, FieldIsContinuousAcrossBricks) {
  const TriangleMesh mesh = make_revolved({{0.004, 0}, {0.012, 0.003}, {0.009, 0.011}, {0.003, 0.016}}, 20);
  const double cell = 0.5e-3, band = 2e-3;
  const SignedDistanceField f = SignedDistanceField::build(mesh, cell, band);
  const double brick = cell * SignedDistanceField::brick_cells();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  int near_surface = 0;
  for (int n = 0; n < 3000; ++n) {
    Eigen::Vector3d p = f.origin() + Eigen::Vector3d(u(rng) * 0.024 + 0.002, u(rng) * 0.024 + 0.002, u(rng) * 0.016 + 0.002);
    const int axis = n % 3;
    p[axis] = f.origin()[axis] + brick * std::round((p[axis] - f.origin()[axis]) / brick);  // on a brick face
    Eigen::Vector3d below = p, above = p;
    below[axis] -= 1e-9;
    above[axis] += 1e-9;
    const double a = f.distance(below), b = f.distance(above);
    EXPECT_NEAR(a, b, 1e-8) << p.transpose() << " axis " << axis;
    near_surface += std::abs(a) < band;
  }
  EXPECT_GT(near_surface, 300);  // the faces crossed run through the band, where the values vary
}

TEST(SignedDistance, SharedFieldsAreBuiltOncePerMeshAndSpacing) {
  const TriangleMesh box = make_box({0.01, 0.02, 0.01});
  const auto a = SignedDistanceField::shared(box, 0.5e-3, 2e-3);
  const TriangleMesh copy = box;
  EXPECT_EQ(SignedDistanceField::shared(copy, 0.5e-3, 2e-3).get(), a.get());  // equal content, same field
  EXPECT_NE(SignedDistanceField::shared(box, 1e-3, 2e-3).get(), a.get());
  TriangleMesh moved = box;
  moved.vertices[0].x() += 1e-4;
  EXPECT_NE(SignedDistanceField::shared(moved, 0.5e-3, 2e-3).get(), a.get());
  // The cached field is the built one.
  const SignedDistanceField built = SignedDistanceField::build(box, 0.5e-3, 2e-3);
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.004, 0.0, 0.0), Eigen::Vector3d(0.0051, 0.009, -0.003)})
    EXPECT_EQ(a->distance(p), built.distance(p));
}


// Memory is bounded by design: past about 118 mm the spacing grows so the grid stays within kMaxNodes, and the field
// of the largest supported part (a 0.5 m cube) is still a signed distance: exact on its flat faces, -band inside.
TEST(SignedDistance, TheSpacingGrowsWithThePartSoTheGridStaysBounded) {
  EXPECT_EQ(SignedDistanceField::fitted_cell(Eigen::Vector3d(0.045, 0.045, 0.115), 0.5e-3), 0.5e-3);  // the rotorcap
  EXPECT_EQ(SignedDistanceField::fitted_cell(Eigen::Vector3d(0.1, 0.1, 0.1), 0.5e-3), 0.5e-3);
  for (const double size : {0.2, 0.5, 1.0, 50.0}) {
    const Eigen::Vector3d box = Eigen::Vector3d::Constant(size);
    const double cell = SignedDistanceField::fitted_cell(box, 0.5e-3);
    EXPECT_LE(SignedDistanceField::grid_nodes(box, cell, SignedDistanceField::contact_band(cell)),
              SignedDistanceField::kMaxNodes) << size;
    // The least such spacing, to within its 2^(1/16) step: a step finer does not fit.
    const double finer = cell / 1.0442737824274138;
    EXPECT_GT(SignedDistanceField::grid_nodes(box, finer, SignedDistanceField::contact_band(finer)),
              SignedDistanceField::kMaxNodes) << size;
  }
  const TriangleMesh cube = make_box(Eigen::Vector3d::Constant(0.5));  // centred on the origin
  const double cell = SignedDistanceField::fitted_cell(Eigen::Vector3d::Constant(0.5), 0.5e-3);
  EXPECT_NEAR(cell, 2.1e-3, 0.1e-3);
  const double band = SignedDistanceField::contact_band(cell);
  const SignedDistanceField f = SignedDistanceField::build(cube, cell, band);
  EXPECT_LT(f.bytes(), std::size_t{64} << 20);  // stored near the surface only
  EXPECT_NEAR(f.distance(Eigen::Vector3d(0.25 - 1e-3, 0.013, -0.071)), -1e-3, 1e-6);
  EXPECT_NEAR(f.distance(Eigen::Vector3d(0.013, 0.25 + 2e-3, 0.1)), 2e-3, 1e-6);
  EXPECT_NEAR(f.distance(Eigen::Vector3d::Zero()), -band, 1e-6);
}

}  // namespace
}  // namespace glab
