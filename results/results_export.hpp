// Exports of a results database for other tools: the CSV files (ResultsDb::export_csv) and a cell's keyframes.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "results/results_db.hpp"

namespace glab {

// The keyframes of every representative grasp of a cell (the first grasp of each outcome in each of its
// evaluations), with the cell's names and the scene's body names, for animating elsewhere. `cell` is a cell's key
// or its name "study/object/task/design"; InputError when no cell, or several, match.
nlohmann::json keyframes_json(const ResultsDb& db, const std::string& cell);

}  // namespace glab
