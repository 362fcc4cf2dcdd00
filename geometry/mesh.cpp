#include "geometry/mesh.hpp"

#include <algorithm>
#include <unordered_map>

namespace glab {

Eigen::Vector3d TriangleMesh::face_normal(std::size_t f) const {
  const auto& t = faces[f];
  const Eigen::Vector3d n = (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]);
  const double len = n.norm();
  return len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
}

double TriangleMesh::face_area(std::size_t f) const {
  const auto& t = faces[f];
  return 0.5 * (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]).norm();
}

double TriangleMesh::surface_area() const {
  double area = 0;
  for (std::size_t f = 0; f < faces.size(); ++f) area += face_area(f);
  return area;
}

Eigen::AlignedBox3d TriangleMesh::bounding_box() const {
  Eigen::AlignedBox3d box;
  for (const auto& v : vertices) box.extend(v);
  return box;
}

void TriangleMesh::append(const TriangleMesh& other) {
  const int offset = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (auto t : other.faces) faces.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

void TriangleMesh::flip_orientation() {
  for (auto& t : faces) std::swap(t[1], t[2]);
}

TriangleMesh transformed(const TriangleMesh& mesh_A, const Eigen::Affine3d& X_BA) {
  TriangleMesh mesh_B = mesh_A;
  for (auto& v : mesh_B.vertices) v = X_BA * v;
  if (X_BA.linear().determinant() < 0) mesh_B.flip_orientation();
  return mesh_B;
}

EdgeCounts count_edges(const TriangleMesh& mesh) {
  struct Uses {
    int forward = 0;   // traversed low -> high vertex index
    int backward = 0;  // traversed high -> low
  };
  std::unordered_map<std::uint64_t, Uses> edges;
  edges.reserve(mesh.faces.size() * 2);
  for (const auto& t : mesh.faces) {
    for (int i = 0; i < 3; ++i) {
      const int a = t[i], b = t[(i + 1) % 3];
      const auto lo = static_cast<std::uint64_t>(std::min(a, b)), hi = static_cast<std::uint64_t>(std::max(a, b));
      auto& uses = edges[(lo << 32) | hi];
      (a < b ? uses.forward : uses.backward)++;
    }
  }
  EdgeCounts counts;
  counts.edges = edges.size();
  for (const auto& [key, uses] : edges) {
    const int total = uses.forward + uses.backward;
    if (uses.forward != uses.backward) ++counts.unbalanced_edges;
    if (total == 1) ++counts.boundary_edges;
    else if (total > 2) ++counts.nonmanifold_edges;
    else if (uses.forward != 1) ++counts.misoriented_edges;
  }
  return counts;
}

}  // namespace glab
