// Contact geometry and materials for grasp simulation (no Simbody here: see detail/contact_forces.hpp).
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

struct ContactMaterial {
  double stiffness = 1e9;    // k, N/m^3 (pressure per metre of depth)
  double stiffening = 2e-3;  // d0, m: the law is k w d (1 + d/d0), so few points carrying a load (an edge) stiffen
  double dissipation = 1.0;  // c, s/m; the damping it adds grows with force: c f_n h / m_finger must stay well below 2
  double friction = 0.5;     // mu
  double bristle_stiffness = 2e8;  // N/m^3 (tangential pressure per metre of stretch)
  double bristle_damping = 1.5e5;  // N s/m^3: damps a held object's ringing (about 0.3 of critical) yet c h / m << 2
};

// One contact point at the end of a step, for records and wrench spaces.
struct ContactSample {
  int pair = -1;
  int body = -1, other = -1;          // the force acts on `body`, from `other` (kTable: the table)
  Eigen::Vector3d point_W, normal_W;  // normal from `other` into `body`
  Eigen::Vector3d force_W;            // on `body`
};

}  // namespace glab
