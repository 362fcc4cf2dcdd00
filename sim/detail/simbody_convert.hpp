// Internal to sim: Eigen <-> SimTK conversions, element by element (the same bits both ways), and a mesh's mass
// properties as Simbody's.
#pragma once

#include <Simbody.h>

#include <Eigen/Geometry>

#include "geometry/mass_properties.hpp"

namespace glab {

inline SimTK::Vec3 to_simtk(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
inline Eigen::Vector3d to_eigen(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }

inline SimTK::Rotation to_simtk(const Eigen::Matrix3d& R) {
  SimTK::Mat33 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = R(i, j);
  return SimTK::Rotation(m, true);
}

// Element by element: an Eigen block bound to a temporary here trips GCC 12's -Wmaybe-uninitialized under ASan.
inline SimTK::Transform to_simtk(const Eigen::Isometry3d& X) {
  SimTK::Mat33 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = X.matrix()(i, j);
  return {SimTK::Rotation(m, true), SimTK::Vec3(X.matrix()(0, 3), X.matrix()(1, 3), X.matrix()(2, 3))};
}

inline Eigen::Matrix3d to_eigen(const SimTK::Mat33& m) {
  Eigen::Matrix3d out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out(i, j) = m(i, j);
  return out;
}

inline Eigen::Isometry3d to_eigen(const SimTK::Transform& X) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = to_eigen(X.R().asMat33());
  out.translation() = to_eigen(X.p());
  return out;
}

// A mesh's mass properties (`compute_mass_properties`) at `mass`, about the body origin, as Simbody's.
inline SimTK::MassProperties to_simtk(const MassProperties& mp, double mass) {
  const Eigen::Matrix3d I = mp.inertia_for_mass(mass);  // about the centroid
  const SimTK::Inertia I_c(SimTK::Mat33(I(0, 0), I(0, 1), I(0, 2), I(1, 0), I(1, 1), I(1, 2), I(2, 0), I(2, 1), I(2, 2)));
  const SimTK::Vec3 c = to_simtk(mp.centroid);
  return SimTK::MassProperties(mass, c, I_c.shiftFromMassCenter(c, mass));
}

}  // namespace glab
