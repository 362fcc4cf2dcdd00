// A along a real landscape slice (sim/pose_models.hpp, LocalAlignment, through a whole run): the paper's Fig. 15c,
// the standard finger's length from the side, 110-190 mm at n = 500, where the families' own A had disjoint
// neighbours while S stayed put (docs/indices.md, "the local family"). Neighbouring points may have disjoint A
// intervals only where their S intervals are disjoint too. Label `statistics`: 4,500 simulated grasps, a few
// minutes on 2 cores in Release.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "../test_support.hpp"
#include "results/results_db.hpp"
#include "runner/batch.hpp"
#include "runner/detail/record_json.hpp"
#include "runner/experiment.hpp"

namespace glab {
namespace {

bool disjoint(const Interval& a, const Interval& b) { return a.high < b.low || b.high < a.low; }

TEST(PoseModelsSlice, NeighbouringLengthsOfFig15cHaveOverlappingAIntervalsWhereSDoes) {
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
  struct Point {
    double length;
    Indices x;
  };
  std::vector<Point> points;
  for (const std::string& cell : db.experiment_cells("continuity"))
    for (const CellEvaluation& e : db.cell_evaluations(cell))
      points.push_back({e.label.at("length").get<double>(), indices_from_json(db.evaluation(e.evaluation)->indices)});
  ASSERT_EQ(points.size(), 9u);
  std::sort(points.begin(), points.end(), [](const Point& a, const Point& b) { return a.length < b.length; });
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Indices &a = points[i].x, &b = points[i + 1].x;
    std::printf("length %.0f mm: A %.3f [%.3f, %.3f], S %.3f [%.3f, %.3f]\n", points[i].length * 1e3, a.A.value,
                a.A.low, a.A.high, a.S.value, a.S.low, a.S.high);
    EXPECT_FALSE(disjoint(a.A, b.A) && !disjoint(a.S, b.S))
        << "A jumps from " << a.A.value << " [" << a.A.low << ", " << a.A.high << "] at " << points[i].length * 1e3
        << " mm to " << b.A.value << " [" << b.A.low << ", " << b.A.high << "] at " << points[i + 1].length * 1e3
        << " mm while S goes from " << a.S.value << " to " << b.S.value;
  }
}

}  // namespace
}  // namespace glab
