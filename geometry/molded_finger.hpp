// The "inverse of the object" baseline (paper Section 5.4, Fig. 19): each finger of a design without any cutout or
// chamfer, with the object's shape moulded into it as the object sits at a nominal grasp, the fingers closed to
// `mould_opening` (a little less than the object is wide, so the cavities grip it before the faces meet). This is
// what "mould the object into the jaw" tools produce; GripperLab's optimised cutouts are compared against it.
#pragma once

#include <Eigen/Geometry>

#include "geometry/finger.hpp"
#include "geometry/mesh.hpp"

namespace glab {

// `X_OG`: the nominal grasp (TCP in the object frame). Throws InputError when the object does not reach into the
// fingers at that opening (nothing to mould) or the boolean fails.
CustomFingers molded_fingers(const FingerDesign& design, const TriangleMesh& object_O, const Eigen::Isometry3d& X_OG,
                             double mould_opening);

}  // namespace glab
