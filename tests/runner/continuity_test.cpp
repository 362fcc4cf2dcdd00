// The continuity check of stored slices (runner/continuity.hpp): which pairs are neighbours in a 1-D and a 2-D
// slice, and that each pair's verdict follows from its intervals and its pose test.
#include "runner/continuity.hpp"

#include <gtest/gtest.h>

#include <sqlite3.h>

#include <filesystem>
#include <set>

#include "../test_support.hpp"
#include "batch_support.hpp"
#include "geometry/errors.hpp"

namespace glab {
namespace {

bool disjoint(const Interval& a, const Interval& b) { return a.high < b.low || b.high < a.low; }

TEST(Continuity, PairsNeighboursAlongEachAxisAndExplainsEachDisjointPair) {
  const auto dir = test::temp_dir();
  // A slice of 3 points and a 2 x 3 grid; 12 grasps a point.
  const Experiment e = test::write_experiment(
      dir, "name: cont\ngrasps: 12\nweights: S=1,A=1\nstress_limit: 25e6\nobjects: {cyl: {object: cylinder}}\n"
           "tasks: {side: {task: side}}\ndesigns: {cut: {set: {cut_depth: 0.01, cut_angle: 90}}}\nstudies:\n"
           "  - {kind: slice, param: cut_depth, from: 0.004, to: 0.012, steps: 3}\n"
           "  - {kind: slice2d, param: cut_angle, from: 60, to: 120, steps: 2, param2: cut_depth, from2: 0.004, "
           "to2: 0.012, steps2: 3}\n");
  test::run(e, dir / "out", 2);
  const ResultsDb db(results_path(dir / "out"), true);
  ContinuityOptions o;
  o.every_pair = true;
  o.poses.permutations = 99;
  const std::vector<NeighbourPair> pairs = slice_continuity(db, "cont", o);
  // The slice: 2 pairs. The grid: 3 pairs along cut_angle (one per depth), 2 x 2 along cut_depth.
  ASSERT_EQ(pairs.size(), 2u + 3u + 4u);
  std::set<std::pair<std::string, std::string>> seen;
  std::size_t along_angle = 0;
  for (const NeighbourPair& p : pairs) {
    const double from = p.from.at(p.axis).get<double>(), to = p.to.at(p.axis).get<double>();
    EXPECT_LT(from, to);
    for (const auto& [name, v] : p.from.items()) {  // every other parameter is the same
      if (name != p.axis && name != "valid") {
        EXPECT_EQ(v, p.to.at(name)) << name;
      }
    }
    along_angle += p.axis == "cut_angle";
    EXPECT_TRUE(seen.insert({p.from.dump(), p.to.dump()}).second) << "a pair twice: " << p.from.dump();
    EXPECT_EQ(p.a_disjoint, p.a_from.n > 0 && p.a_to.n > 0 && disjoint(p.a_from, p.a_to));
    EXPECT_EQ(p.s_disjoint, disjoint(p.s_from, p.s_to));
    EXPECT_EQ(p.poses_differ, p.poses.p_value <= o.alpha);
    EXPECT_EQ(p.jump(), p.a_disjoint && !p.s_disjoint && !p.poses_differ);
    EXPECT_EQ(p.poses.poses_a, p.a_from.n);  // the pose test reads the grasps A was computed from
    EXPECT_EQ(p.poses.poses_b, p.a_to.n);
  }
  EXPECT_EQ(along_angle, 3u);
  const std::string text = continuity_text(pairs, o, true);
  EXPECT_NE(text.find("9 neighbouring pairs"), std::string::npos) << text;

  // A damaged label (a point naming another parameter) is bad input naming the file, not an internal error.
  const auto damaged = dir / "damaged.sqlite";
  std::filesystem::copy_file(results_path(dir / "out"), damaged);
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(damaged.c_str(), &raw), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(raw, "UPDATE cell_evaluations SET label = '{\"other\": 1, \"valid\": true}' WHERE position = 1",
                         nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(raw);
  try {
    (void)slice_continuity(ResultsDb(damaged, true), "cont", o);
    ADD_FAILURE() << "a damaged label was read";
  } catch (const InputError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find(damaged.string()), std::string::npos) << what;
    EXPECT_NE(what.find("{\"other\":1,\"valid\":true}"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace glab
