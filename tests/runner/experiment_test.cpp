// Experiment files: the matrix expansion, and the errors a malformed file gets (file, line, key, rule).
#include "runner/experiment.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "../test_support.hpp"

namespace glab {
namespace {

const char* const kMatrix = R"(name: matrix
grasps: 20
objects:
  cyl: {object: cylinder}
  box: {object: box}
tasks:
  all: {task: all}
  top: {task: top}
  side: {task: side}
designs:
  flat: {}
  cut: {set: {cut_angle: 75, cut_depth: 0.012}}
studies:
  - {kind: evaluate}
  - {kind: slice, objects: [cyl], tasks: [side], designs: [cut], param: cut_depth, from: 0, to: 0.02, steps: 5}
  - {kind: slice2d, objects: cyl, tasks: [top, side], designs: [flat], grasps: 10, param: cut_angle, from: 0,
     to: 120, steps: 3, param2: cut_depth, from2: 0, to2: 0.02, steps2: 4}
  - {kind: sweep, tasks: [side], designs: [flat], offsets: {x: [-0.01, 0.01, 0.005]}}
  - {kind: optimize, objects: [box], tasks: [all], designs: [flat], seed_designs: 4, starts: 2, max_evaluations: 5}
)";

Experiment parse(const std::string& text) { return parse_experiment(text, "/tmp/exp/test.yaml"); }

TEST(Experiment, MatrixExpandsToEveryCombinationInOrder) {
  const Experiment e = parse(kMatrix);
  const std::vector<Cell> cells = expand_cells(e);
  // evaluate: 2 objects x 3 tasks x 2 designs; slice 1; slice2d 2 tasks; sweep 2 objects; optimize 1.
  ASSERT_EQ(cells.size(), 12u + 1 + 2 + 2 + 1);
  for (std::size_t i = 0; i < cells.size(); ++i) EXPECT_EQ(cells[i].ordinal, static_cast<int>(i));
  EXPECT_EQ(cells[0].label(), "evaluate/cyl/all/flat");
  EXPECT_EQ(cells[1].label(), "evaluate/cyl/all/cut");
  EXPECT_EQ(cells[2].label(), "evaluate/cyl/top/flat");
  EXPECT_EQ(cells[11].label(), "evaluate/box/side/cut");
  EXPECT_EQ(cells[12].label(), "slice/cyl/side/cut");
  EXPECT_EQ(cells[12].planned_evaluations(), 5u);
  EXPECT_EQ(cells[12].planned_grasps(), 100u);
  EXPECT_EQ(cells[13].planned_evaluations(), 12u);
  EXPECT_EQ(cells[13].planned_grasps(), 120u);  // the study's own grasp count
  EXPECT_EQ(cells[15].label(), "sweep/cyl/side/flat");
  EXPECT_EQ(cells[15].planned_grasps(), 5u + 1);  // five offsets and the nominal grasp
  EXPECT_EQ(cells[17].label(), "optimize/box/all/flat");
  EXPECT_EQ(cells[17].planned_evaluations(), 4u + 2 * 5);
  // Paths in the file are relative to its folder; names keep their order.
  EXPECT_EQ(e.designs[1].overrides, (std::vector<std::string>{"cut_angle=75", "cut_depth=0.012"}));
}

TEST(Experiment, ShippedExperimentsParse) {
  for (const char* name : {"quickstart", "fig14", "fig15", "fig17", "fig18", "fig18-fast", "fig19", "fig22", "fig23",
                           "optimizers", "family"}) {
    const auto path = std::filesystem::path(GRIPPERLAB_SOURCE_DIR) / "experiments" / (std::string(name) + ".yaml");
    const Experiment e = load_experiment(path);
    EXPECT_EQ(e.name, name);
    EXPECT_FALSE(expand_cells(e).empty()) << name;
  }
  const Experiment fig14 = load_experiment(std::filesystem::path(GRIPPERLAB_SOURCE_DIR) / "experiments/fig14.yaml");
  EXPECT_EQ(expand_cells(fig14).size(), 18u);  // six designs x three tasks, as the paper
  // Fig. 22's sweeps carry the real robot's transition ranges (paper Table 2), in the offsets' units.
  const Experiment fig22 = load_experiment(std::filesystem::path(GRIPPERLAB_SOURCE_DIR) / "experiments/fig22.yaml");
  ASSERT_EQ(fig22.studies.size(), 4u);
  ASSERT_TRUE(fig22.studies[0].expect);
  EXPECT_EQ(fig22.studies[0].expect->first, 0.027);
  EXPECT_EQ(fig22.studies[0].expect->second, 0.0325);
  ASSERT_TRUE(fig22.studies[3].expect);
  EXPECT_EQ(fig22.studies[3].expect->second, 74.0);
}

// Replaces the first occurrence of `from` in the matrix file.
std::string with(const std::string& from, const std::string& to);

TEST(Experiment, AnOptimisationPlansItsHalvingRoundsAndStages) {
  const Experiment e = parse(with("max_evaluations: 5}", "max_evaluations: 6, seed_grasps: 5, stages: 2}"));
  const Cell c = expand_cells(e).back();
  // Seeds: 4 at 5 grasps, 2 at 10, 2 at 20 (at least `starts` go on); then 2 starts x (4 at 10 grasps + 2 at 20: the
  // budget of 6 split 2 : 1).
  EXPECT_EQ(c.planned_evaluations(), 4u + 2 + 2 + 2 * (4 + 2));
  EXPECT_EQ(c.planned_grasps(), 4u * 5 + 2 * 10 + 2 * 20 + 2 * (4 * 10 + 2 * 20));
}

std::string with(const std::string& from, const std::string& to) {
  std::string s = kMatrix;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(Experiment, MalformedFilesNameTheFileLineKeyAndRule) {
  struct Case {
    std::string text, expected[3];
  };
  const Case cases[] = {
      {with("grasps: 20", "grasps: [20"), {"test.yaml:", "malformed YAML", ""}},
      {with("grasps: 20", "grasp: 20"), {"test.yaml:2:", "unknown key 'grasp'", "rule: one of"}},
      {with("grasps: 20", "grasps: many"), {"test.yaml:2:", "'grasps'", "not a whole number"}},
      {with("grasps: 20", "grasps: 0"), {"test.yaml:2:", "'grasps' = 0 is out of range", "1 <= grasps"}},
      {with("{task: top}", "{task: top, approach: side}"), {"test.yaml:8:", "unknown key 'approach'", "task 'top'"}},
      {with("designs: [cut], param", "designs: [round], param"), {"test.yaml:15:", "unknown name 'round'", "flat, cut"}},
      {with("{kind: evaluate}", "{kind: evaluation}"), {"test.yaml:14:", "study kind 'evaluation'", "slice2d"}},
      {with("param: cut_depth", "param: cut_dept"), {"test.yaml:15:", "unknown parameter 'cut_dept'", "cut_depth"}},
      {with("steps: 5", "steps: 5, offsets: {x: [0, 1, 1]}"), {"test.yaml:15:", "'offsets'", "does not apply"}},
      {with("{x: [-0.01, 0.01, 0.005]}", "{x: [0.01, -0.01, 0.005]}"), {"test.yaml:18:", "offset 'x'", "from <= to"}},
      {with("{x: [-0.01, 0.01, 0.005]}", "{x: [-0.01, 0.01, 0.005]}, expect: [0.02, 0.01]"),
       {"test.yaml:18:", "'expect'", "from <= to"}},
      {with("{kind: evaluate}", "{kind: evaluate, expect: [1, 2]}"), {"test.yaml:14:", "'expect'", "does not apply"}},
      {with("objects: [box], tasks: [all], designs: [flat], seed_designs: 4",
            "objects: [box, cyl], tasks: [all], designs: [flat], combine: min, cell_weights: {box/all: 0, cyl/all: 0}, "
            "seed_designs: 4"),
       {"test.yaml:19:", "every member (box/all, cyl/all) weighs 0", "at least one weight > 0"}},
      {with("objects: [box], tasks: [all], designs: [flat], seed_designs: 4",
            "objects: [box], tasks: [all], designs: [flat], params: [], seed_designs: 4"),
       {"test.yaml:19:", "'params'", "at least one"}},
      {with("cut_angle: 75,", "cut_angle: 200,"), {"test.yaml:12:", "design 'cut'", "cut_angle"}},
      {with("cut_angle: 75,", "cut_angle: wide,"), {"test.yaml:12:", "design 'cut'", "cut_angle: 'wide' is not a number"}},
      {with("objects: [box], tasks: [all], designs: [flat], seed_designs: 4",
            "objects: [box], tasks: [all], designs: [flat], params: [cut_depth, cut_depth], seed_designs: 4"),
       {"test.yaml:19:", "'cut_depth' is listed twice", "each parameter once"}},
      {with("{object: box}", "{object: meshes/missing.stl}"), {"test.yaml:5:", "no such file", "missing.stl"}},
      {with("flat: {}", "flat: {molded: true}"), {"test.yaml:16:", "molded", "plain designs"}},
      {with("name: matrix", "name: two words"), {"test.yaml:1:", "name 'two words'", "rule:"}},
      {with("name: matrix", "name: \"..\""), {"test.yaml:1:", "name '..'", "not '.' or '..'"}},
      {with("name: matrix", "name: ."), {"test.yaml:1:", "name '.'", "not '.' or '..'"}},
      {with("flat: {}", "flat: {}\n  flat: {}"), {"test.yaml:", "duplicate key 'flat'", "each key once"}},
      {with("starts: 2,", "starts: 2, method: simplex,"), {"test.yaml:19:", "unknown method 'simplex'", "isres"}},
      {with("starts: 2,", "starts: 2, method: bobyqa, params: [cut_depth],"), {"test.yaml:19:", "bobyqa", "2 params"}},
      {with("max_evaluations: 5}", "max_evaluations: 5, stages: 6}"), {"test.yaml:19:", "'stages': 6", "at most"}},
      {with("max_evaluations: 5}", "max_evaluations: 5, seed_grasps: -1}"), {"test.yaml:19:", "'seed_grasps'", "0 <="}},
      {with("{kind: evaluate}", "{kind: evaluate, stages: 2}"), {"test.yaml:14:", "'stages'", "does not apply"}},
      // A path too long to look up (found by the experiment fuzzer: std::filesystem::exists threw) names nothing.
      {with("{object: box}", "{object: meshes/" + std::string(5000, 'a') + ".stl}"), {"test.yaml:5:", "no such file", ".stl"}},
      {with("{task: top}", "{task: " + std::string(5000, 'b') + ".yaml}"), {"test.yaml:8:", "no such file", ".yaml"}},
  };
  for (const Case& c : cases) {
    const std::string err = test::error_of([&] { parse(c.text); });
    ASSERT_FALSE(err.empty()) << c.text;
    EXPECT_EQ(err.find('\n'), std::string::npos) << err;
    for (const std::string& part : c.expected) EXPECT_NE(err.find(part), std::string::npos) << part << " in: " << err;
    EXPECT_EQ(err.find("--"), std::string::npos) << "a command-line option named in a file's error: " << err;
  }
  const std::string missing = test::error_of([] { load_experiment("/nonexistent/exp.yaml"); });
  EXPECT_NE(missing.find("/nonexistent/exp.yaml: cannot open the experiment file"), std::string::npos) << missing;
}

TEST(Experiment, ShardIsIOfN) {
  EXPECT_EQ(parse_shard("0/1"), std::make_pair(0, 1));
  EXPECT_EQ(parse_shard("3/4"), std::make_pair(3, 4));
  for (const char* bad : {"4/4", "-1/2", "1", "a/b", "1/0", "1/2x"})
    EXPECT_NE(test::error_of([&] { parse_shard(bad); }).find("rule: I/N"), std::string::npos) << bad;
}

}  // namespace
}  // namespace glab
