// The HTML report of an experiment: one self-contained file (images embedded as PNG data, charts as inline SVG) that
// opens offline, drawn from the results database only (it never simulates):
//   summary     the experiment, cells complete, runs (shard, threads, time, versions), the experiment file;
//   scenes      an off-screen snapshot of each task's scene, framed on the object and its neighbours;
//   designs     each finger design as a shaded 3D view, linked to its design sheet;
//   indices     every evaluation with its 95 % intervals and outcome counts, and radar plots per design with the
//               tasks overlaid, relative to the best design (Fig. 14);
//   grasps      the outcomes of every evaluated design and task as stacked bars; per evaluation, the grasp targets
//               on the object coloured by outcome (Fig. 5), and its representative grasps (the first of each outcome)
//               at their simulated end state beside a filmstrip of their keyframes (a slider and play button; without
//               JavaScript every frame shows, in print one per phase) and an interactive 3D view on the same slider
//               (WebGL, three.js), the failures captioned with their rule;
//   landscapes  1-D slices: every index and Q against the parameter with intervals (Fig. 15); 2-D slices as
//               heatmaps of Q and A (Fig. 17);
//   sweeps      success spaces under offsets: a 1-D sweep as a strip along its axis in mm or degrees with the
//               transitions marked (Fig. 22), a 2-D one as a map (Fig. 19);
//   optimisation  the objective per evaluation with the best so far, and the design before and after (Figs. 18, 23).
#pragma once

#include <filesystem>
#include <string>

#include "report/design_sheet.hpp"
#include "results/results_db.hpp"

namespace glab {

struct ReportOptions {
  int snapshot_width = 480, snapshot_height = 360;
  std::size_t max_grasp_pictures = 12;  // cells whose grasps get pictures (the first ones)
  // false: every mesh and keyframe is still read from the database and framed, but nothing is drawn: every picture's
  // source is empty, and the 3D views carry their data without the viewer's scripts (the fuzzer reads damaged
  // databases so, and draws one input in 16).
  bool draw = true;
  // The designs' sheets (the runner makes them: it reads the stored designs and mounts in their units): each is
  // completed with what the report knows of its design (every index with its interval, the success spaces, the
  // results digest), written to EXPERIMENT-sheets/DESIGN.html beside the report, and linked from the design's picture.
  std::vector<DesignSheet> sheets;
};

// Writes the report of `experiment` (its latest expansion's cells). Throws InputError when the experiment is not in
// the database or the file cannot be written.
void write_report(const ResultsDb& db, const std::string& experiment, const std::filesystem::path& out,
                  const ReportOptions& options = {});

std::string html_escape(const std::string& text);

}  // namespace glab
