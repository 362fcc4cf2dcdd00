// Internal to report: what the report's sections share. A cell with its evaluations as write_report reads them, and
// the small pieces of HTML every section writes.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "results/results_db.hpp"

namespace glab {

struct CellData {
  StoredCell cell;
  std::vector<CellEvaluation> links;
  std::vector<StoredEvaluation> evaluations;  // aligned with links
};

std::string fixed(double v, int digits = 3);  // "%.*f"
std::string figure(const std::string& content, const std::string& caption);
std::string img(const std::string& uri, const std::string& alt);  // "" without a picture
// A table cell of an index with its 95 % interval: {"value", "low", "high", "n"}.
std::string interval_cell(const nlohmann::json& interval);

}  // namespace glab
