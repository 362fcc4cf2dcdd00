// The run's summary report: one self-contained HTML file drawn from the results database only (never simulates):
// the experiment, every cell with its indices and 95 % intervals, outcome counts, run times and versions.
#pragma once

#include <filesystem>
#include <string>

#include "report/results_db.hpp"

namespace glab {

// Writes the report of `experiment` (its latest expansion's cells). Throws InputError when the file cannot be
// written or the experiment is not in the database.
void write_summary_report(const ResultsDb& db, const std::string& experiment, const std::filesystem::path& out);

// The text, HTML-escaped.
std::string html_escape(const std::string& text);

}  // namespace glab
