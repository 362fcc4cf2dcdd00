// Ray queries against one triangle mesh (Embree 3). Thread-safe once built; hits are refined in double precision.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>

#include "geometry/mesh.hpp"

namespace glab {

struct RayHit {
  double distance = 0;  // along the unit direction
  int face = -1;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // the face's outward unit normal
};

class RayCaster {
 public:
  explicit RayCaster(const TriangleMesh& mesh);  // keeps a reference: `mesh` must outlive the caster
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  // First hit along origin + t * direction for t in (t_min, t_max); direction need not be unit length.
  std::optional<RayHit> first_hit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                  double t_min = 0, double t_max = INFINITY) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  const TriangleMesh& mesh_;
};

}  // namespace glab
