#include "geometry/collision.hpp"

#include <fcl/fcl.h>

#include <algorithm>

namespace glab {

struct CollisionShape::Impl {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
};

CollisionShape::CollisionShape(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
CollisionShape::~CollisionShape() = default;
CollisionShape::CollisionShape(CollisionShape&&) noexcept = default;
CollisionShape& CollisionShape::operator=(CollisionShape&&) noexcept = default;

CollisionShape CollisionShape::from_mesh(const TriangleMesh& mesh) {
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> points(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> tris;
  tris.reserve(mesh.faces.size());
  for (const auto& f : mesh.faces)
    tris.emplace_back(static_cast<std::size_t>(f[0]), static_cast<std::size_t>(f[1]), static_cast<std::size_t>(f[2]));
  model->beginModel(static_cast<int>(tris.size()), static_cast<int>(points.size()));
  model->addSubModel(points, tris);
  model->endModel();
  model->computeLocalAABB();
  auto impl = std::make_unique<Impl>();
  impl->geometry = model;
  return CollisionShape(std::move(impl));
}

CollisionShape CollisionShape::box(const Eigen::Vector3d& size) {
  auto impl = std::make_unique<Impl>();
  impl->geometry = std::make_shared<fcl::Boxd>(size.x(), size.y(), size.z());
  return CollisionShape(std::move(impl));
}

// The geometry-level queries: a CollisionObject would recompute the shape's bounding box over all its vertices at
// each construction (about a third of these queries' cost), and write it into the shape shared across threads.
bool collide(const CollisionShape& a, const Eigen::Isometry3d& X_WA, const CollisionShape& b,
             const Eigen::Isometry3d& X_WB) {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(a.impl().geometry.get(), fcl::Transform3d(X_WA.matrix()), b.impl().geometry.get(),
               fcl::Transform3d(X_WB.matrix()), request, result);
  return result.isCollision();
}

double distance(const CollisionShape& a, const Eigen::Isometry3d& X_WA, const CollisionShape& b,
                const Eigen::Isometry3d& X_WB) {
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  fcl::distance(a.impl().geometry.get(), fcl::Transform3d(X_WA.matrix()), b.impl().geometry.get(),
                fcl::Transform3d(X_WB.matrix()), request, result);
  return std::max(0.0, result.min_distance);  // FCL reports -1 (or a depth) for intersecting shapes
}

}  // namespace glab
