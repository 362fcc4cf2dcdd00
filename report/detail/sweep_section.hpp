// Internal to report: the success spaces of sweeps (Figs. 19, 22) and their transitions beside the real robot's.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "report/detail/report_cells.hpp"
#include "report/detail/report_pictures.hpp"

namespace glab {

// A sweep's success space: a strip along its one axis, or a map over its two.
std::string success_space(const CellData& c, const ResultsDb& db);
// Its nominal grasp (once per object, task and design: `drawn`) and its success space.
std::string sweep_section(const CellData& c, const ResultsDb& db, Pictures& pictures, std::set<std::string>& drawn);
// Each one-axis sweep's transition, the first offset up from zero that is not an aligned success, beside the range
// the study expects it in (`expect`, the paper's real-robot measurement in Fig. 22).
std::string transitions_table(const std::vector<CellData>& cells);

}  // namespace glab
