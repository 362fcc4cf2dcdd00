// What changed between two runs of an experiment (e.g. last night's and tonight's): every index of every matched
// evaluation, old against new, those that moved beyond their 95 % intervals first (the intervals no longer
// overlap), then the other changes by size. Evaluations are matched by cell (study, object, task, design) and point
// (a slice's parameter values, a trial's number); sweeps by their class shares.
#pragma once

#include <string>
#include <vector>

#include "results/results_db.hpp"

namespace glab {

struct IndexChange {
  std::string cell, point, index;
  double old_value = 0, new_value = 0;
  double old_low = 0, old_high = 0, new_low = 0, new_high = 0;
  bool has_interval = false;
  bool beyond = false;  // the intervals do not overlap
};

struct Comparison {
  std::string experiment;
  std::size_t matched = 0;                      // evaluations in both
  std::vector<IndexChange> changes;             // only indices whose value differs; beyond-interval ones first
  std::vector<std::string> only_old, only_new;  // "cell point" of evaluations in one run only
};

// The experiment must be in both databases (the only one of `new_db` when `experiment` is empty).
Comparison compare_results(const ResultsDb& old_db, const ResultsDb& new_db, const std::string& experiment = "");

std::string comparison_text(const Comparison& c);
std::string comparison_html(const Comparison& c, const std::string& old_name, const std::string& new_name);

}  // namespace glab
