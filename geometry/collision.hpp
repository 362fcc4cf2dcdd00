// Collision queries between rigid meshes and boxes (FCL). A shape is built once and posed per query.
#pragma once

#include <Eigen/Geometry>
#include <memory>

#include "geometry/mesh.hpp"

namespace glab {

class CollisionShape {
 public:
  static CollisionShape from_mesh(const TriangleMesh& mesh);  // copies the mesh into a bounding-volume hierarchy
  static CollisionShape box(const Eigen::Vector3d& size);      // centred on its frame's origin
  ~CollisionShape();
  CollisionShape(CollisionShape&&) noexcept;
  CollisionShape& operator=(CollisionShape&&) noexcept;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  explicit CollisionShape(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Whether shape A at X_WA and shape B at X_WB intersect. Mesh against mesh tests surfaces: a mesh wholly inside
// another does not count. Thread-safe.
bool collide(const CollisionShape& a, const Eigen::Isometry3d& X_WA, const CollisionShape& b,
             const Eigen::Isometry3d& X_WB);

// The least distance between the surfaces of A at X_WA and B at X_WB (m); 0 when they intersect. Thread-safe.
double distance(const CollisionShape& a, const Eigen::Isometry3d& X_WA, const CollisionShape& b,
                const Eigen::Isometry3d& X_WB);

}  // namespace glab
