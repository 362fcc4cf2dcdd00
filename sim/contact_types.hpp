// Contact geometry and materials for grasp simulation (no Simbody here: see detail/contact_forces.hpp).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "geometry/mesh.hpp"
#include "geometry/signed_distance.hpp"

namespace glab {

struct ContactGeometry {
  std::vector<Eigen::Vector3d> points;  // body frame
  double point_area = 0;                // m^2 per point
  std::shared_ptr<const SignedDistanceField> field;  // null: only its points are tested
  // Sample points about `spacing` apart (a low-discrepancy sequence over the area) and a field of cell `cell`.
  static ContactGeometry make(const TriangleMesh& mesh, double spacing, double cell, bool with_field = true);
};

struct ContactMaterial {
  double stiffness = 1e9;    // k, N/m^3 (pressure per metre of depth)
  double dissipation = 1.0;  // c, s/m; the damping it adds grows with force: c f_n h / m_finger must stay well below 2
  double friction = 0.5;     // mu
  double bristle_stiffness = 2e8;  // N/m^3 (tangential pressure per metre of stretch)
  double bristle_damping = 2e3;    // N s/m^3
};

// One contact point at the end of a step, for records and wrench spaces.
struct ContactSample {
  int pair = -1;
  int body = -1, other = -1;          // the force acts on `body`, from `other` (kHalfSpace: the table)
  Eigen::Vector3d point_W, normal_W;  // normal from `other` into `body`
  Eigen::Vector3d force_W;            // on `body`
};

}  // namespace glab
