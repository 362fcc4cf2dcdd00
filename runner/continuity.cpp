#include "runner/continuity.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

#include "geometry/errors.hpp"
#include "runner/detail/record_json.hpp"

namespace glab {
namespace {

using nlohmann::json;

struct Point {
  json label;
  std::map<std::string, double> at;  // the slice's parameters
  Indices x;
  GraspPoses poses;  // those A is computed from
};

// The poses A is computed from: the targets' (round 0) successes and interference grasps, before and after.
GraspPoses poses_of(const ResultsDb& db, const std::string& evaluation) {
  GraspPoses p;
  for (const StoredGrasp& g : db.grasp_summaries(evaluation))
    if (g.round == 0 && (g.outcome == "success" || g.outcome == "interference")) {
      const GraspRecord r = record_from_json(g.record);
      p.before.push_back(r.X_GO_before);
      p.after.push_back(r.X_GO_after);
    }
  return p;
}

bool disjoint(const Interval& a, const Interval& b) { return a.high < b.low || b.high < a.low; }

NeighbourPair pair_of(const std::string& study, const std::string& axis, const Point& a, const Point& b,
                      const ContinuityOptions& o) {
  NeighbourPair p;
  p.study = study;
  p.axis = axis;
  p.from = a.label;
  p.to = b.label;
  p.a_from = a.x.A;
  p.a_to = b.x.A;
  p.s_from = a.x.S;
  p.s_to = b.x.S;
  p.a_disjoint = a.x.A.n > 0 && b.x.A.n > 0 && disjoint(a.x.A, b.x.A);
  p.s_disjoint = disjoint(a.x.S, b.x.S);
  if (p.a_disjoint || o.every_pair) {  // the pose test costs about a second; only a disjoint pair needs it
    p.poses = compare_pose_samples(a.poses, b.poses, AlignmentSettings{}, o.poses);
    p.poses_differ = p.poses.p_value <= o.alpha;
  }
  return p;
}

// Neighbours along `axis`: points with every other parameter equal, consecutive in `axis`.
void pairs_along(const std::string& study, const std::string& axis, std::vector<const Point*> points,
                 const ContinuityOptions& o, std::vector<NeighbourPair>& out) {
  std::stable_sort(points.begin(), points.end(), [&](const Point* a, const Point* b) {
    for (const auto& [name, v] : a->at)
      if (name != axis && v != b->at.at(name)) return v < b->at.at(name);
    return a->at.at(axis) < b->at.at(axis);
  });
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    bool same_line = true;
    for (const auto& [name, v] : points[i]->at)
      if (name != axis && v != points[i + 1]->at.at(name)) same_line = false;
    if (same_line) out.push_back(pair_of(study, axis, *points[i], *points[i + 1], o));
  }
}

std::string point_text(const json& label) {
  std::string s;
  for (const auto& [name, v] : label.items())
    if (name != "valid" && v.is_number()) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%s%s=%g", s.empty() ? "" : " ", name.c_str(), v.get<double>());
      s += buf;
    }
  return s;
}

}  // namespace

std::vector<NeighbourPair> slice_continuity(const ResultsDb& db, const std::string& experiment,
                                            const ContinuityOptions& options) {
  std::vector<NeighbourPair> out;
  for (const std::string& key : db.experiment_cells(experiment)) {
    const std::optional<StoredCell> cell = db.cell(key);
    if (!cell || (cell->kind != StudyKind::slice && cell->kind != StudyKind::slice2d)) continue;
    std::vector<Point> points;
    for (const CellEvaluation& e : db.cell_evaluations(key)) {
      if (!e.label.value("valid", true)) continue;
      const std::optional<StoredEvaluation> stored = db.evaluation(e.evaluation);
      if (!stored) continue;
      Point p;
      p.label = e.label;
      for (const auto& [name, v] : e.label.items())
        if (name != "valid" && v.is_number()) p.at[name] = v.get<double>();
      p.x = indices_from_json(stored->indices);
      p.poses = poses_of(db, e.evaluation);
      points.push_back(std::move(p));
    }
    if (points.empty()) continue;
    // Every point names the slice's parameters, or the neighbours are not defined (a damaged label).
    for (const Point& p : points) {
      bool same = p.at.size() == points.front().at.size();
      for (const auto& [name, v] : points.front().at) same = same && p.at.count(name) == 1;
      if (!same)
        throw InputError(db.path().string() + ": cell " + key + ": the point " + p.label.dump() +
                         " does not name the parameters of " + points.front().label.dump() +
                         "; rule: every point of a slice names its parameters (the file is damaged: delete it, or "
                         "restore it, and run again)");
    }
    std::vector<const Point*> all;
    for (const Point& p : points) all.push_back(&p);
    const std::string study = cell->study + " (" + cell->object + ", " + cell->task + ", " + cell->design + ")";
    for (const auto& [axis, v] : points.front().at) {
      (void)v;
      pairs_along(study, axis, all, options, out);
    }
  }
  return out;
}

std::string continuity_text(const std::vector<NeighbourPair>& pairs, const ContinuityOptions& options, bool all) {
  std::string s;
  std::size_t disjoint_a = 0, by_s = 0, by_poses = 0, jumps = 0, differ = 0;
  char buf[512];
  for (const NeighbourPair& p : pairs) {
    if (p.poses_differ) ++differ;
    if (p.a_disjoint) {
      ++disjoint_a;
      if (p.s_disjoint) ++by_s;
      else if (p.poses_differ) ++by_poses;
      else ++jumps;
    }
    if (!all && !p.a_disjoint) continue;
    const char* verdict = !p.a_disjoint    ? "A overlaps"
                          : p.s_disjoint   ? "A disjoint, S disjoint too"
                          : p.poses_differ ? "A disjoint, the poses differ"
                                           : "A JUMPS: S overlaps and the poses do not differ";
    std::snprintf(buf, sizeof buf,
                  "%s: %s -> %s: A %.3f [%.3f, %.3f] -> %.3f [%.3f, %.3f], S %.3f [%.3f, %.3f] -> %.3f [%.3f, %.3f]",
                  p.study.c_str(), point_text(p.from).c_str(), point_text(p.to).c_str(), p.a_from.value,
                  p.a_from.low, p.a_from.high, p.a_to.value, p.a_to.low, p.a_to.high, p.s_from.value, p.s_from.low,
                  p.s_from.high, p.s_to.value, p.s_to.low, p.s_to.high);
    s += buf;
    if (p.a_disjoint || options.every_pair) {
      const PoseBlockTest* b = p.poses.smallest();
      std::snprintf(buf, sizeof buf, ", poses p = %.3f (%s; %zu, %zu grasps)", p.poses.p_value, b ? b->name.c_str() : "-",
                    p.poses.poses_a, p.poses.poses_b);
      s += buf;
    }
    s += std::string(": ") + verdict + "\n";
  }
  if (options.every_pair) {
    std::snprintf(buf, sizeof buf, "the poses differ in %zu of the %zu pairs\n", differ, pairs.size());
    s += buf;
  }
  std::snprintf(buf, sizeof buf,
                "%zu neighbouring pairs; %zu with disjoint A intervals: %zu where S's are disjoint too, %zu where the "
                "poses differ (p <= %g), %zu unexplained\n",
                pairs.size(), disjoint_a, by_s, by_poses, options.alpha, jumps);
  return s + buf;
}

}  // namespace glab
