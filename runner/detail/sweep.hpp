// Internal to runner: a design's success space under offsets of one nominal grasp (paper Section 5.5, Table 2,
// Figs. 19 and 22). Offsets are applied in the grasp frame G: x (the closing axis), y, z (the approach), and the
// rotations the paper names roll (about z) and yaw (about x), over each axis's range and step; two axes make a grid.
// Each grasp is classified as the paper does:
//   aligned     success with the object in the design's aligned pose: the pose model (sim/quality_indices.hpp)
//               the nominal grasp's outcome belongs to, or the largest one when the nominal grasp failed;
//   misaligned  success, but the object held in another pose;
//   otherwise   the failure mode (missed, dropped, slipped, collision, interference, unstable).
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "runner/context.hpp"
#include "runner/experiment.hpp"
#include "sim/grasp_batch.hpp"

namespace glab {

// "NAME:FROM:TO:STEP"; throws InputError naming the text and the rule (the caller adds where it came from).
OffsetAxis parse_offset_axis(const std::string& text);

struct SweepResult {
  std::vector<std::vector<double>> offsets;  // per swept grasp, the offset values (m, degrees)
  std::vector<GraspRecord> records;          // [0] the nominal grasp, then one per offset
  std::vector<std::string> classes;          // per record
  std::map<std::string, std::size_t> counts; // per class, over the offset grasps
  std::vector<RepresentativeGrasp> representatives;  // the first record of each outcome, with its keyframes
};

// A one-axis sweep's transition (the paper's Table 2 measures where it falls on the real robot): going up from the
// offset nearest zero, the first swept grasp that is not an aligned success. Empty for two axes, or when every
// grasp from there up is aligned.
struct SweepTransition {
  double offset = 0;  // m, or degrees for roll and yaw
  std::string cls, outcome, end_reason;
};
std::optional<SweepTransition> first_not_aligned(const SweepResult& r);

SweepResult run_sweep(const LoadedContext& ctx, const std::vector<OffsetAxis>& axes, int threads,
                      const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace glab
