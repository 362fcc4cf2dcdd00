// Volume, centre of mass and inertia of a closed triangle mesh, by exact polyhedral integration (divergence theorem
// over the faces; exact for the polyhedron up to floating point).
#pragma once

#include <Eigen/Core>

#include "geometry/mesh.hpp"

namespace glab {

struct MassProperties {
  double volume = 0;                                          // m^3; negative for an inside-out mesh
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();         // m, centre of volume (= of mass, uniform density)
  Eigen::Matrix3d inertia_per_density = Eigen::Matrix3d::Zero();  // about the centroid, m^5 (multiply by kg/m^3)

  // Inertia about the centroid for a body of the given mass, kg m^2.
  Eigen::Matrix3d inertia_for_mass(double mass) const { return inertia_per_density * (mass / volume); }
};

// For a mesh that is not closed the result depends on where the holes are; callers check closedness first (the
// repair report says) and treat the numbers as an approximation otherwise.
MassProperties compute_mass_properties(const TriangleMesh& mesh);

// Just the signed volume (cheaper; same integration).
double signed_volume(const TriangleMesh& mesh);

}  // namespace glab
