// The experiment runner: runs an experiment's cells into its results database (results/results_db.hpp), skipping
// work already done, and survives being killed.
//
// Cache: every evaluation (and every sweep) is stored under a content address, a hash of all its inputs: the
// object mesh's vertices and faces, the task and scene (a built-in's name or the file's text), the nominal grasp,
// the design's parameters, the molded baseline's settings, grasp count, seed, weights, limits, and the simulation's
// version (kSimulationVersion). An evaluation found in the database is read back, not simulated; so a second run
// simulates nothing, and changing one design re-runs only the evaluations of that design. Cells are stored under a
// key of their experiment, position and inputs once all their evaluations are in.
//
// Resume: an evaluation is written in one transaction when it finishes. A run killed at any moment leaves whole
// evaluations; the restarted run reads them back and, results being deterministic, ends with exactly the results of
// an uninterrupted run (the database digest is the same).
//
// Shards: `shard_index`/`shard_count` runs the cells whose ordinal is shard_index modulo shard_count.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "runner/experiment.hpp"

namespace glab {

struct BatchOptions {
  std::filesystem::path out;  // folder for results.sqlite (and the report)
  int threads = -1;           // -1: the experiment's; 0: one per core
  int shard_index = 0, shard_count = 1;
  bool progress = true;       // progress line on a terminal, one log line per cell otherwise
};

struct BatchSummary {
  std::size_t cells = 0;            // in the experiment
  std::size_t cells_in_shard = 0;
  std::size_t cells_cached = 0;     // already complete in the database
  std::size_t cells_done = 0;       // completed by this run
  std::size_t cells_failed = 0;
  std::size_t evaluations_simulated = 0, evaluations_cached = 0;
  std::size_t grasps_simulated = 0;
  double seconds = 0;
  std::vector<std::string> failures;  // "cell label: message"
  // SIGINT or SIGTERM, when one stopped the run after its current cell (the run record says "interrupted"); else 0.
  int interrupted_by = 0;
};

// The database of an output folder.
std::filesystem::path results_path(const std::filesystem::path& out);

// Runs the shard's cells that the database does not hold yet. While it runs, SIGINT and SIGTERM stop it cleanly: the
// current cell finishes (each is committed in its own transactions), the run record is marked interrupted, and the
// summary says which signal; a second signal ends the process at once (a kill is safe too: the next run resumes).
BatchSummary run_batch(const Experiment& experiment, const BatchOptions& options);

// For --dry-run: one line per cell of the shard (ordinal, label, planned evaluations and grasps, whether the
// database already holds it) and the totals. Loads the objects (to know the cells' keys) but simulates nothing.
std::string describe_batch(const Experiment& experiment, const BatchOptions& options);

}  // namespace glab
