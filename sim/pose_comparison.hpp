// Whether two sets of grasps' poses (the object in the gripper frame before and after each grasp) come from one
// distribution: two-sample energy tests (Szekely and Rizzo 2004) with permutation p-values. Neighbouring designs of a
// slice whose A intervals are disjoint are a jump of A only when their poses do not differ beyond chance
// (runner/continuity.hpp; docs/indices.md, "Continuity along a slice").
//
// The poses are compared block by block, each block's own energy test on the same relabellings: the position's
// three coordinates in the gripper frame, each in units of the alignment kernel's position width, and the
// orientation, its rotation matrix's entries in units of sqrt(2) times the kernel's angle width (so the distance of
// two orientations is about the angle between them in kernel widths: the chordal distance 2 sqrt(2) sin(theta / 2)
// over sqrt(2) times the width). A block at a time, because the poses of a real slice spread over tens of widths
// along the finger and all the way round the object's axis: in one 12-D distance those spreads drown a change of a
// few widths across the finger, where the grasps differ. With the poses before the grasp, their four blocks and the
// four of each grasp's move (p_after - p_before and R_after R_before^T, in the gripper frame) are tested too: A is
// a function of how the grasp moved each pose, which the poses' own distributions need not show. The blocks are
// combined by Westfall and Young's min-p: the smallest block p-value, against the smallest of every relabelling
// (each block's p-value of a relabelling is its statistic's rank among all the labellings'). That is exact for any
// dependence between the blocks, so the test rejects at level alpha no more than alpha of the time, and it needs no
// more relabellings than one block does (Bonferroni's would need blocks / alpha).
//
// Each block's E = 2/(n m) sum_ij |a_i - b_j| - 1/n^2 sum_ij |a_i - a_j| - 1/m^2 sum_ij |b_i - b_j| (Euclidean
// distances, so E is 0 exactly when the block's two distributions are one), T = n m / (n + m) E, and its p-value
// is the share of relabellings of the pooled grasps (the first n as `a`) whose T is at least the observed one,
// counting the observed labelling: (1 + #{T* >= T}) / (1 + permutations).
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/pose_models.hpp"

namespace glab {

struct PoseComparisonSettings {
  int permutations = 999;      // relabellings; the smallest p-value is 1 / (1 + permutations)
  std::size_t max_poses = 400;  // a larger sample is thinned to every k-th grasp (k = ceil(n / max_poses)), in order
  std::uint64_t seed = 1;       // the relabellings' generator
};

// The grasps of one design: `after` always, `before` either empty or one per `after` (then its blocks and the moves'
// are tested too).
struct GraspPoses {
  std::vector<Eigen::Isometry3d> before, after;
};

struct PoseBlockTest {
  std::string name;    // "after x", "after y", "after z", "after orientation", "before x", ..., "move x", ...
  double statistic = 0;  // T, in kernel widths
  double p_value = 1;    // this block's own
};

struct PoseComparison {
  std::vector<PoseBlockTest> blocks;  // empty when either sample is empty
  double p_value = 1;                 // the blocks' min-p; 1 when either sample is empty
  std::size_t poses_a = 0, poses_b = 0;  // the grasps compared, after thinning
  const PoseBlockTest* smallest() const;  // the block with the smallest p-value, or null
};

// The kernel's widths are `kernel.position_tolerance` and `kernel.angle_tolerance`.
PoseComparison compare_pose_samples(const GraspPoses& a, const GraspPoses& b, const AlignmentSettings& kernel,
                                    const PoseComparisonSettings& s = {});

}  // namespace glab
