#include "report/detail/sweep_section.hpp"

#include <algorithm>

#include "geometry/pose_json.hpp"
#include "report/html_report.hpp"
#include "report/svg_chart.hpp"

namespace glab {
namespace {

using nlohmann::json;

// A swept grasp's offset, one value per axis; empty for the nominal grasp and for a record without one (json's
// const [] on a missing key is undefined, so it is looked up).
const json& swept_offset(const StoredGrasp& g) {
  static const json none = json::array();
  const auto it = g.record.find("offset");
  return it == g.record.end() ? none : *it;
}

// A 1-D sweep along its axis, in mm or degrees (the records hold m or degrees), one cell per offset.
ClassStrip sweep_strip(const CellData& c, const json& axis, const std::vector<StoredGrasp>& grasps) {
  const std::string name = axis.at("axis");
  const bool angle = name == "roll" || name == "yaw";
  ClassStrip strip;
  strip.title = c.cell.study + ": " + c.cell.design + " on " + c.cell.object + ", " + c.cell.task;
  strip.x_label = name + " offset (" + (angle ? "deg" : "mm") + ")";
  std::vector<std::pair<double, std::string>> points;
  for (const StoredGrasp& g : grasps) {
    const json& o = swept_offset(g);
    if (o.empty()) continue;
    points.push_back({o.at(0).get<double>() * (angle ? 1 : 1e3), g.record.value("class", g.outcome)});
  }
  std::sort(points.begin(), points.end());
  for (const auto& [x, cls] : points) {
    strip.x.push_back(x);
    strip.cls.push_back(cls);
  }
  return strip;
}

// The nominal grasp of a sweep, the open gripper with its body where the offsets start from: once per object, task
// and design.
std::string nominal_grasp_figure(const CellData& c, const StoredEvaluation& e, Pictures& pictures,
                                 std::set<std::string>& drawn) {
  const json& def = c.cell.definition;
  if (!def.contains("scene") || !def.contains("fingers") || !e.summary.contains("nominal_X_OG") ||
      !drawn.insert(c.cell.object + "/" + c.cell.task + "/" + c.cell.design).second)
    return "";
  StoredGrasp nominal;
  nominal.outcome = e.indices.at("nominal").value("outcome", std::string("success"));
  nominal.record = {{"X_OG", e.summary.at("nominal_X_OG")}};
  const Eigen::Vector3d p = pose_from_json(e.summary.at("nominal_X_OG")).translation() * 1e3;
  return figure(img(pictures.gripper_at(def.at("scene"), def.at("fingers"), nominal), "nominal grasp"),
                "The nominal grasp of " + html_escape(c.cell.design) + " on " + html_escape(c.cell.object) +
                    ", the offsets' origin: the open gripper with its body, the TCP at (" + fixed(p.x(), 1) + ", " +
                    fixed(p.y(), 1) + ", " + fixed(p.z(), 1) + ") mm in the object's frame; coloured by its outcome (" +
                    html_escape(nominal.outcome) + ").");
}

}  // namespace

std::string success_space(const CellData& c, const ResultsDb& db) {
  const StoredEvaluation& e = c.evaluations[0];
  const json offsets = e.summary.at("offsets");
  ClassMap m;
  m.title = c.cell.design + ": " + c.cell.object + ", " + c.cell.task;
  auto label = [](const json& a) {
    const std::string n = a.at("axis");
    return n + (n == "roll" || n == "yaw" ? " offset (deg)" : " offset (m)");
  };
  m.x_label = label(offsets.at(0));
  m.y_label = offsets.size() > 1 ? label(offsets.at(1)) : "";
  const std::vector<StoredGrasp> grasps = db.grasp_summaries(e.key);
  std::string shares;
  for (const auto& [k, v] : e.indices.at("classes").items())
    shares += html_escape(k) + " " + fixed(100 * v.at("share").get<double>(), 1) + " %, ";
  const std::string caption = "Success space: " + shares + "nominal grasp " +
                              html_escape(e.indices.at("nominal").at("class").get<std::string>()) + ".";
  if (offsets.size() == 1) return figure(svg_class_strip(sweep_strip(c, offsets.at(0), grasps)), caption);
  for (const StoredGrasp& g : grasps) {
    const json& o = swept_offset(g);
    if (o.empty()) continue;
    const double a = o.at(0), b = o.size() > 1 ? o.at(1).get<double>() : 0.0;
    if (std::find(m.x.begin(), m.x.end(), a) == m.x.end()) m.x.push_back(a);
    if (std::find(m.y.begin(), m.y.end(), b) == m.y.end()) m.y.push_back(b);
  }
  std::sort(m.x.begin(), m.x.end());
  std::sort(m.y.begin(), m.y.end());
  m.cls.assign(m.y.size(), std::vector<std::string>(m.x.size()));
  for (const StoredGrasp& g : grasps) {
    const json& o = swept_offset(g);
    if (o.empty()) continue;
    const double a = o.at(0), b = o.size() > 1 ? o.at(1).get<double>() : 0.0;
    const auto cx = std::find(m.x.begin(), m.x.end(), a) - m.x.begin(), cy = std::find(m.y.begin(), m.y.end(), b) - m.y.begin();
    m.cls[static_cast<std::size_t>(cy)][static_cast<std::size_t>(cx)] = g.record.value("class", g.outcome);
  }
  return figure(svg_class_map(m), caption);
}

std::string sweep_section(const CellData& c, const ResultsDb& db, Pictures& pictures, std::set<std::string>& drawn) {
  if (c.evaluations.empty()) return "";
  return nominal_grasp_figure(c, c.evaluations[0], pictures, drawn) + success_space(c, db);
}

// The simulation should fail a little earlier than the real gripper: at most the range's upper end, and at least 70 %
// of its lower end.
std::string transitions_table(const std::vector<CellData>& cells) {
  std::string rows;
  for (const CellData& c : cells) {
    if (c.cell.kind != StudyKind::sweep || c.evaluations.empty()) continue;
    const json& offsets = c.evaluations[0].summary.at("offsets");
    if (!offsets.is_array() || offsets.size() != 1) continue;
    const std::string axis = offsets.at(0).at("axis");
    const bool angle = axis == "roll" || axis == "yaw";
    const double scale = angle ? 1 : 1e3;
    const char* unit = angle ? " deg" : " mm";
    const json& t = c.evaluations[0].indices.contains("transition") ? c.evaluations[0].indices.at("transition") : json();
    std::string simulated = "none: every grasp aligned", verdict;
    if (t.is_object())
      simulated = fixed(t.at("offset").get<double>() * scale, 2) + unit + ", " + html_escape(t.at("class")) + " (" +
                  html_escape(t.value("end_reason", std::string())) + ")";
    const json& study = c.cell.definition.at("study");
    std::string expected = "—";
    if (study.contains("expect")) {
      const double lo = study.at("expect").at(0).get<double>() * scale, hi = study.at("expect").at(1).get<double>() * scale;
      expected = fixed(lo, angle ? 1 : 2) + "–" + fixed(hi, angle ? 1 : 2) + unit;
      if (!t.is_object()) verdict = "later than the real gripper";
      else {
        const double x = t.at("offset").get<double>() * scale;
        verdict = x > hi ? "later than the real gripper" : x < 0.7 * lo ? "much earlier" : "conservative and close";
      }
    }
    rows += "<tr><td>" + html_escape(c.cell.study) + "</td><td>" + html_escape(c.cell.design) + "</td><td>" +
            html_escape(axis) + "</td><td>" + simulated + "</td><td>" + expected + "</td><td>" + verdict + "</td></tr>";
  }
  if (rows.empty()) return "";
  return "<p>Transitions: going up from zero offset, the first grasp that is not an aligned success. "
         "Conservative and close: at most the expected range's upper end and at least 70 % of its lower end.</p>"
         "<table><tr><th>study</th><th>design</th><th>axis</th><th>first not aligned (simulated)</th>"
         "<th>expected (real robot)</th><th>verdict</th></tr>" + rows + "</table>";
}


}  // namespace glab
