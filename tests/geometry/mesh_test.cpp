#include "geometry/mesh.hpp"

#include <gtest/gtest.h>

#include "geometry/mass_properties.hpp"
#include "geometry/shapes.hpp"

namespace glab {
namespace {

TriangleMesh tetrahedron() {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

TEST(Mesh, TetrahedronIsClosedWithSixEdges) {
  const EdgeCounts e = count_edges(tetrahedron());
  EXPECT_EQ(e.edges, 6u);
  EXPECT_TRUE(e.closed_manifold());
}

TEST(Mesh, CountsOpenAndMisorientedEdges) {
  TriangleMesh m = tetrahedron();
  m.faces.pop_back();
  EXPECT_EQ(count_edges(m).boundary_edges, 3u);
  m = tetrahedron();
  std::swap(m.faces[0][1], m.faces[0][2]);
  EXPECT_EQ(count_edges(m).misoriented_edges, 3u);
}

TEST(Mesh, MirrorKeepsTheSolidOutward) {
  const TriangleMesh box = make_box({1, 2, 3});
  const TriangleMesh mirrored = transformed(box, Eigen::Affine3d(Eigen::Scaling(-1.0, 1.0, 1.0)));
  EXPECT_NEAR(signed_volume(mirrored), 6.0, 1e-12);
  EXPECT_TRUE(count_edges(mirrored).closed_manifold());
}

TEST(Mesh, AreaOfUnitCube) { EXPECT_NEAR(make_box({1, 1, 1}).surface_area(), 6.0, 1e-12); }

}  // namespace
}  // namespace glab
