// Comparing two runs: an index whose intervals no longer overlap comes first, flagged; a change within the
// intervals follows; unchanged values are not listed; evaluations in one run only are named.
#include "report/compare.hpp"

#include <gtest/gtest.h>

#include "../test_support.hpp"

namespace glab {
namespace {

nlohmann::json interval(double v, double lo, double hi) { return {{"value", v}, {"low", lo}, {"high", hi}, {"n", 50}}; }

void fill(ResultsDb& db, double s, double s_lo, double s_hi, double w, bool extra) {
  db.put_experiment("x", "name: x\n", {"c1"});
  StoredEvaluation e;
  e.key = "e" + std::to_string(s);
  e.indices = {{"S", interval(s, s_lo, s_hi)}, {"R", interval(0.5, 0.4, 0.6)}, {"C", interval(0.2, 0.1, 0.3)},
               {"W", interval(w, w - 0.05, w + 0.05)}, {"A", interval(0.9, 0.8, 1.0)}, {"V", 0.5}, {"zeta", 0.7},
               {"Q", 0.4}};
  e.summary = {{"valid", true}};
  db.put_evaluation(e, {});
  std::vector<CellEvaluation> links = {{e.key, {{"cut_depth", 0.01}}}};
  if (extra) {
    StoredEvaluation f = e;
    f.key = "extra";
    db.put_evaluation(f, {});
    links.push_back({"extra", {{"cut_depth", 0.02}}});
  }
  StoredCell c;
  c.key = "c1";
  c.experiment = "x";
  c.kind = StudyKind::slice;
  c.study = "slice";
  c.object = "cyl";
  c.task = "side";
  c.design = "cut";
  c.definition = nlohmann::json::object();
  c.result = nlohmann::json::object();
  db.put_cell(c, links);
}

TEST(Compare, IndicesBeyondTheirIntervalsComeFirst) {
  const auto dir = test::temp_dir();
  ResultsDb old_db(dir / "old.sqlite"), new_db(dir / "new.sqlite");
  fill(old_db, 0.30, 0.20, 0.40, 0.10, false);
  fill(new_db, 0.60, 0.50, 0.70, 0.12, true);  // S jumps clear of its old interval; W moves within it
  const Comparison c = compare_results(old_db, new_db);
  EXPECT_EQ(c.experiment, "x");
  EXPECT_EQ(c.matched, 1u);
  ASSERT_EQ(c.changes.size(), 2u);
  EXPECT_EQ(c.changes[0].index, "S");
  EXPECT_TRUE(c.changes[0].beyond);
  EXPECT_EQ(c.changes[0].old_value, 0.30);
  EXPECT_EQ(c.changes[0].new_value, 0.60);
  EXPECT_EQ(c.changes[1].index, "W");
  EXPECT_FALSE(c.changes[1].beyond);
  EXPECT_EQ(c.only_new.size(), 1u);
  EXPECT_NE(c.only_new[0].find("0.02"), std::string::npos);
  const std::string text = comparison_text(c);
  EXPECT_NE(text.find("1 beyond their 95 % intervals"), std::string::npos) << text;
  EXPECT_LT(text.find("BEYOND"), text.find("  W  ")) << text;
  EXPECT_NE(comparison_html(c, "old", "new").find("class=beyond"), std::string::npos);
  // A run compared with itself changes nothing.
  EXPECT_TRUE(compare_results(new_db, new_db).changes.empty());
}

}  // namespace
}  // namespace glab
