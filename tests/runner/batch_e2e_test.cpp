// The experiment runner over a whole experiment (tests/data/small.yaml, simulated once per process and shared): a
// second run simulates nothing, the report draws the kept keyframes, one changed design re-runs only its cells,
// shards merged equal one run for any thread count, and a SIGKILLed run resumes to exactly the uninterrupted results
// while a concurrent reader never sees half a cell. Label e2e, registered as one process (tests/CMakeLists.txt).
#include "runner/batch.hpp"

#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <thread>

#include "../test_support.hpp"
#include "batch_support.hpp"
#include "report/html_report.hpp"
#include "results/results_db.hpp"

namespace glab {
namespace {

using test::digest;
using test::run;
using test::small_experiment;
using test::write_experiment;

// The small experiment run once in this process (1 thread), into a folder of its own that the tests only read or
// copy.
struct SmallRun {
  std::filesystem::path out;
  BatchSummary summary;
  std::string digest;
};
const SmallRun& small_run() {
  static const SmallRun once = [] {
    const auto dir = std::filesystem::temp_directory_path() / ("gripperlab-" + std::to_string(::getpid()) +
                                                               "-small-run");
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    test::temp_dirs().dirs.push_back(dir);
    SmallRun r;
    r.out = dir / "out";
    r.summary = run(write_experiment(dir, small_experiment()), r.out);
    r.digest = digest(r.out);
    return r;
  }();
  return once;
}

TEST(Batch, SecondRunSimulatesNothingAndKeepsTheNumbers) {
  const SmallRun& once = small_run();
  const BatchSummary& first = once.summary;
  EXPECT_EQ(first.cells, 5u);
  EXPECT_EQ(first.cells_done, 5u);
  EXPECT_EQ(first.cells_failed, 0u) << (first.failures.empty() ? "" : first.failures[0]);
  EXPECT_GE(first.evaluations_simulated, 8u);
  EXPECT_GT(first.grasps_simulated, 20u);
  const auto dir = test::temp_dir();
  std::filesystem::copy(once.out, dir / "out", std::filesystem::copy_options::recursive);
  const std::string before = digest(dir / "out");
  EXPECT_EQ(before, once.digest);
  const BatchSummary second = run(write_experiment(dir, small_experiment()), dir / "out", 2);
  EXPECT_EQ(second.cells_cached, 5u);
  EXPECT_EQ(second.cells_done, 0u);
  EXPECT_EQ(second.evaluations_simulated, 0u);
  EXPECT_EQ(second.grasps_simulated, 0u);
  EXPECT_EQ(digest(dir / "out"), before);
}

// Each evaluation keeps the keyframes of the first grasp of each outcome that occurred: checked against its stored
// grasps. The report draws them (end states, filmstrips, the outcome chart) and the 1-D sweep as a strip in mm.
TEST(Batch, KeepsTheFirstGraspOfEachOutcomeAndTheReportDrawsIt) {
  const auto dir = test::temp_dir();
  const ResultsDb db(results_path(small_run().out), true);
  std::size_t checked = 0, framed = 0;
  for (const std::string& key : db.experiment_cells("small"))
    for (const CellEvaluation& link : db.cell_evaluations(key)) {
      const auto e = db.evaluation(link.evaluation);
      ASSERT_TRUE(e.has_value());
      if (!e->summary.value("valid", true)) continue;
      const int round = e->kind == "sweep" ? 2 : 0;
      std::map<std::string, int> first;  // outcome -> lowest position
      for (const StoredGrasp& g : db.grasps(e->key))
        if (g.round == round && !first.count(g.outcome)) first[g.outcome] = g.position;
      std::map<std::string, int> kept;
      for (const StoredKeyframes& k : db.keyframes(e->key)) {
        EXPECT_EQ(k.round, round);
        kept[k.outcome] = k.position;
        EXPECT_LE(k.frames.size(), 100u);
        if (k.frames.empty()) continue;  // an approach blocked before anything moved
        ++framed;
        EXPECT_EQ(k.frames.front().event, "start");
        EXPECT_EQ(k.frames.back().event, "end");
      }
      EXPECT_EQ(kept, first) << e->key;
      ++checked;
    }
  EXPECT_GE(checked, 8u);
  EXPECT_GT(framed, 0u);
  ReportOptions few;
  few.max_grasp_pictures = 1;  // one cell's filmstrips: enough, and quick under the sanitizers
  write_report(db, "small", dir / "report.html", few);
  std::ifstream in(dir / "report.html");
  const std::string html(std::istreambuf_iterator<char>(in), {});
  EXPECT_NE(html.find("<figure class=\"film\">"), std::string::npos);
  EXPECT_NE(html.find("data-event=\"fingers stopped\""), std::string::npos);
  EXPECT_NE(html.find("its end state"), std::string::npos);
  EXPECT_NE(html.find("Outcomes of the simulated grasps"), std::string::npos);
  EXPECT_NE(html.find("x offset (mm)"), std::string::npos);  // the 1-D sweep's strip, not a 2-D map
  EXPECT_EQ(html.find("x offset (m)"), std::string::npos);
  // Undrawn, the same report has the same sections and filmstrips, and no picture data.
  few.draw = false;
  write_report(db, "small", dir / "undrawn.html", few);
  std::ifstream undrawn_in(dir / "undrawn.html");
  const std::string undrawn(std::istreambuf_iterator<char>(undrawn_in), {});
  EXPECT_EQ(undrawn.find("data:image/png"), std::string::npos);
  EXPECT_NE(html.find("data:image/png"), std::string::npos);
  const auto count = [](const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count(undrawn, "<h2"), count(html, "<h2"));
  EXPECT_EQ(count(undrawn, "<figure class=\"film\">"), count(html, "<figure class=\"film\">"));
}

TEST(Batch, ChangingOneDesignRerunsOnlyItsCells) {
  const auto dir = test::temp_dir();
  run(write_experiment(dir, small_experiment()), dir / "out");
  std::string changed = small_experiment();
  changed.replace(changed.find("cut_depth: 0.01,"), 16, "cut_depth: 0.012,");
  const BatchSummary s = run(write_experiment(dir, changed), dir / "out");
  // Only the cut design's evaluate cell is new; its slice sets cut_depth at every point, so it is unchanged in
  // evaluations (the cell re-forms from stored ones) and nothing else moves.
  EXPECT_EQ(s.evaluations_simulated, 1u);
  EXPECT_EQ(s.cells_done, 2u);  // evaluate/cut, and slice/cut whose definition names the design
  EXPECT_EQ(s.cells_cached, 3u);
}

TEST(Batch, ShardsMergedEqualOneRunForAnyThreadCount) {
  const auto dir = test::temp_dir();
  const Experiment e = write_experiment(dir, small_experiment());  // the fixture ran with 1 thread; here 1 and 2
  const BatchSummary a = run(e, dir / "s0", 1, 0, 2);
  const BatchSummary b = run(e, dir / "s1", 2, 1, 2);
  EXPECT_EQ(a.cells_in_shard + b.cells_in_shard, 5u);
  EXPECT_EQ(a.cells_in_shard, 3u);  // ordinals 0, 2, 4
  EXPECT_NE(digest(dir / "s0"), small_run().digest);
  ResultsDb merged(dir / "merged.sqlite");
  merged.merge_from(results_path(dir / "s1"));
  merged.merge_from(results_path(dir / "s0"));
  EXPECT_EQ(merged.results_digest(), small_run().digest);
}

// Every cell a reader can see is whole: each of its evaluations is there with all its grasps.
void expect_whole_cells(const std::filesystem::path& db_path, std::size_t& cells_seen) {
  const ResultsDb db(db_path, true);
  cells_seen = 0;
  for (const std::string& key : db.experiment_cells("small")) {
    if (!db.cell(key)) continue;
    ++cells_seen;
    for (const CellEvaluation& ce : db.cell_evaluations(key)) {
      const auto e = db.evaluation(ce.evaluation);
      ASSERT_TRUE(e.has_value()) << "cell " << key << " without its evaluation " << ce.evaluation;
      if (e->kind == "evaluation" && e->summary.value("valid", false)) {
        const std::size_t expected = e->summary["sets"]["simulated"].get<std::size_t>() +
                                     e->summary["sets"]["perturbed"].get<std::size_t>();
        EXPECT_EQ(db.grasps(ce.evaluation).size(), expected);
      }
    }
  }
}

TEST(Batch, KilledRunResumesToExactlyTheUninterruptedResults) {
  const auto dir = test::temp_dir();
  const Experiment e = write_experiment(dir, small_experiment());
  const auto db = results_path(dir / "killed");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, STDOUT_FILENO);
    dup2(null, STDERR_FILENO);
    execl(GRIPPERLAB_EXE, GRIPPERLAB_EXE, "run", (dir / "small.yaml").c_str(), "--out", (dir / "killed").c_str(),
          "--threads", "1", "--no-report", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Kill it once it has stored some work but before it is done, reading the database all the while.
  std::size_t cells_seen = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(10);
  while (std::chrono::steady_clock::now() < deadline) {
    if (std::filesystem::exists(db)) {
      try {
        expect_whole_cells(db, cells_seen);
        if (cells_seen >= 1) break;
      } catch (const InputError&) {
        // the writer has not created the schema yet
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed; the test needs more work in it";
  ASSERT_GE(cells_seen, 1u);
  ASSERT_LT(cells_seen, 5u);
  const BatchSummary resumed = run(e, dir / "killed");
  // What was whole at the kill is kept, not redone (a cell may have landed between the last look and the kill).
  EXPECT_GE(resumed.cells_cached, cells_seen);
  EXPECT_EQ(resumed.cells_cached + resumed.cells_done, 5u);
  EXPECT_GE(resumed.cells_done, 1u);
  EXPECT_EQ(resumed.cells_failed, 0u);
  EXPECT_EQ(digest(dir / "killed"), small_run().digest);
  expect_whole_cells(db, cells_seen);
  EXPECT_EQ(cells_seen, 5u);
}


}  // namespace
}  // namespace glab
