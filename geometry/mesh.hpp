// Triangle meshes: the one geometry type every stage shares. SI units (metres) inside.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <vector>

namespace glab {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  // Counter-clockwise seen from outside, so the right-hand normal points out of the solid.
  std::vector<std::array<int, 3>> faces;

  std::size_t triangle_count() const { return faces.size(); }
  Eigen::Vector3d face_normal(std::size_t f) const;  // unit; zero for a degenerate face
  double face_area(std::size_t f) const;
  double surface_area() const;
  Eigen::AlignedBox3d bounding_box() const;

  // Appends another mesh's vertices and faces (indices shifted).
  void append(const TriangleMesh& other);
  // Reverses every face's winding: what a mirror transform or an inside-out mesh needs.
  void flip_orientation();
};

// X_BA maps points of frame A to frame B; a transform with negative determinant (a mirror) also flips the winding
// so that the result stays outward.
TriangleMesh transformed(const TriangleMesh& mesh_A, const Eigen::Affine3d& X_BA);

// Edge topology of a mesh, by vertex index.
struct EdgeCounts {
  std::size_t edges = 0;              // distinct undirected edges
  std::size_t boundary_edges = 0;     // used by one face (an open edge)
  std::size_t nonmanifold_edges = 0;  // used by more than two faces
  std::size_t misoriented_edges = 0;  // used by two faces that traverse it in the same direction
  std::size_t unbalanced_edges = 0;   // traversed more often one way than the other (includes boundary edges)
  // Watertight: every edge is traversed as often in each direction, so the surface bounds a solid and the
  // divergence theorem (volume, inertia) is exact. Parts touching along an edge (four faces on it) are watertight
  // but not a 2-manifold.
  bool watertight() const { return unbalanced_edges == 0 && edges > 0; }
  bool closed_manifold() const { return watertight() && nonmanifold_edges == 0; }
};
EdgeCounts count_edges(const TriangleMesh& mesh);

}  // namespace glab
