// The results database's scale paths at 10^4 grasps (tests/bench/run_results_scale_bench.sh times them at 10^6): a
// small real run grown through the database API, then the report, the CSV export, a comparison and a merge of 8
// shards, each checked against what the database holds.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <fstream>
#include <iterator>

#include "../bench/results_growth.hpp"
#include "../test_support.hpp"
#include "report/compare.hpp"
#include "report/html_report.hpp"
#include "runner/batch.hpp"

namespace glab {
namespace {

std::int64_t count_of(const std::filesystem::path& file, const char* sql) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db, sql, -1, &s, nullptr), SQLITE_OK) << sql;
  sqlite3_step(s);
  const std::int64_t n = sqlite3_column_int64(s, 0);
  sqlite3_finalize(s);
  sqlite3_close(db);
  return n;
}

std::size_t lines_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

std::string text_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The studies that grow with the grasps, as in the benchmark's template: evaluations, a slice and a sweep.
const char* const kExperiment = R"(name: small
grasps: 3
weights: S=1,W=1
objects: {cyl: {object: cylinder}}
tasks: {side: {task: side}}
designs: {flat: {}, cut: {set: {cut_depth: 0.01, cut_angle: 90}}}
studies:
  - {kind: evaluate}
  - {kind: slice, designs: [cut], param: cut_depth, from: 0.005, to: 0.015, steps: 3}
  - {kind: sweep, designs: [flat], offsets: {x: [-0.01, 0.01, 0.005]}}
)";

class ResultsAtScale : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::temp_dir();
    std::ofstream(dir_ / "small.yaml") << kExperiment;
    BatchOptions o;
    o.out = dir_ / "template";
    o.threads = 2;
    o.progress = false;
    ASSERT_EQ(run_batch(load_experiment(dir_ / "small.yaml"), o).cells_failed, 0u);
    template_ = results_path(o.out);
  }
  // A copy of the template grown to about `evaluations` evaluations of 500 targets.
  growth::Written grow(const std::filesystem::path& file, std::size_t evaluations, std::size_t shard = 0,
                       std::size_t shards = 1, std::size_t variant = 0) {
    growth::copy_database(template_, file);
    ResultsDb db(file);
    return growth::grow(db, evaluations, 500, shard, shards, variant);
  }
  std::filesystem::path dir_, template_;
};

TEST_F(ResultsAtScale, TenThousandGraspsReportExportCompareAndMerge) {
  const auto whole = dir_ / "whole.sqlite", half = dir_ / "half.sqlite";
  const growth::Written w = grow(whole, 20);
  grow(half, 10);
  ASSERT_GE(w.grasps, 10000u);
  const std::int64_t rows = count_of(whole, "SELECT count(*) FROM grasps");
  EXPECT_LT(std::filesystem::file_size(whole) / static_cast<std::uintmax_t>(rows), 1024u) << "bytes a grasp";

  // The report's pictures are sampled: twice the grasps and cells, the same images; its tables grow by the
  // evaluations, never by the grasps.
  ReportOptions options;
  options.max_grasp_pictures = 2;
  options.snapshot_width = 64;
  options.snapshot_height = 48;
  write_report(ResultsDb(half, true), "small", dir_ / "half.html", options);
  write_report(ResultsDb(whole, true), "small", dir_ / "whole.html", options);
  const std::string h = text_of(dir_ / "half.html"), full = text_of(dir_ / "whole.html");
  EXPECT_EQ(full.substr(full.size() - 8), "</html>\n");
  EXPECT_GT(count(full, "<img"), 0u);
  EXPECT_EQ(count(full, "<img"), count(h, "<img"));
  const std::int64_t evaluations = count_of(whole, "SELECT count(*) FROM cell_evaluations");
  EXPECT_LT(count(full, "<tr"), static_cast<std::size_t>(evaluations) + 100) << "rows: per evaluation at most";

  // The export: a row per grasp of each evaluation of each stored cell (the template's included).
  ResultsDb(whole, true).export_csv(dir_ / "csv");
  const std::int64_t cell_grasps =
      count_of(whole, "SELECT count(*) FROM cell_evaluations ce JOIN grasps g ON g.evaluation = ce.evaluation");
  EXPECT_EQ(static_cast<std::int64_t>(lines_of(dir_ / "csv" / "grasps.csv")) - 1, cell_grasps);
  EXPECT_EQ(static_cast<std::int64_t>(lines_of(dir_ / "csv" / "evaluations.csv")) - 1, evaluations);
  EXPECT_GE(cell_grasps, 10000);

  // A comparison against the same cells with other grasp records: every evaluation matched, no index moved (the
  // indices are the template's, and compare reads only them).
  const auto shifted = dir_ / "shifted.sqlite";
  grow(shifted, 20, 0, 1, 1);
  const Comparison c = compare_results(ResultsDb(whole, true), ResultsDb(shifted, true));
  EXPECT_EQ(c.matched, w.evaluations);
  EXPECT_TRUE(c.changes.empty());

  // 8 shards merged: the whole's digest.
  const auto merged = dir_ / "merged.sqlite";
  {
    ResultsDb m(merged);
    for (std::size_t s = 0; s < 8; ++s) {
      const auto shard = dir_ / ("shard" + std::to_string(s) + ".sqlite");
      grow(shard, 20, s, 8);
      m.merge_from(shard);
    }
  }
  EXPECT_EQ(ResultsDb(merged, true).results_digest(), ResultsDb(whole, true).results_digest());
}

}  // namespace
}  // namespace glab
