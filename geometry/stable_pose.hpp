// Resting poses of an object on a horizontal table: it rests on a facet of its convex hull whose support polygon
// contains the projection of the centre of mass.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "geometry/mesh.hpp"

namespace glab {

struct RestingPose {
  Eigen::Isometry3d X_WO;  // object on the table plane z = 0, centre of mass above the world origin
  double com_height = 0;   // m, lower is more stable
  double margin = 0;       // m, distance of the centre of mass's projection inside the support polygon's edge
};

// All resting poses, most stable (lowest centre of mass) first. `centre_of_mass` in the object frame.
std::vector<RestingPose> resting_poses(const TriangleMesh& mesh_O, const Eigen::Vector3d& centre_of_mass);

}  // namespace glab
