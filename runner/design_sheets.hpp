// The design sheets of an experiment's report: one per design its cells evaluated, from what the database keeps of
// each cell (the design in user units, the mount its fingers were bolted on with, the task's feasibility limits).
// The report completes each with its results (html_report.hpp's ReportOptions::sheets).
#pragma once

#include <string>
#include <vector>

#include "report/design_sheet.hpp"
#include "results/results_db.hpp"

namespace glab {

// Designs in the order their first cells come; molded designs (their finger is the object's imprint, not the 12
// parameters) and designs without geometry (invalid ones) have none. InputError naming the database and the cell
// for a stored design or mount that is damaged.
std::vector<DesignSheet> design_sheets(const ResultsDb& db, const std::string& experiment);

}  // namespace glab
