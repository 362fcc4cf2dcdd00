#include "geometry/molded_finger.hpp"

#include "geometry/errors.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/mesh_boolean.hpp"

namespace glab {

CustomFingers molded_fingers(const FingerDesign& design, const TriangleMesh& object_O, const Eigen::Isometry3d& X_OG,
                             double mould_opening) {
  FingerDesign block = design;  // the plain finger: the mould replaces any cutout and chamfer
  block.cut_depth = block.cut_angle = block.cut_tilt = 0;
  block.chamfer_depth = 0;
  block.jawdist = std::min(block.jawdist, mould_opening);
  block.stroke = std::max(block.stroke, design.max_opening() - block.jawdist);
  const FingerPair at_mould = make_finger_pair(block, mould_opening);
  const Eigen::Isometry3d X_GO = X_OG.inverse();
  CustomFingers out;
  out.name = "molded";
  const TriangleMesh* blocks[2] = {&at_mould.right_F, &at_mould.left_L};
  const Eigen::Isometry3d X_Gfinger[2] = {at_mould.X_GR, at_mould.X_GL};
  TriangleMesh* results[2] = {&out.right_F, &out.left_L};
  for (int k = 0; k < 2; ++k) {
    const TriangleMesh object_F = transformed(object_O, Eigen::Affine3d((X_Gfinger[k].inverse() * X_GO).matrix()));
    *results[k] = mesh_difference(*blocks[k], object_F);
    const double before = compute_mass_properties(*blocks[k]).volume;
    const double after = compute_mass_properties(*results[k]).volume;
    if (!(after < before - 1e-9))
      throw InputError("molded finger: the object does not reach the " + std::string(k ? "left" : "right") +
                       " finger at mould opening " + std::to_string(mould_opening) + " m; nothing to mould");
  }
  return out;
}

}  // namespace glab
