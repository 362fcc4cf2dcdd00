#include "report/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "geometry/errors.hpp"
#include "report/html_report.hpp"

namespace glab {
namespace {

using nlohmann::json;

// (cell, point) -> the indices as flat (name -> value, interval) entries.
struct Entry {
  double value = 0, low = 0, high = 0;
  bool interval = false;
};
using Flat = std::map<std::string, Entry>;
using Index = std::map<std::pair<std::string, std::string>, Flat>;

Index flatten(const ResultsDb& db, const std::string& experiment) {
  Index out;
  for (const std::string& key : db.experiment_cells(experiment)) {
    const auto cell = db.cell(key);
    if (!cell) continue;
    const std::string name = cell->study + "/" + cell->object + "/" + cell->task + "/" + cell->design;
    for (const CellEvaluation& ce : db.cell_evaluations(key)) {
      const auto e = db.evaluation(ce.evaluation);
      if (!e) continue;
      json label = ce.label;
      for (const char* k : {"Q", "Q_low", "Q_high", "valid", "accepted", "x", "invalid_reason", "repeat_of", "phase"})
        label.erase(k);
      Flat flat;
      // Stored values are read with at(): json's const [] on a missing key is undefined, at() throws json's
      // out_of_range, which the commands turn into exit 2 naming the file (a damaged database, the fuzzer's find).
      const json& x = e->indices;
      if (e->kind == "sweep") {
        for (const auto& [k, v] : x.at("classes").items()) flat["share " + k] = {v.at("share").get<double>(), 0, 0, false};
      } else if (e->summary.value("valid", true)) {
        for (const char* k : {"S", "R", "C", "W", "A"})
          flat[k] = {x.at(k).at("value"), x.at(k).at("low"), x.at(k).at("high"), true};
        for (const char* k : {"V", "zeta", "Q"}) flat[k] = {x.at(k).get<double>(), 0, 0, false};
      }
      out[{name, label.empty() ? std::string() : label.dump()}] = flat;
    }
  }
  return out;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

// "[low, high]" (one snprintf: GCC 12 warns falsely about "[" + std::string concatenations).
std::string bracket(double low, double high) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "[%.4f, %.4f]", low, high);
  return buf;
}

}  // namespace

Comparison compare_results(const ResultsDb& old_db, const ResultsDb& new_db, const std::string& experiment) {
  Comparison c;
  c.experiment = new_db.experiment_named(experiment);
  if (old_db.experiment_cells(c.experiment).empty())
    throw InputError(old_db.path().string() + ": no experiment '" + c.experiment + "' to compare with");
  const Index a = flatten(old_db, c.experiment), b = flatten(new_db, c.experiment);
  for (const auto& [key, old_flat] : a) {
    const auto it = b.find(key);
    if (it == b.end()) {
      c.only_old.push_back(key.first + " " + key.second);
      continue;
    }
    ++c.matched;
    for (const auto& [index, o] : old_flat) {
      const auto n = it->second.find(index);
      if (n == it->second.end() || n->second.value == o.value) continue;
      IndexChange ch{key.first, key.second, index, o.value, n->second.value, o.low, o.high, n->second.low,
                     n->second.high, o.interval, false};
      ch.beyond = o.interval && (n->second.low > o.high || n->second.high < o.low);
      c.changes.push_back(ch);
    }
  }
  for (const auto& [key, flat] : b)
    if (!a.count(key)) c.only_new.push_back(key.first + " " + key.second);
  std::stable_sort(c.changes.begin(), c.changes.end(), [](const IndexChange& x, const IndexChange& y) {
    if (x.beyond != y.beyond) return x.beyond;
    return std::abs(x.new_value - x.old_value) > std::abs(y.new_value - y.old_value);
  });
  return c;
}

std::string comparison_text(const Comparison& c) {
  std::string out = "experiment " + c.experiment + ": " + std::to_string(c.matched) + " evaluations in both, " +
                    std::to_string(c.changes.size()) + " index values changed";
  const auto beyond = std::count_if(c.changes.begin(), c.changes.end(), [](const IndexChange& x) { return x.beyond; });
  out += ", " + std::to_string(beyond) + " beyond their 95 % intervals\n";
  for (const IndexChange& x : c.changes) {
    out += std::string(x.beyond ? "BEYOND " : "       ") + x.cell + (x.point.empty() ? "" : " " + x.point) + "  " +
           x.index + "  " + num(x.old_value) + " -> " + num(x.new_value);
    if (x.has_interval)
      out += "  (old " + bracket(x.old_low, x.old_high) + ", new " + bracket(x.new_low, x.new_high) + ")";
    out += "\n";
  }
  for (const auto& s : c.only_old) out += "only in the old run: " + s + "\n";
  for (const auto& s : c.only_new) out += "only in the new run: " + s + "\n";
  return out;
}

std::string comparison_html(const Comparison& c, const std::string& old_name, const std::string& new_name) {
  std::string h = "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>GripperLab comparison: " +
                  html_escape(c.experiment) + "</title><style>body{font-family:system-ui,sans-serif;margin:2em auto;"
                  "max-width:76em;padding:0 1em}table{border-collapse:collapse;font-size:90%}td,th{border-bottom:1px "
                  "solid #ddd;padding:.3em .6em;text-align:right}td.l,th.l{text-align:left}tr.beyond{background:#fde8e6}"
                  "</style></head><body><h1>Comparison of <code>" + html_escape(c.experiment) + "</code></h1><p>Old: " +
                  html_escape(old_name) + "<br>New: " + html_escape(new_name) + "</p><p>" + std::to_string(c.matched) +
                  " evaluations in both; " + std::to_string(c.changes.size()) + " index values changed.</p>";
  h += "<table><tr><th class=l>cell</th><th class=l>point</th><th>index</th><th>old</th><th>new</th><th>old interval</th>"
       "<th>new interval</th><th class=l></th></tr>";
  for (const IndexChange& x : c.changes)
    h += std::string("<tr") + (x.beyond ? " class=beyond" : "") + "><td class=l>" + html_escape(x.cell) + "</td><td class=l>" +
         html_escape(x.point) + "</td><td>" + html_escape(x.index) + "</td><td>" + num(x.old_value) + "</td><td>" +
         num(x.new_value) + "</td><td>" + (x.has_interval ? bracket(x.old_low, x.old_high) : std::string()) +
         "</td><td>" + (x.has_interval ? bracket(x.new_low, x.new_high) : std::string()) + "</td><td class=l>" +
         (x.beyond ? "moved beyond its interval" : "") + "</td></tr>";
  h += "</table>";
  for (const auto& s : c.only_old) h += "<p>Only in the old run: " + html_escape(s) + "</p>";
  for (const auto& s : c.only_new) h += "<p>Only in the new run: " + html_escape(s) + "</p>";
  return h + "</body></html>\n";
}

}  // namespace glab
