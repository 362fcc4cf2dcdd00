#include "geometry/mesh_repair.hpp"

#include <gtest/gtest.h>

#include "geometry/mass_properties.hpp"
#include "geometry/shapes.hpp"

namespace glab {
namespace {

// Triangle soup: every face with its own three vertices, as STL stores it.
TriangleMesh soup(const TriangleMesh& m) {
  TriangleMesh s;
  for (const auto& f : m.faces) {
    const int base = static_cast<int>(s.vertices.size());
    for (int v : f) s.vertices.push_back(m.vertices[v]);
    s.faces.push_back({base, base + 1, base + 2});
  }
  return s;
}

TEST(MeshRepair, WeldsTriangleSoupIntoAClosedBox) {
  RepairReport r;
  const TriangleMesh m = repair_mesh(soup(make_box({1, 2, 3})), {}, r);
  EXPECT_TRUE(r.closed);
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_EQ(r.vertices_merged, 36u - 8u);
  EXPECT_NEAR(signed_volume(m), 6.0, 1e-12);
  EXPECT_TRUE(r.warnings.empty());
}

TEST(MeshRepair, InsideOutMeshIsTurnedOutward) {
  TriangleMesh box = make_box({1, 2, 3});
  box.flip_orientation();
  RepairReport r;
  const TriangleMesh m = repair_mesh(box, {}, r);
  EXPECT_EQ(r.shells_turned_outward, 1u);
  EXPECT_NEAR(signed_volume(m), 6.0, 1e-12);
}

TEST(MeshRepair, SingleFlippedFaceIsReoriented) {
  TriangleMesh box = make_box({1, 1, 1});
  std::swap(box.faces[3][1], box.faces[3][2]);
  RepairReport r;
  const TriangleMesh m = repair_mesh(box, {}, r);
  EXPECT_EQ(r.faces_reoriented, 1u);
  EXPECT_TRUE(r.closed);
  EXPECT_NEAR(signed_volume(m), 1.0, 1e-12);
}

TEST(MeshRepair, CavityShellStaysInward) {
  // A hollow cube: outer 2 m, inner 1 m cavity. Volume 8 - 1, whichever way the file had the inner shell.
  TriangleMesh hollow = make_box({2, 2, 2});
  TriangleMesh inner = make_box({1, 1, 1});  // outward: the wrong way for a cavity
  hollow.append(inner);
  RepairReport r;
  const TriangleMesh m = repair_mesh(hollow, {}, r);
  EXPECT_EQ(r.shells, 2u);
  EXPECT_NEAR(signed_volume(m), 7.0, 1e-12);
}

TEST(MeshRepair, MissingFacesAreCappedToTheExactVolume) {
  TriangleMesh box = make_box({1, 2, 3});
  box.faces.erase(box.faces.begin() + 4, box.faces.begin() + 6);  // one whole side: a 4-edge hole
  RepairReport r;
  const TriangleMesh m = repair_mesh(box, {}, r);
  EXPECT_EQ(r.open_edges_found, 4u);
  EXPECT_EQ(r.holes_filled, 1u);
  EXPECT_TRUE(r.closed);
  EXPECT_NEAR(signed_volume(m), 6.0, 1e-12);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("repaired: now closed"), std::string::npos);
}

TEST(MeshRepair, OpenMeshWithoutFillingIsReportedNotClosed) {
  TriangleMesh box = make_box({1, 1, 1});
  box.faces.pop_back();
  RepairOptions options;
  options.fill_holes = false;
  RepairReport r;
  repair_mesh(box, options, r);
  EXPECT_FALSE(r.closed);
  EXPECT_EQ(r.final_edges.boundary_edges, 3u);
  ASSERT_EQ(r.warnings.size(), 2u);
  EXPECT_NE(r.warnings[1].find("approximate"), std::string::npos);
}

TEST(MeshRepair, ZeroAreaAndDuplicateFacesAreDropped) {
  TriangleMesh box = make_box({1, 1, 1});
  box.vertices.push_back({0.5, 0.5, 0.5});
  box.vertices.push_back({0.5, 0.5, 0.5 + 1e-20});  // welds onto the previous one
  box.faces.push_back({0, 8, 9});                    // zero area after welding
  box.faces.push_back(box.faces[0]);                 // exact repeat
  RepairReport r;
  const TriangleMesh m = repair_mesh(box, {}, r);
  EXPECT_EQ(r.degenerate_faces_dropped, 1u);
  EXPECT_EQ(r.duplicate_faces_dropped, 1u);
  EXPECT_TRUE(r.closed);
  EXPECT_NEAR(signed_volume(m), 1.0, 1e-12);
}

TEST(MeshRepair, PartsTouchingAlongAnEdgeAreWatertightButNotManifold) {
  TriangleMesh two = make_box({1, 1, 1});
  Eigen::Affine3d X = Eigen::Affine3d::Identity();
  X.translation() << 1, 1, 0;  // the second cube shares one vertical edge with the first
  two.append(transformed(make_box({1, 1, 1}), X));
  RepairReport r;
  const TriangleMesh m = repair_mesh(two, {}, r);
  EXPECT_EQ(r.final_edges.nonmanifold_edges, 1u);
  EXPECT_TRUE(r.closed);
  EXPECT_FALSE(r.manifold);
  EXPECT_NEAR(signed_volume(m), 2.0, 1e-12);
  EXPECT_EQ(r.overlapping_shell_pairs, 0u);  // touching is not crossing
  ASSERT_EQ(r.warnings.size(), 1u);          // not also "not watertight": it is
  EXPECT_NE(r.warnings.back().find("not a 2-manifold"), std::string::npos);
}

// Two closed unit cubes overlapping by half (as one STL): each shell has vertices inside the other, so neither is a
// cavity. Before, the one whose first vertex lay in the other was turned inward: volume 0, centroid at 1e17.
TEST(MeshRepair, CrossingShellsAreEachOutwardAndReported) {
  for (const bool flipped : {false, true}) {
    TriangleMesh two = make_box({1, 1, 1});
    Eigen::Affine3d X = Eigen::Affine3d::Identity();
    X.translation() << 0.5, 0.25, 0.125;
    TriangleMesh second = transformed(make_box({1, 1, 1}), X);
    if (flipped) second.flip_orientation();
    two.append(second);
    RepairReport r;
    const TriangleMesh m = repair_mesh(two, {}, r);
    EXPECT_EQ(r.shells, 2u);
    EXPECT_EQ(r.overlapping_shell_pairs, 1u);
    EXPECT_NEAR(signed_volume(m), 2.0, 1e-12);  // each outward: the sum, which the warning says is not the union
    ASSERT_FALSE(r.warnings.empty());
    EXPECT_NE(r.warnings.back().find("1 pairs of shells cross each other"), std::string::npos);
  }
}

// A cube in a cube in a cube: depths 0, 1, 2, whatever the file's windings: 27 - 8 + 1.
TEST(MeshRepair, NestedShellsAlternateSolidAndCavity) {
  TriangleMesh m = make_box({3, 3, 3});
  TriangleMesh mid = make_box({2, 2, 2});
  mid.flip_orientation();
  m.append(mid);
  m.append(make_box({1, 1, 1}));
  RepairReport r;
  const TriangleMesh out = repair_mesh(m, {}, r);
  EXPECT_EQ(r.shells, 3u);
  EXPECT_EQ(r.overlapping_shell_pairs, 0u);
  EXPECT_NEAR(signed_volume(out), 27.0 - 8.0 + 1.0, 1e-12);
}

TEST(MeshRepair, TJunctionCrackIsSplitClosed) {
  // Two unit squares side by side on top of a 2 x 1 x 1 box, where the other side meshes the long edge in one piece:
  // the middle top vertex lies on the bottom-side edge of its neighbour's triangle.
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}, {0, 0, 1}, {2, 0, 1}, {2, 1, 1}, {0, 1, 1},
                {1, 0, 1}, {1, 1, 1}};
  m.faces = {{0, 2, 1}, {0, 3, 2},                         // bottom
             {4, 8, 9}, {4, 9, 7}, {8, 5, 6}, {8, 6, 9},   // top, in two squares
             {0, 1, 5}, {0, 5, 4},                         // front y = 0: edge 4-5 has 8 on it
             {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6},   // right, back: edge 6-7 has 9 on it
             {3, 0, 4}, {3, 4, 7}};
  RepairReport r;
  const TriangleMesh out = repair_mesh(m, {}, r);
  EXPECT_EQ(r.tjunctions_split, 2u);
  EXPECT_EQ(r.holes_filled, 0u);
  EXPECT_TRUE(r.closed);
  EXPECT_NEAR(signed_volume(out), 2.0, 1e-12);
}

}  // namespace
}  // namespace glab
