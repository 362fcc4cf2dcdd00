// A along a real landscape slice (sim/pose_models.hpp, LocalAlignment, through a whole run): the paper's Fig. 15c,
// the standard finger's length from the side, 110-190 mm at n = 500, where the families' own A had disjoint
// neighbours while S stayed put (docs/indices.md, "the local family"). Neighbouring points may have disjoint A
// intervals only where their S intervals are disjoint too, or their poses differ (runner/continuity.hpp, the check
// `gripperlab continuity` makes of any run). Label `statistics`: 4,500 simulated grasps, a few minutes on 2 cores in
// Release.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "../test_support.hpp"
#include "results/results_db.hpp"
#include "runner/batch.hpp"
#include "runner/continuity.hpp"
#include "runner/experiment.hpp"

namespace glab {
namespace {

TEST(PoseModelsSlice, NeighbouringLengthsOfFig15cHaveNoJumpInA) {
  const auto dir = test::temp_dir();
  const std::string src = GRIPPERLAB_SOURCE_DIR;
  // experiments/fig15.yaml's fig15c, from 110 mm: the same seed, task and design, so the same grasps.
  std::ofstream(dir / "e.yaml") << "name: continuity\nseed: 1\ngrasps: 500\nweights: S=1,R=1,C=1,W=1,A=1,V=1,zeta=1\n"
                                   "stress_limit: 25e6\nobjects: {rotorcap: {object: rotorcap}}\n"
                                   "tasks: {side: {task: " << src
                                << "/experiments/tasks/rotor-side.yaml, scene: rotor}}\n"
                                   "designs: {a-standard: {file: " << src << "/experiments/designs/a-standard.yaml}}\n"
                                   "studies:\n  - {name: fig15c, kind: slice, tasks: [side], designs: [a-standard], "
                                   "param: length, from: 0.11, to: 0.19, steps: 9}\n";
  BatchOptions o;
  o.out = dir / "out";
  o.threads = 0;
  o.progress = false;
  run_batch(load_experiment(dir / "e.yaml"), o);
  const ResultsDb db(results_path(o.out), true);
  const std::vector<NeighbourPair> pairs = slice_continuity(db, "continuity");
  ASSERT_EQ(pairs.size(), 8u);  // 9 lengths
  std::printf("%s", continuity_text(pairs, ContinuityOptions{}, true).c_str());
  for (const NeighbourPair& p : pairs) {
    EXPECT_EQ(p.axis, "length");
    EXPECT_LT(p.from.at("length").get<double>(), p.to.at("length").get<double>());
    EXPECT_FALSE(p.jump()) << "A jumps from " << p.a_from.value << " [" << p.a_from.low << ", " << p.a_from.high
                           << "] at " << p.from.dump() << " to " << p.a_to.value << " [" << p.a_to.low << ", "
                           << p.a_to.high << "] at " << p.to.dump() << " while S goes from " << p.s_from.value
                           << " to " << p.s_to.value << " and the poses' p-value is " << p.poses.p_value;
  }
}

}  // namespace
}  // namespace glab
