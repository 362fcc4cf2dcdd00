// Internal to report: what the simulation did with an evaluation's grasps. The outcome breakdown of every evaluated
// design and task, and per cell its representative grasps (the first of each outcome): each at its end state beside
// a filmstrip of its keyframes, the failures captioned with the rule that classified them.
#pragma once

#include <string>
#include <vector>

#include "report/detail/report_pictures.hpp"
#include "report/detail/scene_view.hpp"
#include "results/results_db.hpp"

namespace glab {

struct GraspCell {
  const StoredCell* cell = nullptr;
  const StoredEvaluation* evaluation = nullptr;  // the cell's first
};

// Stacked bars: one per cell, its grasps' outcomes with their counts.
std::string outcome_breakdown(const std::vector<GraspCell>& cells);
// The cell's success and its failure gallery, one figure each with its filmstrip and its 3D view on the same slider;
// "" without keyframes. `grasps`: the evaluation's (ResultsDb::grasp_summaries), read once for this and the targets'
// picture.
std::string grasp_gallery(const ResultsDb& db, const GraspCell& c, const std::vector<StoredGrasp>& grasps,
                          Pictures& pictures, SceneViews& views);
// The caption's rule for a grasp's outcome, with what the record and the keyframes say about it.
std::string outcome_rule(const StoredGrasp& grasp, const StoredKeyframes* frames, const nlohmann::json& scene);
// The filmstrips' style and their script (slider, play); both inline, the page stays one file.
extern const char* const kFilmstripStyle;
extern const char* const kFilmstripScript;

}  // namespace glab
