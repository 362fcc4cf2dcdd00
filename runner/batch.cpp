#include "runner/batch.hpp"

#include <unistd.h>

#include <csignal>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "geometry/errors.hpp"
#include "results/results_db.hpp"
#include "runner/detail/batch_progress.hpp"
#include "runner/detail/cell_keys.hpp"
#include "runner/detail/cell_runner.hpp"
#include "sim/evaluation.hpp"
#include "sim/parallel.hpp"

namespace glab {
namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string status_of(const StoredCell& c) {
  char buf[160];
  if (c.result.contains("Q")) std::snprintf(buf, sizeof buf, "Q %.4f", c.result["Q"].get<double>());
  else if (c.result.contains("best_Q"))
    std::snprintf(buf, sizeof buf, "best Q %.4f%s", c.result["best_Q"].get<double>(),
                  c.result.value("invalid_points", 0) > 0
                      ? (", " + std::to_string(c.result.value("invalid_points", 0)) + " points invalid").c_str()
                      : "");
  else if (c.result.contains("best"))
    std::snprintf(buf, sizeof buf, "best Q %.4f after %zu evaluations", c.result["best"]["Q"].get<double>(),
                  c.result["evaluations"].get<std::size_t>());
  else if (c.result.contains("classes"))
    std::snprintf(buf, sizeof buf, "%zu swept grasps", c.result["grasps"].get<std::size_t>());
  else buf[0] = '\0';
  return buf;
}

bool in_shard(const Cell& c, const BatchOptions& o) { return c.ordinal % o.shard_count == o.shard_index; }

}  // namespace

std::filesystem::path results_path(const std::filesystem::path& out) { return out / "results.sqlite"; }

namespace {

volatile std::sig_atomic_t stop_signal = 0;

void on_stop_signal(int sig) {
  if (stop_signal) {  // the second one: stop now
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  stop_signal = sig;
  const char msg[] = "\ngripperlab: stopping after the current cell (again to stop at once)\n";
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, msg, sizeof msg - 1);
}

// SIGINT and SIGTERM handled while a batch runs, the previous handlers restored after it.
class StopSignals {
 public:
  StopSignals() {
    stop_signal = 0;
    struct sigaction a {};
    a.sa_handler = on_stop_signal;
    sigemptyset(&a.sa_mask);
    sigaction(SIGINT, &a, &old_int_);
    sigaction(SIGTERM, &a, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  int received() const { return stop_signal; }

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

// A results folder holds one experiment of each name: a second file of the same name would replace the first's
// record (its list of cells, which its report and export read). An edited file, the same path, replaces its own.
void require_same_experiment(const ResultsDb& db, const Experiment& e, const std::string& source) {
  const std::string stored = db.experiment_text(e.name);
  if (stored.empty() || stored == e.text) return;
  std::string previous;
  for (const json& r : db.runs())
    if (r.value("experiment", "") == e.name && r.contains("source")) previous = r["source"].get<std::string>();
  if (previous.empty()) return;
  std::error_code ec;
  const auto canonical = std::filesystem::weakly_canonical(std::filesystem::absolute(previous), ec);
  if (!ec && canonical.string() == source) return;
  throw InputError(db.path().string() + ": holds experiment '" + e.name + "' from " + previous + "; " +
                   e.source.string() + " is a different experiment of that name; rule: one experiment per name in "
                   "a results folder (rename it, or give another --out)");
}

}  // namespace

BatchSummary run_batch(const Experiment& e, const BatchOptions& o) {
  const InputFilesScope inputs(e.inputs);
  const StopSignals signals;
  const auto start = Clock::now();
  const std::vector<Cell> cells = expand_cells(e);
  KeyMaker keys(e);
  std::vector<json> contexts;  // each cell's inputs, read once (object meshes, task and scene files)
  std::vector<std::string> cell_keys;
  for (const Cell& c : cells) {
    contexts.push_back(keys.context(c));
    cell_keys.push_back(keys.cell_key(c, contexts.back()));
  }
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) throw IoError(o.out.string() + ": cannot create the output folder (" + ec.message() + ")");
  ResultsDb db(results_path(o.out));
  const std::string source = std::filesystem::weakly_canonical(std::filesystem::absolute(e.source)).string();
  require_same_experiment(db, e, source);
  db.put_experiment(e.name, e.text, cell_keys);
  const int threads = o.threads >= 0 ? o.threads : e.threads;
  const std::string shard = std::to_string(o.shard_index) + "/" + std::to_string(o.shard_count);
  json run = {{"experiment", e.name}, {"source", source}, {"shard", shard},
              {"threads", resolve_threads(threads)}, {"simulation", kSimulationVersion},
              {"gripperlab", GRIPPERLAB_VERSION}};
  const std::int64_t run_id = db.begin_run(run);

  BatchSummary summary;
  summary.cells = cells.size();
  std::size_t planned = 0;
  for (const Cell& c : cells)
    if (in_shard(c, o)) {
      ++summary.cells_in_shard;
      planned += c.planned_grasps();
    }
  BatchProgress progress(summary.cells_in_shard, planned, o.progress);
  std::size_t planned_done = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if ((summary.interrupted_by = signals.received())) break;
    const Cell& c = cells[i];
    if (!in_shard(c, o)) continue;
    if (const auto stored = db.cell(cell_keys[i])) {
      ++summary.cells_cached;
      planned_done += c.planned_grasps();
      progress.grasps_done(planned_done, summary.grasps_simulated);
      progress.cell_finished(c.label(), "cached, " + status_of(*stored));
      continue;
    }
    const std::size_t before = planned_done;
    try {
      const StoredCell sc =
          run_cell(e, c, cell_keys[i], contexts[i], threads, db, summary, progress, planned_done);
      ++summary.cells_done;
      progress.cell_finished(c.label(), status_of(sc) + ", " + std::to_string(static_cast<long>(sc.seconds)) + " s");
    } catch (const IoError&) {
      throw;  // the database or the disk failed: every later cell would too
    } catch (const std::exception& err) {
      // One bad cell does not stop the batch: its error is reported and the exit status says so.
      ++summary.cells_failed;
      summary.failures.push_back(c.label() + ": " + err.what());
      planned_done = before + c.planned_grasps();
      progress.cell_finished(c.label(), std::string("FAILED: ") + err.what());
    }
  }
  progress.finish();
  if (!summary.interrupted_by) summary.interrupted_by = signals.received();  // during the last cell
  summary.seconds = since(start);
  if (summary.interrupted_by) run["interrupted"] = summary.interrupted_by == SIGINT ? "SIGINT" : "SIGTERM";
  run["seconds"] = summary.seconds;
  run["cells_done"] = summary.cells_done;
  run["cells_cached"] = summary.cells_cached;
  run["cells_failed"] = summary.cells_failed;
  run["failures"] = summary.failures;
  run["evaluations_simulated"] = summary.evaluations_simulated;
  run["evaluations_cached"] = summary.evaluations_cached;
  run["grasps_simulated"] = summary.grasps_simulated;
  db.finish_run(run_id, run);
  return summary;
}

std::string describe_batch(const Experiment& e, const BatchOptions& o) {
  const std::vector<Cell> cells = expand_cells(e);
  KeyMaker keys(e);
  std::unique_ptr<ResultsDb> db;
  std::error_code ec;  // a folder that cannot be looked up has no database to read
  if (std::filesystem::exists(results_path(o.out), ec)) db = std::make_unique<ResultsDb>(results_path(o.out), true);
  std::ostringstream out;
  char buf[512];
  std::size_t n = 0, evaluations = 0, grasps = 0, cached = 0;
  for (const Cell& c : cells) {
    if (!in_shard(c, o)) continue;
    const json context = keys.context(c);  // loaded and checked, as a run would, with or without a database
    const bool done = db && db->cell(keys.cell_key(c, context)).has_value();
    std::snprintf(buf, sizeof buf, "%4d  %-60s %6zu evaluations %8zu grasps%s\n", c.ordinal, c.label().c_str(),
                  c.planned_evaluations(), c.planned_grasps(), done ? "  (in the database)" : "");
    out << buf;
    ++n;
    evaluations += c.planned_evaluations();
    grasps += c.planned_grasps();
    cached += done ? 1 : 0;
  }
  std::snprintf(buf, sizeof buf, "%zu cells (of %zu; shard %d/%d), %zu evaluations, %zu grasps planned "
                "(optimisations at most), %zu cells already in %s\n",
                n, cells.size(), o.shard_index, o.shard_count, evaluations, grasps, cached,
                results_path(o.out).string().c_str());
  out << buf;
  return out.str();
}

}  // namespace glab
