// Whether A jumps along a stored slice: every pair of neighbouring points of an experiment's slices (and of its 2-D
// slices, along either axis), with their A and S intervals and a two-sample test
// (sim/pose_comparison.hpp) of their poses before and after the grasp. A pair whose A intervals are disjoint is
// explained when S's intervals are disjoint too, or when the poses differ (p-value at most `alpha`): then the grasps
// themselves changed, and A with them. A pair is unexplained, a jump of A, otherwise. A point without poses (no
// success) has no A, and its interval is not compared.
// docs/indices.md, "Continuity along a slice", has the argument and the paper's slices.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "results/results_db.hpp"
#include "sim/pose_comparison.hpp"
#include "sim/quality_indices.hpp"

namespace glab {

struct ContinuityOptions {
  double alpha = 0.01;  // the pose test's level: a p-value at most this is a change of the poses
  PoseComparisonSettings poses;
  bool every_pair = false;  // test the poses of every pair, not only of those whose A intervals are disjoint
};

struct NeighbourPair {
  std::string study, axis;  // the slice, and the parameter the two points differ in
  nlohmann::json from, to;  // the points' labels (user units, as the experiment's)
  Interval a_from, a_to, s_from, s_to;
  PoseComparison poses;
  bool a_disjoint = false, s_disjoint = false, poses_differ = false;
  bool jump() const { return a_disjoint && !s_disjoint && !poses_differ; }
};

// Every neighbouring pair of `experiment`'s slice and slice2d cells, in the cells' order and each slice's parameter
// order; points of invalid designs are left out.
std::vector<NeighbourPair> slice_continuity(const ResultsDb& db, const std::string& experiment,
                                            const ContinuityOptions& options = {});

// A line per pair with disjoint A intervals (or every pair, with `all`), then the counts.
std::string continuity_text(const std::vector<NeighbourPair>& pairs, const ContinuityOptions& options, bool all);

}  // namespace glab
