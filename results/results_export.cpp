// ResultsDb::export_csv: every row named by its cell (study, object, task, design) and its slice point or sweep
// offset, so that a reader can group rows without joining on hashes. Read through the database's public calls only.
#include <algorithm>
#include <charconv>
#include <fstream>
#include <set>

#include "geometry/errors.hpp"
#include "geometry/output_file.hpp"
#include "results/results_export.hpp"

namespace glab {
namespace {

using nlohmann::json;

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// The shortest text that reads back as the same double.
std::string num(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string scalar_text(const json& v) {
  if (v.is_number()) return num(v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  return v.is_null() ? "" : v.dump();
}

// A sweep axis with the unit its values are given in (the experiment file's: m, or degrees for the rotations).
std::string offset_column(const std::string& axis) {
  return "offset_" + axis + (axis == "roll" || axis == "yaw" ? "_deg" : "_m");
}

struct Row {
  StoredCell cell;
  CellEvaluation link;
  StoredEvaluation evaluation;
};

// Every evaluation of every stored cell, by experiment and ordinal.
std::vector<Row> rows_of(const ResultsDb& db) {
  std::vector<Row> rows;
  for (const std::string& key : db.cell_keys()) {
    const std::optional<StoredCell> cell = db.cell(key);
    GLAB_ASSERT(cell);  // cell_keys() gives only the keys of stored rows
    for (const CellEvaluation& link : db.cell_evaluations(key)) {
      std::optional<StoredEvaluation> e = db.evaluation(link.evaluation);
      if (!e) throw InputError(db.path().string() + ": cell " + key + " names evaluation " + link.evaluation +
                               ", which is missing; rule: a results database gripperlab wrote (the file is damaged)");
      rows.push_back({*cell, link, std::move(*e)});
    }
  }
  return rows;
}

const char* const kNameColumns = "experiment,name,study,object,task,design,kind,ordinal";
std::string name_fields(const Row& r) {
  const StoredCell& c = r.cell;
  return csv_field(c.experiment) + "," + csv_field(c.study + "/" + c.object + "/" + c.task + "/" + c.design) + "," +
         csv_field(c.study) + "," + csv_field(c.object) + "," + csv_field(c.task) + "," + csv_field(c.design) + "," +
         study_kind_name(c.kind) + "," + std::to_string(c.ordinal);
}

const char* const kOutcomes[] = {"success", "missed", "dropped", "slipped", "collision", "interference", "unstable"};

void write_evaluations(const std::vector<Row>& rows, std::ostream& ev) {
  const char* indices[] = {"S", "R", "C", "W", "A"};
  std::set<std::string> point_keys, params;
  for (const Row& r : rows) {
    for (const auto& [k, v] : r.link.label.items())
      if (!v.is_structured()) point_keys.insert(k);
    if (r.evaluation.design.is_object())
      for (const auto& [k, v] : r.evaluation.design.items())
        if (k != "name" && v.is_number()) params.insert(k);
  }
  ev << kNameColumns;
  for (const std::string& k : point_keys) ev << ",point_" << k;
  ev << ",cell,evaluation";
  for (const std::string& p : params) ev << "," << p;
  for (const char* k : indices) ev << "," << k << "," << k << "_low," << k << "_high," << k << "_n";
  ev << ",V,zeta,Q";
  for (const char* o : kOutcomes) ev << "," << o;
  ev << ",seconds\n";
  for (const Row& r : rows) {
    ev << name_fields(r);
    for (const std::string& k : point_keys)
      ev << "," << (r.link.label.contains(k) ? csv_field(scalar_text(r.link.label[k])) : "");
    ev << "," << r.cell.key << "," << r.evaluation.key;
    const json& design = r.evaluation.design;
    for (const std::string& p : params)
      ev << "," << (design.is_object() && design.contains(p) ? num(design[p].get<double>()) : "");
    const json& x = r.evaluation.indices;
    const bool has_indices = x.contains("S");
    for (const char* k : indices) {
      if (has_indices)
        ev << "," << num(x.at(k).at("value")) << "," << num(x.at(k).at("low")) << "," << num(x.at(k).at("high")) << ","
           << x.at(k).at("n").get<long long>();
      else
        ev << ",,,,";
    }
    if (has_indices) {
      ev << "," << num(x.at("V")) << "," << num(x.at("zeta")) << "," << num(x.at("Q"));
      for (const char* o : kOutcomes) ev << "," << x.at("outcomes").at(o).get<long long>();
    } else if (x.contains("classes")) {  // a sweep: its outcome counts over the offsets
      ev << ",,,";
      for (const char* o : kOutcomes) {
        long long n = 0;
        for (const auto& [k, v] : x.at("classes").items())
          if (k == o || (std::string(o) == "success" && (k == "aligned" || k == "misaligned")))
            n += v.at("count").get<long long>();
        ev << "," << n;
      }
    } else {
      ev << ",,,,,,,,,,";
    }
    ev << "," << num(r.evaluation.seconds) << "\n";
  }
}

// Every stored value is read with at(): json's const operator[] on a missing key or index is undefined (a damaged
// record read freed memory, the results_db fuzzer's find), where at() throws json's out_of_range, which the commands
// turn into exit 2 naming the file.
void write_grasps(const ResultsDb& db, const std::vector<Row>& rows, std::ostream& gr) {
  std::vector<std::string> axes;  // every sweep axis of the database, in first-seen order
  for (const Row& r : rows)
    if (r.evaluation.summary.contains("offsets"))
      for (const json& a : r.evaluation.summary.at("offsets"))
        if (std::find(axes.begin(), axes.end(), a.at("axis").get<std::string>()) == axes.end())
          axes.push_back(a.at("axis"));
  gr << kNameColumns;
  for (const std::string& a : axes) gr << "," << offset_column(a);
  gr << ",cell,evaluation,round,position,grasp_index,outcome,class,end_reason,before_x,before_y,before_z,before_qw,"
        "before_qx,before_qy,before_qz,after_x,after_y,after_z,after_qw,after_qx,after_qy,after_qz,interference,slip_m,"
        "wrench_epsilon,wrench_volume,sim_time_s,steps,wall_ms\n";
  for (const Row& r : rows) {
    std::vector<std::string> own_axes;
    if (r.evaluation.summary.contains("offsets"))
      for (const json& a : r.evaluation.summary.at("offsets")) own_axes.push_back(a.at("axis"));
    for (const StoredGrasp& g : db.grasp_summaries(r.evaluation.key)) {
      const json& rec = g.record;
      gr << name_fields(r);
      for (const std::string& a : axes) {
        gr << ",";
        const auto at = std::find(own_axes.begin(), own_axes.end(), a) - own_axes.begin();
        if (at == static_cast<std::ptrdiff_t>(own_axes.size()) || !rec.contains("offset")) continue;
        const json& o = rec.at("offset");  // [] for the nominal grasp: offset 0 on every axis
        gr << (o.empty() ? "0" : num(o.at(static_cast<std::size_t>(at)).get<double>()));
      }
      gr << "," << r.cell.key << "," << r.evaluation.key << "," << g.round << "," << g.position << ","
         << (rec.contains("index") ? std::to_string(rec.at("index").get<long long>()) : std::string()) << ","
         << g.outcome << "," << csv_field(rec.value("class", "")) << "," << csv_field(rec.value("end_reason", ""));
      for (const char* pose : {"X_GO_before", "X_GO_after"}) {
        for (int i = 0; i < 3; ++i) gr << "," << num(rec.at(pose).at("position").at(i));
        for (int i = 0; i < 4; ++i) gr << "," << num(rec.at(pose).at("quaternion_wxyz").at(i));
      }
      gr << "," << num(rec.at("interference")) << "," << num(rec.at("slip_m")) << ","
         << num(rec.at("wrench_epsilon")) << ","
         << (rec.contains("wrench_volume") ? num(rec.at("wrench_volume")) : std::string()) << ","
         << num(rec.at("sim_time_s"))
         << "," << rec.at("steps").get<long long>() << "," << num(g.wall_ms) << "\n";
    }
  }
}

nlohmann::json frame_json(const StoredFrame& f) {
  json j = {{"t", f.t}, {"X_WG", pose_to_json(f.X_WG)}, {"X_WO", pose_to_json(f.X_WO)}, {"X_WN", json::array()},
            {"q_right", f.q_right}, {"q_left", f.q_left}};
  if (!f.event.empty()) j["event"] = f.event;
  for (const Eigen::Isometry3d& X : f.X_WN) j["X_WN"].push_back(pose_to_json(X));
  return j;
}

}  // namespace

nlohmann::json keyframes_json(const ResultsDb& db, const std::string& wanted) {
  std::vector<StoredCell> found;
  std::vector<std::string> names;
  for (const std::string& key : db.cell_keys()) {
    std::optional<StoredCell> c = db.cell(key);
    GLAB_ASSERT(c);  // cell_keys() gives only the keys of stored rows
    const std::string name = c->study + "/" + c->object + "/" + c->task + "/" + c->design;
    if (names.empty()) names.push_back(name);
    if (key == wanted || name == wanted) found.push_back(std::move(*c));
  }
  if (found.size() != 1)
    throw InputError(db.path().string() + ": --keyframes '" + wanted + "' matches " + std::to_string(found.size()) +
                     " cells; rule: a cell's key, or its name study/object/task/design" +
                     (found.empty() && !names.empty() ? " (for example " + names.front() + ")" : std::string()));
  const StoredCell& c = found.front();
  json out = {{"cell", c.study + "/" + c.object + "/" + c.task + "/" + c.design}, {"key", c.key},
              {"experiment", c.experiment}, {"study", c.study}, {"object", c.object}, {"task", c.task},
              {"design", c.design}, {"units", "m, s; poses as position and quaternion_wxyz; q: each finger's "
                                              "distance from the gripper's z axis"}};
  json neighbours = json::array();
  if (c.definition.contains("scene"))
    for (const json& n : c.definition.at("scene").at("neighbours")) neighbours.push_back(n.value("name", ""));
  out["neighbours"] = neighbours;
  out["grasps"] = json::array();
  for (const CellEvaluation& link : db.cell_evaluations(c.key)) {
    const std::vector<StoredGrasp> grasps = db.grasp_summaries(link.evaluation);
    for (const StoredKeyframes& k : db.keyframes(link.evaluation)) {
      json g = {{"evaluation", link.evaluation}, {"label", link.label}, {"round", k.round},
                {"position", k.position}, {"outcome", k.outcome}};
      for (const StoredGrasp& sg : grasps)
        if (sg.round == k.round && sg.position == k.position) {
          g["end_reason"] = sg.record.value("end_reason", "");
          if (sg.record.contains("index")) g["grasp_index"] = sg.record.at("index");
          if (sg.record.contains("offset")) g["offset"] = sg.record.at("offset");
        }
      g["frames"] = json::array();
      for (const StoredFrame& f : k.frames) g["frames"].push_back(frame_json(f));
      out["grasps"].push_back(std::move(g));
    }
  }
  return out;
}

void ResultsDb::export_csv(const std::filesystem::path& dir) const {
  // Each file all or nothing: a full disk or a kill keeps the earlier export's file (OutputFile).
  OutputFile ev(dir / "evaluations.csv"), gr(dir / "grasps.csv");
  const std::vector<Row> rows = rows_of(*this);
  write_evaluations(rows, ev.stream());
  write_grasps(*this, rows, gr.stream());
  ev.commit();
  gr.commit();
}

}  // namespace glab
