// Internal to runner: one cell of a batch run, from its context to its stored result. Each evaluation is read from
// the database when its key is there, and simulated and stored otherwise; a family's members each have their own
// context and evaluations, and the optimiser sees their combined score.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

#include "results/results_db.hpp"
#include "runner/batch.hpp"
#include "runner/detail/batch_progress.hpp"
#include "runner/experiment.hpp"

namespace glab {

// Runs cell `c` (its key and context from KeyMaker) and stores it with its evaluations; returns its stored form.
// `planned_done` counts the grasps planned so far (the progress line's), advanced as evaluations finish.
StoredCell run_cell(const Experiment& e, const Cell& c, const std::string& key, const nlohmann::json& context,
                    int threads, ResultsDb& db, BatchSummary& summary, BatchProgress& progress,
                    std::size_t& planned_done);

}  // namespace glab
