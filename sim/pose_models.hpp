// Pose families of the alignment index A (paper eqs. 9-10): where the grasps leave the object in the gripper frame.
//
// A family (a PoseModel) is a pose, or an axis fixed in both the gripper and the object frame about which the object
// may still turn and along which it may still slide (a cylinder in a V groove). Families are the modes of the
// after-grasp poses' density at the scale of a Gaussian kernel 2 mm and 4 deg wide (position_tolerance,
// angle_tolerance):
// - RANSAC proposes seeds (a pose, or an axis through two poses) with inliers within half those widths (1 mm, 2 deg,
//   the original's tolerances);
// - mean shift moves each seed to the mode of the kernel density it climbs to, and seeds that meet are one family;
// - every pose then has a soft membership in each family and in a background of poses in no family (the kernel of a
//   family three widths away), in proportion to their shares, which EM estimates;
// - a family whose memberships sum below min_members goes.
// A family's alignment is the share of its members' scatter the grasp removed, a_j = max(0, 1 - rms_after /
// rms_before), each pose weighted by its membership, distances taken to the family in units of position_scale and
// angle_scale; A = sum_j n_j a_j / N, n_j the family's summed membership. The modes and memberships are smooth in
// the poses, so A does not jump when a pose moves a little; two families nearer than about two widths are one at
// this scale. docs/indices.md gives the reasons, and why 2 mm and 4 deg.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <vector>

namespace glab {

struct AlignmentSettings {
  double position_tolerance = 2e-3;              // m: the kernel's width in position
  double angle_tolerance = 0.06981317007977318;  // rad (4 deg): its width in angle
  double position_scale = 1e-3;                  // m counted as one unit of pose distance in a_j
  double angle_scale = 0.017453292519943295;     // rad (1 deg) counted as one unit
  std::size_t min_members = 3;                   // a family needs at least this summed membership
  int ransac_pairs = 400;                        // candidate pairs per seed
  int fit_iterations = 20;                       // mean-shift steps from the seeds
  int refit_iterations = 5;                      // mean-shift steps of a bootstrap resample, from the fitted modes
  std::uint64_t seed = 1;
  // The user's desired pose (object in the gripper frame) and the axis, in the gripper frame, about which the
  // object may turn in it (zero: no freedom). It is then the only family, and stays where it is.
  std::optional<Eigen::Isometry3d> desired_X_GO;
  Eigen::Vector3d desired_axis_G = Eigen::Vector3d::Zero();
};

struct PoseModel {
  Eigen::Vector3d axis_G = Eigen::Vector3d::UnitZ();       // in the gripper frame
  Eigen::Vector3d axis_O = Eigen::Vector3d::UnitZ();       // the same axis in the object frame
  bool free_turn = true;                                    // false: a fixed pose (no freedom about the axis)
  Eigen::Isometry3d X_GO = Eigen::Isometry3d::Identity();  // the family's centre pose (its mode)
  double share = 0;   // its share of the poses, beside the other families and the background
  double weight = 0;  // its summed membership n_j
  std::vector<std::size_t> members;  // the poses whose membership is at least one half
  double rms_before = 0, rms_after = 0, alignment = 0;
};

// The distance of pose X_GO to the model in scaled units, and whether it is within the tolerances.
double pose_model_distance(const PoseModel& model, const Eigen::Isometry3d& X_GO, const AlignmentSettings& s,
                           bool* within = nullptr);

// A fit: the families, largest first, A over them, and A's standard error by the infinitesimal jackknife (the
// spread of each pose's influence on A, the families' centres and memberships held), for A's studentised bootstrap.
struct PoseFit {
  std::vector<PoseModel> models;
  double alignment = 0;
  double standard_error = 0;
};

// The families of `after` (with the matching `before`).
PoseFit find_pose_models(const std::vector<Eigen::Isometry3d>& before, const std::vector<Eigen::Isometry3d>& after,
                         const AlignmentSettings& s);

// The families refitted to the poses counted `multiplicity[i]` times each (a bootstrap resample): mean shift from
// `fitted` for s.refit_iterations steps, then as find_pose_models.
PoseFit refit_pose_models(const std::vector<PoseModel>& fitted, const std::vector<Eigen::Isometry3d>& before,
                          const std::vector<Eigen::Isometry3d>& after, const std::vector<double>& multiplicity,
                          const AlignmentSettings& s);

// A = sum_j n_j a_j / poses.
double alignment_index(const std::vector<PoseModel>& models, double poses);

}  // namespace glab
