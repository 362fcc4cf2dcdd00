// Internal to sim: a body's contact geometry, its surface sample points and signed distance field.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "geometry/mesh.hpp"
#include "geometry/signed_distance.hpp"

namespace glab {

struct ContactGeometry {
  // Points come in small spatial clusters, stored one after another, so a skin rebuild can cull a whole cluster
  // with one sphere test.
  struct Cluster {
    Eigen::Vector3d centre;
    double radius;
    int begin, end;  // indices into `points`
  };
  std::vector<Eigen::Vector3d> points;  // body frame
  std::vector<Cluster> clusters;
  double point_area = 0;                // m^2 per point
  std::shared_ptr<const SignedDistanceField> field;  // null: only its points are tested
  Eigen::Vector3d bound_centre = Eigen::Vector3d::Zero();  // a sphere holding the points: the pair broad phase
  double bound_radius = 0;
  Eigen::Vector3d box_min = Eigen::Vector3d::Zero(), box_max = Eigen::Vector3d::Zero();  // the mesh's bounding box
  // Sample points about `spacing` apart (a low-discrepancy sequence over the area) and a field of cell `cell`.
  static ContactGeometry make(const TriangleMesh& mesh, double spacing, double cell, bool with_field = true);
};

}  // namespace glab
