// Contact materials and the contact points a grasp record keeps (the model: docs/physics.md, "Contact").
#pragma once

#include <Eigen/Core>

namespace glab {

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
