#include "report/summary_report.hpp"

#include <cstdio>
#include <fstream>

#include "geometry/errors.hpp"

namespace glab {
namespace {

std::string fixed(double v, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string interval_cell(const nlohmann::json& i) {
  return "<td title=\"95% interval, n=" + std::to_string(i["n"].get<long long>()) + "\">" + fixed(i["value"]) +
         " <small>[" + fixed(i["low"]) + ", " + fixed(i["high"]) + "]</small></td>";
}

const char* const kStyle = R"css(
body{font-family:system-ui,sans-serif;margin:2em auto;max-width:72em;padding:0 1em;color:#222}
table{border-collapse:collapse;margin:1em 0;font-size:90%}th,td{border-bottom:1px solid #ddd;padding:.3em .6em;text-align:right}
th:first-child,td:first-child,td.l{text-align:left}small{color:#777}h1{font-size:150%}code{background:#f4f4f4;padding:0 .2em}
@media print{body{margin:0;max-width:none}}
)css";

}  // namespace

std::string html_escape(const std::string& text) {
  std::string out;
  for (char c : text) switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  return out;
}

void write_summary_report(const ResultsDb& db, const std::string& experiment, const std::filesystem::path& out) {
  const std::vector<std::string> keys = db.experiment_cells(experiment);
  if (keys.empty()) throw InputError(db.path().string() + ": no experiment '" + experiment + "' in the database");
  std::string h = "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><meta name=\"viewport\" "
                  "content=\"width=device-width\"><title>GripperLab: " + html_escape(experiment) +
                  "</title><style>" + kStyle + "</style></head><body>";
  h += "<h1>GripperLab experiment <code>" + html_escape(experiment) + "</code></h1>";
  std::size_t missing = 0;
  std::string evaluations, others;
  for (const std::string& key : keys) {
    const auto cell = db.cell(key);
    if (!cell) {
      ++missing;
      continue;
    }
    const std::string name = html_escape(cell->study + " / " + cell->object + " / " + cell->task + " / " + cell->design);
    for (const CellEvaluation& ce : db.cell_evaluations(key)) {
      const auto e = db.evaluation(ce.evaluation);
      if (!e) continue;
      if (e->kind == "sweep") {
        others += "<tr><td class=l>" + name + "</td><td class=l>nominal " +
                  html_escape(e->indices["nominal"]["class"].get<std::string>()) + "</td>";
        std::string shares;
        for (const auto& [k, v] : e->indices["classes"].items())
          shares += html_escape(k) + " " + fixed(100 * v["share"].get<double>(), 1) + "% ";
        others += "<td class=l>" + shares + "</td></tr>";
        continue;
      }
      const nlohmann::json& x = e->indices;
      std::string label;
      for (const auto& [k, v] : ce.label.items())
        if (k != "valid" && k != "x" && k != "accepted") label += html_escape(k) + "=" + html_escape(v.dump()) + " ";
      evaluations += "<tr><td class=l>" + name + "</td><td class=l>" + label + "</td>";
      if (!e->summary.value("valid", true)) {
        evaluations += "<td colspan=10 class=l>invalid design: " +
                       html_escape(e->summary.value("reason", std::string())) + "</td></tr>";
        continue;
      }
      for (const char* k : {"S", "R", "C", "W", "A"}) evaluations += interval_cell(x[k]);
      evaluations += "<td>" + fixed(x["V"]) + "</td><td>" + fixed(x["zeta"]) + "</td><td><b>" + fixed(x["Q"], 4) +
                     "</b></td>";
      const auto& o = x["outcomes"];
      evaluations += "<td class=l><small>" + std::to_string(o["success"].get<int>()) + " ok, " +
                     std::to_string(o["interference"].get<int>()) + " interf., " +
                     std::to_string(o["dropped"].get<int>() + o["slipped"].get<int>()) + " lost, " +
                     std::to_string(o["missed"].get<int>()) + " missed, " + std::to_string(o["collision"].get<int>()) +
                     " coll., " + std::to_string(o["unstable"].get<int>()) + " unst.</small></td><td>" +
                     fixed(e->seconds, 1) + "</td></tr>";
    }
  }
  h += "<p>" + std::to_string(keys.size() - missing) + " of " + std::to_string(keys.size()) + " cells complete" +
       (missing ? " (the rest have not run yet, or ran in other shards not merged in)" : "") + ".</p>";
  if (!evaluations.empty())
    h += "<h2>Evaluations</h2><table><tr><th>cell (study / object / task / design)</th><th>point</th><th>S</th>"
         "<th>R</th><th>C</th><th>W</th><th>A</th><th>V</th><th>&zeta;</th><th>Q</th><th>outcomes</th><th>s</th></tr>" +
         evaluations + "</table><p><small>Intervals: 95 % (Wilson for S, R, C; bootstrap for W, A).</small></p>";
  if (!others.empty())
    h += "<h2>Success spaces</h2><table><tr><th>cell</th><th>nominal grasp</th><th>classes</th></tr>" + others +
         "</table>";
  h += "<h2>Runs</h2><table><tr><th>shard</th><th>threads</th><th>simulation</th><th>cells run / cached / failed</th>"
       "<th>grasps simulated</th><th>s</th></tr>";
  for (const auto& r : db.runs()) {
    if (r.value("experiment", std::string()) != experiment) continue;
    h += "<tr><td>" + html_escape(r.value("shard", std::string())) + "</td><td>" + std::to_string(r.value("threads", 0)) +
         "</td><td>" + html_escape(r.value("simulation", std::string())) + "</td><td>" +
         std::to_string(r.value("cells_done", 0)) + " / " + std::to_string(r.value("cells_cached", 0)) + " / " +
         std::to_string(r.value("cells_failed", 0)) + "</td><td>" + std::to_string(r.value("grasps_simulated", 0)) +
         "</td><td>" + fixed(r.value("seconds", 0.0), 1) + "</td></tr>";
  }
  h += "</table><details><summary>Experiment file</summary><pre>" + html_escape(db.experiment_text(experiment)) +
       "</pre></details></body></html>\n";
  std::ofstream file(out);
  if (!file) throw InputError(out.string() + ": cannot open the report for writing");
  file << h;
}

}  // namespace glab
