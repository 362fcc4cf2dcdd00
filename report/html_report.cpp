#include "report/html_report.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "geometry/errors.hpp"
#include "geometry/output_file.hpp"
#include "report/detail/grasp_section.hpp"
#include "report/detail/report_cells.hpp"
#include "report/detail/sweep_section.hpp"
#include "report/detail/report_pictures.hpp"
#include "report/svg_chart.hpp"

namespace glab {
namespace {

using nlohmann::json;

const char* const kIndexNames[] = {"S", "R", "C", "W", "A", "V", "zeta"};
const char* const kPalette[] = {"#d43c33", "#3b7dd8", "#e8a51c", "#2e9e44", "#8e44ad", "#16a085", "#7f8c8d", "#c0392b"};

double index_value(const json& x, const std::string& k) {
  const json& v = x.at(k);
  return v.is_object() ? v.at("value").get<double>() : v.get<double>();
}

const char* const kStyle = R"css(
body{font-family:system-ui,sans-serif;margin:2em auto;max-width:76em;padding:0 1em;color:#222;line-height:1.4}
table{border-collapse:collapse;margin:1em 0;font-size:90%}th,td{border-bottom:1px solid #ddd;padding:.3em .6em;text-align:right}
th:first-child,td:first-child,td.l{text-align:left}small{color:#777}h1{font-size:150%}h2{margin-top:2em;border-bottom:2px solid #eee}
code{background:#f4f4f4;padding:0 .2em}.grid{display:flex;flex-wrap:wrap;gap:1em}.grid figure{margin:0;flex:1 1 22em;max-width:34em}
figure img,figure svg{width:100%;height:auto;border:1px solid #eee}figcaption{font-size:85%;color:#555}
figure.wide{margin:1em 0;max-width:48em}
@media print{body{margin:0;max-width:none}.grid figure{break-inside:avoid}}
)css";

// After load, says how many embedded images decoded (the browser test reads it).
const char* const kImageCheck = R"js(<script>
window.addEventListener('load', function () {
  var imgs = document.images, ok = 0;
  for (var i = 0; i < imgs.length; ++i) if (imgs[i].complete && imgs[i].naturalWidth > 0) ++ok;
  var p = document.getElementById('image-check');
  p.textContent = 'images loaded: ' + ok + ' of ' + imgs.length;
  p.setAttribute('data-loaded', ok); p.setAttribute('data-total', imgs.length);
});
</script>)js";

// An evaluation's index cells: S, R, C, W and A with their intervals, then V, zeta and Q.
std::string index_cells(const json& x) {
  std::string cells;
  for (const char* k : {"S", "R", "C", "W", "A"}) cells += interval_cell(x.at(k));
  return cells + "<td>" + fixed(x.at("V")) + "</td><td>" + fixed(x.at("zeta")) + "</td><td><b>" + fixed(x.at("Q"), 4) +
         "</b></td>";
}

std::string evaluation_row(const std::string& name, const CellEvaluation& ce, const StoredEvaluation& e) {
  std::string label;
  for (const auto& [k, v] : ce.label.items())
    if (k != "valid" && k != "x" && k != "accepted" && k != "invalid_reason" && k != "Q") label += html_escape(k) + "=" + html_escape(v.dump()) + " ";
  std::string row = "<tr><td class=l>" + name + "</td><td class=l>" + label + "</td>";
  if (!e.summary.value("valid", true))
    return row + "<td colspan=10 class=l>invalid design: " + html_escape(e.summary.value("reason", std::string())) +
           "</td></tr>";
  const json& x = e.indices;
  row += index_cells(x);
  const auto& o = x.at("outcomes");
  auto n = [&](const char* k) { return std::to_string(o.at(k).get<int>()); };
  return row + "<td class=l><small>" + n("success") + " ok, " + n("interference") + " interf., " +
         std::to_string(o.at("dropped").get<int>() + o.at("slipped").get<int>()) + " lost, " + n("missed") + " missed, " +
         n("collision") + " coll., " + n("unstable") + " unst.</small></td><td>" + fixed(e.seconds, 1) + "</td></tr>";
}

std::string radar_section(const std::vector<const CellData*>& evaluates) {
  // Per object: one radar per design, one polygon per task; each index relative to the best design in that task.
  std::map<std::string, std::vector<const CellData*>> by_object;
  for (const CellData* c : evaluates) by_object[c->cell.object].push_back(c);
  std::string out;
  for (const auto& [object, cells] : by_object) {
    std::vector<std::string> tasks, designs;
    for (const CellData* c : cells) {
      if (std::find(tasks.begin(), tasks.end(), c->cell.task) == tasks.end()) tasks.push_back(c->cell.task);
      if (std::find(designs.begin(), designs.end(), c->cell.design) == designs.end()) designs.push_back(c->cell.design);
    }
    std::map<std::pair<std::string, std::string>, const json*> x;  // (design, task) -> indices
    for (const CellData* c : cells)
      if (!c->evaluations.empty() && c->evaluations[0].summary.value("valid", true))
        x[{c->cell.design, c->cell.task}] = &c->evaluations[0].indices;
    std::string figs;
    for (const std::string& d : designs) {
      RadarChart chart;
      chart.title = d + " on " + object;
      for (const char* k : kIndexNames) chart.axes.push_back(std::string(k) == "zeta" ? "ζ" : k);
      for (std::size_t t = 0; t < tasks.size(); ++t) {
        Series s;
        s.name = tasks[t];
        s.color = kPalette[t % 8];
        for (const char* k : kIndexNames) {
          double best = 0;
          for (const std::string& other : designs)
            if (auto it = x.find({other, tasks[t]}); it != x.end()) best = std::max(best, index_value(*it->second, k));
          const auto it = x.find({d, tasks[t]});
          s.y.push_back(it == x.end() ? NAN : best > 0 ? index_value(*it->second, k) / best : 0.0);
        }
        chart.series.push_back(s);
      }
      figs += figure(svg_radar_chart(chart), "Indices of " + html_escape(d) + " relative to the best design per task "
                                             "(1 = best), tasks overlaid.");
    }
    out += "<div class=grid>" + figs + "</div>";
  }
  return out;
}

// A design parameter with its unit, for an axis.
std::string param_label(const std::string& p) {
  if (p.find("angle") != std::string::npos || p.find("tilt") != std::string::npos) return p + " (deg)";
  if (p == "force") return p + " (N)";
  if (p == "chamfer_depth") return p + " (ratio of width)";
  return p + " (m)";
}

std::string slice_section(const CellData& c) {
  const json axes = c.cell.definition.at("study").at("axes");
  const std::string p1 = axes.at(0).at("param");
  if (axes.size() == 1) {
    LineChart chart;
    chart.title = c.cell.study + ": " + c.cell.object + ", " + c.cell.task + ", " + c.cell.design;
    chart.x_label = param_label(p1);
    chart.y_label = "index";
    std::size_t colour = 0;
    for (const char* k : {"S", "R", "C", "W", "A", "V", "zeta", "Q"}) {
      Series s;
      s.name = std::string(k) == "zeta" ? "ζ" : k;
      s.color = std::string(k) == "Q" ? "#000000" : kPalette[colour++ % 8];
      const bool with_interval = std::string(k).size() == 1 && std::string("SRCWA").find(k) != std::string::npos;
      for (std::size_t i = 0; i < c.links.size(); ++i) {
        const StoredEvaluation& e = c.evaluations[i];
        s.x.push_back(c.links[i].label.at(p1).get<double>());
        const bool valid = e.summary.value("valid", true);
        s.y.push_back(valid ? index_value(e.indices, k) : NAN);
        if (with_interval) {
          s.low.push_back(valid ? e.indices.at(k).at("low").get<double>() : NAN);
          s.high.push_back(valid ? e.indices.at(k).at("high").get<double>() : NAN);
        }
      }
      chart.series.push_back(s);
    }
    return "<div class=grid>" + figure(svg_line_chart(chart), "Every index and Q along " + html_escape(p1) +
                                                                  ", with 95 % intervals (bars); gaps are invalid designs.") +
           "</div>";
  }
  const std::string p2 = axes.at(1).at("param");
  std::vector<double> xs, ys;
  for (const CellEvaluation& l : c.links) {
    const double a = l.label.at(p1), b = l.label.at(p2);
    if (std::find(xs.begin(), xs.end(), a) == xs.end()) xs.push_back(a);
    if (std::find(ys.begin(), ys.end(), b) == ys.end()) ys.push_back(b);
  }
  std::string figs;
  for (const char* k : {"Q", "A"}) {
    Heatmap m;
    m.title = std::string(k) + ": " + c.cell.object + ", " + c.cell.task + ", " + c.cell.design;
    m.x_label = param_label(p1);
    m.y_label = param_label(p2);
    m.value_label = k;
    m.x = xs;
    m.y = ys;
    m.z.assign(ys.size(), std::vector<double>(xs.size(), NAN));
    for (std::size_t i = 0; i < c.links.size(); ++i) {
      const auto cx = std::find(xs.begin(), xs.end(), c.links[i].label.at(p1).get<double>()) - xs.begin();
      const auto cy = std::find(ys.begin(), ys.end(), c.links[i].label[p2].get<double>()) - ys.begin();
      if (c.evaluations[i].summary.value("valid", true))
        m.z[static_cast<std::size_t>(cy)][static_cast<std::size_t>(cx)] = index_value(c.evaluations[i].indices, k);
    }
    figs += figure(svg_heatmap(m), std::string(k) + " over " + html_escape(p1) + " × " + html_escape(p2) + ".");
  }
  return "<div class=grid>" + figs + "</div>";
}

// A design's results for its sheet: each evaluation's indices with their intervals, and each sweep's success space.
std::string sheet_results(const std::string& design, const std::vector<CellData>& cells, const ResultsDb& db) {
  std::string rows, spaces;
  for (const CellData& c : cells) {
    if (c.cell.design != design || c.evaluations.empty()) continue;
    const StoredEvaluation& e = c.evaluations[0];
    if (c.cell.kind == StudyKind::sweep) spaces += success_space(c, db);
    if (c.cell.kind != StudyKind::evaluate || !e.summary.value("valid", true)) continue;
    rows += "<tr><td>" + html_escape(c.cell.object + ", task " + c.cell.task) + "</td>";
    rows += index_cells(e.indices) + "</tr>";
  }
  std::string out;
  if (!rows.empty())
    out += "<table><tr><td>simulated on</td><td>S</td><td>R</td><td>C</td><td>W</td><td>A</td><td>V</td><td>ζ</td>"
           "<td>Q</td></tr>" + rows + "</table><p class=\"small\">Intervals: 95 % (Wilson for S, R, C; bootstrap for "
           "W, A).</p>";
  if (!spaces.empty()) out += "<div style=\"max-width:120mm\">" + spaces + "</div>";
  return out;
}

// A name as a file name: letters, digits, '-' and '_' kept, every other byte '_'.
std::string file_name(const std::string& name) {
  std::string out;
  for (const char ch : name) out += std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' ? ch : '_';
  return out;
}

// Each sheet completed with its design's results and written beside the report, in EXPERIMENT-sheets/ (all or
// nothing each); the link to each, relative to the report, by design.
std::map<std::string, std::string> write_sheets(const ResultsDb& db, const std::string& experiment,
                                                const std::vector<CellData>& cells, const std::filesystem::path& out,
                                                std::vector<DesignSheet> sheets) {
  std::map<std::string, std::string> links;
  if (sheets.empty()) return links;
  const std::string folder = file_name(experiment) + "-sheets", digest = db.results_digest();
  std::set<std::string> names;
  for (DesignSheet& sheet : sheets) {
    const std::string base = file_name(sheet.design.name);
    std::string name = base;
    for (int i = 2; name.empty() || !names.insert(name).second; ++i) name = base + "~" + std::to_string(i);
    sheet.results = sheet_results(sheet.design.name, cells, db);
    sheet.made_by += "; results digest " + digest;
    OutputFile file(out.parent_path() / folder / (name + ".html"));
    file << design_sheet_html(sheet);
    file.commit();
    links[sheet.design.name] = folder + "/" + name + ".html";
  }
  return links;
}

std::string optimize_section(const CellData& c, Pictures& pictures) {
  LineChart chart;
  const json& study = c.cell.definition.at("study");
  const std::string method = study.value("method", "nelder-mead");
  chart.title = "Optimisation (" + method + "): " + c.cell.object + ", " + c.cell.task + ", from " + c.cell.design;
  chart.x_label = "evaluation";
  chart.y_label = "Q";
  chart.y_max = NAN;
  // Evaluations with fewer grasps (successive halving's early rounds, coarse stages) are drawn apart: their Q is
  // noisier, and the best is taken over the full count only.
  const std::size_t full = study.value("grasps", std::size_t{0});
  Series q{"Q with its interval", "#3b7dd8", {}, {}, {}, {}}, coarse{"Q with fewer grasps", "#9a9a9a", {}, {}, {}, {}},
      best{"best so far (full count)", "#000000", {}, {}, {}, {}};
  Series infeasible{"infeasible (broke a floor; Q 0)", "#d43c33", {}, {}, {}, {}};
  double b = 0;
  int last = -1;
  for (const CellEvaluation& l : c.links) {
    if (l.label.value("number", 0) == last) continue;  // a family's other members of the same evaluation
    last = l.label.value("number", 0);
    const double v = l.label.value("Q", 0.0);
    const bool reduced = l.label.value("grasps", full) < full;
    Series& s = l.label.contains("infeasible") ? infeasible : reduced ? coarse : q;
    s.x.push_back(l.label.value("number", 0));
    s.y.push_back(v);
    s.low.push_back(l.label.value("Q_low", v));
    s.high.push_back(l.label.value("Q_high", v));
    if (reduced) continue;
    b = std::max(b, v);
    best.x.push_back(l.label.value("number", 0));
    best.y.push_back(b);
  }
  chart.series = {q, best};
  if (!coarse.x.empty()) chart.series.insert(chart.series.begin(), coarse);
  if (!infeasible.x.empty()) chart.series.push_back(infeasible);
  const json& r = c.cell.result;
  std::string out = "<div class=grid>" + figure(svg_line_chart(chart), "Q of every evaluation (seeds first) with its interval (Q at the indices' interval ends), and the best so far.");
  for (const char* which : {"start", "best"}) {
    const json& t = r.at(which);
    std::string params;
    for (const json& pj : c.cell.definition.at("study").at("params")) {
      const std::string p = pj;
      params += p + " " + short_number(t.at("design").at(p)) + ", ";
    }
    out += figure(img(pictures.fingers(r.value(std::string(which) + "_fingers", json())), which),
                  std::string(which == std::string("start") ? "Before" : "After") + " (evaluation " +
                      std::to_string(t.at("number").get<int>()) + "): " + html_escape(params) + "Q " + fixed(t.at("Q"), 4) +
                      (t.contains("Q_low") ? " [" + fixed(t.at("Q_low"), 4) + ", " + fixed(t.at("Q_high"), 4) + "]" : ""));
  }
  return out + "</div>";
}

// A family's result: per member, the family design's indices beside the member's optimum found alone (a single-cell
// optimize study of the same object and task in this experiment), as radars and a table: what the compromise costs.
std::string family_section(const CellData& c, const std::vector<CellData>& cells, Pictures& pictures) {
  const json& r = c.cell.result;
  std::string names, rows, figs;
  for (const json& m : r.at("members")) names += (names.empty() ? "" : ", ") + m.at("name").get<std::string>();
  for (const json& m : r.at("members")) {
    const std::string name = m.at("name");
    const json* alone = nullptr;  // the best single-cell optimum of this member, with its indices
    std::string alone_study;
    for (const CellData& o : cells) {
      if (o.cell.kind != StudyKind::optimize || o.cell.result.value("family", false) ||
          o.cell.object + "/" + o.cell.task != name)
        continue;
      for (std::size_t i = 0; i < o.links.size(); ++i)
        if (o.links[i].label.value("number", -1) == o.cell.result.at("best").value("number", -2) &&
            (!alone || o.evaluations[i].indices.at("Q").get<double>() > (*alone).at("Q").get<double>())) {
          alone = &o.evaluations[i].indices;
          alone_study = o.cell.study;
        }
    }
    const json& fam = m.at("best");
    RadarChart chart;
    chart.title = name;
    for (const char* k : kIndexNames) chart.axes.push_back(std::string(k) == "zeta" ? "ζ" : k);
    Series f{"family design", kPalette[1], {}, {}, {}, {}}, a{"optimised alone", kPalette[0], {}, {}, {}, {}};
    for (const char* k : kIndexNames) {
      const double best = std::max(index_value(fam, k), alone ? index_value(*alone, k) : 0.0);
      f.y.push_back(best > 0 ? index_value(fam, k) / best : 0.0);
      a.y.push_back(alone && best > 0 ? index_value(*alone, k) / best : NAN);
    }
    chart.series = {f};
    if (alone) chart.series.push_back(a);
    figs += figure(svg_radar_chart(chart), html_escape(name) + ": the family design's indices" +
                                               (alone ? " beside the optimum found alone" : "") + " (1 = the better).");
    const double q = fam.at("Q").get<double>();
    rows += "<tr><td>" + html_escape(name) + "</td><td>" + fixed(m.at("weight").get<double>(), 2) + "</td><td>" +
            fixed(q, 4) + "</td>" + interval_cell(fam.at("S")) + interval_cell(fam.at("W")) + interval_cell(fam.at("A")) +
            interval_cell(fam.at("C")) + "<td>" +
            (alone ? fixed((*alone).at("Q").get<double>(), 4) + " <small>(" + html_escape(alone_study) + ")</small>" : "—") +
            "</td><td>" + (alone ? fixed((*alone).at("Q").get<double>() - q, 4) : "—") + "</td></tr>";
  }
  std::size_t infeasible = 0;
  std::string first_rule;
  for (const CellEvaluation& l : c.links)
    if (l.label.contains("infeasible") && l.label.value("member", "") == r.at("members").at(0).value("name", "")) {
      if (infeasible++ == 0) first_rule = l.label.at("infeasible");
    }
  std::string floors;
  const json floor_list = c.cell.definition.at("study").value("floors", json::object());  // a value: items() refers to it
  for (const auto& [member, f] : floor_list.items())
    for (const auto& [index, v] : f.items()) floors += (floors.empty() ? "" : ", ") + index + " ≥ " + fixed(v, 3) + " on " + member;
  return "<h3>One design for " + html_escape(names) + " (" + html_escape(r.value("combine", std::string())) +
         ")</h3><p>" + (floors.empty() ? std::string("No floors.") : "Floors: " + html_escape(floors) + ". ") +
         (infeasible ? std::to_string(infeasible) + " evaluations broke a floor and score 0 (the first: " +
                           html_escape(first_rule) + ")."
                     : std::string(floors.empty() ? "" : "No evaluation broke one.")) +
         "</p><table><tr><th>member</th><th>weight</th><th>Q of the family design</th><th>S</th><th>W</th><th>A</th>"
         "<th>C</th><th>Q optimised alone</th><th>what the compromise costs (ΔQ)</th></tr>" +
         rows + "</table><div class=grid>" + figs + "</div>" + optimize_section(c, pictures);
}

}  // namespace

std::string html_escape(const std::string& text) { return xml_escape(text); }

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string figure(const std::string& content, const std::string& caption) {
  return "<figure>" + content + "<figcaption>" + caption + "</figcaption></figure>";
}

std::string img(const std::string& uri, const std::string& alt) {
  return uri.empty() ? "" : "<img src=\"" + uri + "\" alt=\"" + html_escape(alt) + "\">";
}

std::string interval_cell(const json& i) {
  return "<td title=\"95% interval, n=" + std::to_string(i.at("n").get<long long>()) + "\">" + fixed(i.at("value")) +
         " <small>[" + fixed(i.at("low")) + ", " + fixed(i.at("high")) + "]</small></td>";
}

void write_report(const ResultsDb& db, const std::string& experiment, const std::filesystem::path& out,
                  const ReportOptions& options) {
  const std::vector<std::string> keys = db.experiment_cells(experiment);
  if (keys.empty()) throw InputError(db.path().string() + ": no experiment '" + experiment + "' in the database");
  std::vector<CellData> cells;
  for (const std::string& key : keys) {
    auto cell = db.cell(key);
    if (!cell) continue;
    CellData d{*cell, db.cell_evaluations(key), {}};
    for (const CellEvaluation& l : d.links) {
      auto e = db.evaluation(l.evaluation);
      if (!e) throw InputError(db.path().string() + ": cell " + key + " names evaluation " + l.evaluation + ", which is missing");
      d.evaluations.push_back(std::move(*e));
    }
    cells.push_back(std::move(d));
  }
  Pictures pictures(db, options.snapshot_width, options.snapshot_height, options.draw);
  SceneViews views(pictures, options.draw);
  std::string h = "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><meta name=\"viewport\" "
                  "content=\"width=device-width\"><title>GripperLab: " + html_escape(experiment) +
                  "</title><style>" + kStyle + kFilmstripStyle + "</style></head><body>";
  h += "<h1>GripperLab experiment <code>" + html_escape(experiment) + "</code></h1>";
  h += "<p>" + std::to_string(cells.size()) + " of " + std::to_string(keys.size()) + " cells complete" +
       (cells.size() < keys.size() ? " (the rest have not run yet, or ran in shards not merged in)" : "") +
       ". <small id=\"image-check\">images: not checked</small></p>";

  const std::map<std::string, std::string> sheets = write_sheets(db, experiment, cells, out, options.sheets);
  // Scenes and designs, once each.
  std::string scenes, designs;
  std::set<std::string> seen_scenes, seen_designs;
  for (const CellData& c : cells) {
    const json& def = c.cell.definition;
    if (seen_scenes.insert(c.cell.object + "/" + c.cell.task).second && def.contains("scene"))
      scenes += figure(img(pictures.scene(def.at("scene")), "scene"), "Task <b>" + html_escape(c.cell.task) + "</b>, object " +
                                                                     html_escape(c.cell.object) + ", scene " +
                                                                     html_escape(def.at("scene").value("name", std::string())));
    if (seen_designs.insert(c.cell.design).second && def.contains("fingers")) {
      std::string params;
      for (const auto& [k, v] : def.at("design").items())
        if (k != "name" && v.is_number() && v.get<double>() != 0) params += k + " " + short_number(v) + ", ";
      const auto sheet = sheets.find(c.cell.design);
      designs += figure(img(pictures.fingers(def.at("fingers")), c.cell.design),
                        "<b>" + html_escape(c.cell.design) + "</b>: " + html_escape(params) +
                            (sheet == sheets.end() ? "" : " <a href=\"" + html_escape(sheet->second) + "\">design sheet</a>"));
    }
  }
  if (!scenes.empty()) h += "<h2>Scenes</h2><div class=grid>" + scenes + "</div>";
  if (!designs.empty()) h += "<h2>Finger designs</h2><div class=grid>" + designs + "</div>";

  std::string rows;
  std::vector<const CellData*> evaluates;
  for (const CellData& c : cells) {
    if (c.cell.kind == StudyKind::evaluate) evaluates.push_back(&c);
    if (c.cell.kind == StudyKind::sweep) continue;
    const std::string name = html_escape(c.cell.study + " / " + c.cell.object + " / " + c.cell.task + " / " + c.cell.design);
    for (std::size_t i = 0; i < c.links.size(); ++i) rows += evaluation_row(name, c.links[i], c.evaluations[i]);
  }
  if (!rows.empty())
    h += "<h2>Quality indices</h2><table><tr><th>cell (study / object / task / design)</th><th>point</th><th>S</th>"
         "<th>R</th><th>C</th><th>W</th><th>A</th><th>V</th><th>ζ</th><th>Q</th><th>outcomes</th><th>s</th></tr>" +
         rows + "</table><p><small>Intervals: 95 % (Wilson for S, R, C; bootstrap for W, A). Hover a value for n.</small></p>";
  if (!evaluates.empty()) h += radar_section(evaluates);

  std::vector<GraspCell> grasp_cells;
  for (const CellData* c : evaluates)
    if (!c->evaluations.empty() && c->evaluations[0].summary.value("valid", true))
      grasp_cells.push_back({&c->cell, &c->evaluations[0]});
  std::string grasp_figs;
  for (std::size_t i = 0; i < grasp_cells.size() && i < options.max_grasp_pictures; ++i) {
    const GraspCell& c = grasp_cells[i];
    const json& def = c.cell->definition;
    if (!def.contains("scene")) continue;
    const std::vector<StoredGrasp> grasps = db.grasp_summaries(c.evaluation->key);
    const std::string label = html_escape(c.cell->task + ", " + c.cell->design);
    grasp_figs += "<h3>" + html_escape(c.cell->design + " on " + c.cell->object + ", task " + c.cell->task) +
                  "</h3><div class=grid>" +
                  figure(img(pictures.targets(def.at("scene"), grasps), "targets"),
                         "Grasp targets on the object, " + label + ", coloured by outcome (green success, orange "
                         "interference, red failure, grey unstable).") +
                  grasp_gallery(db, c, grasps, pictures, views) + "</div>";
  }
  if (!grasp_cells.empty())
    h += "<h2>Grasps</h2><p><small id=\"film-check\">filmstrips: not checked</small> <small id=\"view-check\">" +
         std::string(views.count() ? "3D views: not checked" : scene_views_built() ? "" : "3D views: this gripperlab "
                     "was built without three.js") + "</small></p>" +
         outcome_breakdown(grasp_cells) + grasp_figs;

  std::string slices, sweeps, optimisations;
  std::set<std::string> nominal_drawn;
  for (const CellData& c : cells) {
    if (is_slice(c.cell.kind)) slices += slice_section(c);
    if (c.cell.kind == StudyKind::sweep) sweeps += sweep_section(c, db, pictures, nominal_drawn);
    if (c.cell.kind == StudyKind::optimize)
      optimisations += c.cell.result.value("family", false) ? family_section(c, cells, pictures)
                                                             : optimize_section(c, pictures);
  }
  if (!slices.empty()) h += "<h2>Index landscapes</h2>" + slices;
  if (!sweeps.empty()) h += "<h2>Success spaces</h2>" + transitions_table(cells) + "<div class=grid>" + sweeps + "</div>";
  if (!optimisations.empty()) h += "<h2>Optimisations</h2>" + optimisations;

  h += "<h2>Runs</h2><table><tr><th>shard</th><th>threads</th><th>versions</th><th>cells run / cached / failed</th>"
       "<th>grasps simulated</th><th>s</th></tr>";
  for (const auto& r : db.runs()) {  // simulation: the code version every cached result's key carries
    if (r.value("experiment", std::string()) != experiment) continue;
    h += "<tr><td>" + html_escape(r.value("shard", std::string())) + "</td><td>" + std::to_string(r.value("threads", 0)) +
         "</td><td>gripperlab " + html_escape(r.value("gripperlab", std::string("?"))) + ", " +
         html_escape(r.value("simulation", std::string())) + "</td><td>" +
         std::to_string(r.value("cells_done", 0)) + " / " + std::to_string(r.value("cells_cached", 0)) + " / " +
         std::to_string(r.value("cells_failed", 0)) + "</td><td>" + std::to_string(r.value("grasps_simulated", 0)) +
         "</td><td>" + fixed(r.value("seconds", 0.0), 1) + "</td></tr>";
  }
  h += "</table><details><summary>Experiment file</summary><pre>" + html_escape(db.experiment_text(experiment)) +
       "</pre></details>" + kFilmstripScript + kImageCheck + views.scripts() + "</body></html>\n";
  // All or nothing: a kill or a full disk leaves the old report or the new one, never a part.
  OutputFile file(out, true);
  file << h;
  file.commit();
}

}  // namespace glab
