#include "runner/design_sheets.hpp"

#include <set>

#include "geometry/errors.hpp"
#include "geometry/feasibility.hpp"
#include "geometry/finger_mount.hpp"
#include "runner/design_io.hpp"
#include "sim/evaluation.hpp"

namespace glab {

namespace {

FingerDesign stored_design(const nlohmann::json& j) {
  FingerDesign d;
  d.name = j.at("name").get<std::string>();
  for (const ParameterInfo& p : finger_parameters()) set_user_value(d, p, j.at(p.name).get<double>());
  return d;
}

}  // namespace

std::vector<DesignSheet> design_sheets(const ResultsDb& db, const std::string& experiment) {
  std::vector<DesignSheet> sheets;
  std::set<std::string> seen;
  for (const std::string& key : db.experiment_cells(experiment)) {
    const auto cell = db.cell(key);
    if (!cell || seen.count(cell->design)) continue;
    const nlohmann::json& def = cell->definition;
    if (!def.contains("fingers") || def.at("fingers").is_null() || def.at("context").value("molded", false)) continue;
    seen.insert(cell->design);
    DesignSheet s;
    try {
      s.design = stored_design(def.at("design"));
      s.design.name = cell->design;  // the report links each sheet by its cells' design
      if (def.at("fingers").contains("mount")) s.mount = mount_from_json(def.at("fingers").at("mount"));
      s.limits.stress_limit = def.at("context").at("stress_limit").get<double>();
      s.limits.max_volume = def.at("context").at("volume_limit_cm3").get<double>() * 1e-6;
    } catch (const nlohmann::json::exception& e) {
      throw InputError(db.path().string() + ": cell " + key + ": its stored design or mount is damaged (" + e.what() +
                       "); rule: a results database gripperlab wrote");
    }
    validate(s.mount, s.design);
    s.feasibility = evaluate_feasibility(s.design, make_finger_mesh(s.design), s.limits, mount_volume(s.design, s.mount));
    s.made_by = std::string("gripperlab ") + GRIPPERLAB_VERSION + " (" + kSimulationVersion + "), experiment " +
                experiment + ", cell " + cell->study + "/" + cell->object + "/" + cell->task + "/" + cell->design;
    sheets.push_back(std::move(s));
  }
  return sheets;
}

}  // namespace glab
