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
// angle_scale; the families' A = sum_j n_j a_j / N, n_j the family's summed membership (alignment_index: the index
// with a desired pose). Two families nearer than about two widths are one at this scale. The index itself is
// LocalAlignment's (below): the families give each pose its freedom, and A is the mean of the poses' local
// alignments, which does not jump when families split or merge. docs/indices.md gives the reasons, and why 2 mm and
// 4 deg.
#pragma once

#include <Eigen/Geometry>
#include <array>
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
  // LocalAlignment's centres: every pose up to this many, else every k-th (k = ceil(poses / max_centres)), so that
  // its cost and memory grow as poses x max_centres, not poses squared.
  std::size_t max_centres = 400;
  // A's interval is at least A +- 1.96 SE of this many random splits into halves, each half refitted (families and
  // local families) from its own poses: the bootstrap holds each pose's freedom at the sample's fit. 0: none.
  int half_splits = 40;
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

// The distance of pose X_GO to the model in scaled units.
double pose_model_distance(const PoseModel& model, const Eigen::Isometry3d& X_GO, const AlignmentSettings& s);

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

// A as the mean of every pose's local alignment, the index the quality indices report (docs/indices.md, "the local
// family"). Each pose i has a family of its own: the poses near it, each weighted by the kernel (position_tolerance,
// angle_tolerance) at its offset from pose i, with the freedom of the fitted family nearest pose i in kernel widths
// (a turn about that family's axis, or none for a pose family), or none when no family was fitted.
// a_i = max(0, 1 - rms_after / rms_before), both about the neighbours' weighted mean after the grasp (rms_after with
// W_i - 1 degrees of freedom, W_i the summed weight). Pose i counts rho_i a_i, with
// rho_i = clamp((W_i - min_members + 1) / 2, 0, 1): a pose with fewer neighbours than a family needs counts as
// unaligned, smoothly. A averages over every pose, or every k-th of many (max_centres); each centre's neighbours are
// all the poses. Every weight, mean and scatter is a smooth function of the poses, so A does not jump when the
// fitted families split, merge or swap their order: only the freedom of the poses whose nearest family changes
// changes, one pose at a time.
class LocalAlignment {
 public:
  // `families` as find_pose_models fitted them to `after`; the nearest gives each pose its freedom.
  LocalAlignment(const std::vector<PoseModel>& families, const std::vector<Eigen::Isometry3d>& before,
                 const std::vector<Eigen::Isometry3d>& after, const AlignmentSettings& s);
  struct Estimate {
    double alignment = 0;
    double standard_error = 0;  // the infinitesimal jackknife's, each pose's freedom and kernel weights held
  };
  // With pose i counted multiplicity[i] times (a bootstrap resample; all 1 for the sample itself).
  Estimate operator()(const std::vector<double>& multiplicity) const;
  std::size_t poses() const { return poses_; }

 private:
  // A neighbour k of pose i: its kernel weight, and its offsets from pose i in the frame of pose i's freedom, in
  // units of position_scale and angle_scale: after the grasp and before it (6 each; a turning family uses 4).
  struct Neighbour {
    std::size_t k = 0;
    double w = 0;
    std::array<double, 6> after{}, before{};
  };
  std::vector<std::size_t> centres_;  // the poses whose local alignments A averages
  std::vector<char> is_centre_;       // by pose
  std::vector<std::size_t> first_;    // centre c's neighbours are neighbours_[first_[c], first_[c + 1])
  std::vector<Neighbour> neighbours_;
  std::size_t poses_ = 0;
  double min_members_ = 3;
};

}  // namespace glab
