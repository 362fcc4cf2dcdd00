// A finger's mount: the plate that bolts the printed finger to the gripper's jaw, merged with the finger into one
// printable solid.
//
// In the finger frame F (finger.hpp: x from the base, x = 0, to the tip; y across the grasping face; z through the
// finger's width, the face at z = 0): the plate fills x from -thickness to 0 over its footprint in (y, z), centred
// at `centre`; its back face (x = -thickness) sits on the jaw. Each hole runs along x through the plate, with an
// optional counterbore for the bolt's head from the finger's side (x = 0). An optional locating step stands out of
// the plate's back face into the jaw's slot. The finger's base section, at x = 0, is where it meets the mount: the
// stress index is taken there and along the finger as before; the volume index counts the mount, as print time does.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <nlohmann/json.hpp>
#include <vector>

#include "geometry/finger.hpp"
#include "geometry/mesh.hpp"

namespace glab {

struct FingerMount {
  double thickness = 0;                                 // m; 0: no mount
  Eigen::Vector2d footprint = Eigen::Vector2d::Zero();  // m, along y and z
  // m, in (y, z) of F; NaN: under the finger's base, (0, width / 2)
  Eigen::Vector2d centre = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  double hole_diameter = 0;                   // m, the clearance the bolt passes
  std::vector<Eigen::Vector2d> holes;         // m, hole centres from the plate's centre, (y, z)
  double counterbore_diameter = 0, counterbore_depth = 0;  // m; 0: none
  double step_height = 0;                     // m out of the back face; 0: none
  Eigen::Vector2d step_footprint = Eigen::Vector2d::Zero();  // m, centred on the plate

  bool present() const { return thickness > 0; }
  Eigen::Vector2d centre_for(const FingerDesign& d) const;
};

// As the results database keeps it with a cell's fingers, in metres; the centre null when it is the default (NaN).
// mount_from_json throws nlohmann::json::exception for a damaged one (a missing field, a wrong type).
nlohmann::json mount_to_json(const FingerMount& mount);
FingerMount mount_from_json(const nlohmann::json& j);

// Throws InputError naming the field, the value and the rule: sizes positive; holes, counterbores and the step
// inside the plate with 1 mm of wall; a counterbore wider than its hole and shallower than the plate; each hole clear
// of the finger's base (the bolt must pass it).
void validate(const FingerMount& mount, const FingerDesign& design);

// The finger and its mount as one closed, outward, self-intersection-free solid in F (CGAL booleans); the bare
// finger when the mount is absent.
TriangleMesh make_mounted_finger(const FingerDesign& design, const FingerMount& mount,
                                 const FingerMeshOptions& options = {});

// The pair with each finger mounted (the left one the right one mirrored), placed as make_finger_pair places the
// bare fingers.
FingerPair make_mounted_pair(const FingerDesign& design, const FingerMount& mount, double opening,
                             const FingerMeshOptions& options = {});

// The mount's volume: the mounted finger's less the bare finger's (m^3), 0 without a mount.
double mount_volume(const FingerDesign& design, const FingerMount& mount, const FingerMeshOptions& options = {});

// Holes are 32-sided prisms circumscribing the nominal circle: the bolt's diameter fits at every angle.
inline constexpr int kHoleSegments = 32;

}  // namespace glab
