#include "runner/context_io.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

#include "geometry/errors.hpp"
#include "geometry/objects.hpp"

namespace glab {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string at(const std::string& source, const YAML::Node& node) {
  return source + ":" + std::to_string(node.Mark().line + 1);
}

// A YAML map whose keys are checked against the allowed ones and whose values are read with clear errors.
class StrictMap {
 public:
  StrictMap(const YAML::Node& node, std::string source, std::string what, std::set<std::string> allowed)
      : node_(node), source_(std::move(source)), what_(std::move(what)) {
    if (!node.IsMap()) throw InputError(at(source_, node) + ": " + what_ + " must be a map");
    for (const auto& item : node) {
      const auto key = item.first.as<std::string>();
      if (!allowed.count(key)) {
        std::string keys;
        for (const auto& k : allowed) keys += (keys.empty() ? "" : ", ") + k;
        throw InputError(at(source_, item.first) + ": unknown key '" + key + "' in " + what_ + "; rule: one of " +
                         keys);
      }
    }
  }
  bool has(const std::string& key) const { return static_cast<bool>(node_[key]); }
  YAML::Node get(const std::string& key) const { return node_[key]; }
  const std::string& source() const { return source_; }

  double number(const std::string& key, double fallback, double lo = -INFINITY, double hi = INFINITY,
                const char* rule = nullptr) const {
    if (!has(key)) return fallback;
    const double v = parse(node_[key], key);
    if (!(v >= lo && v <= hi)) {
      std::ostringstream msg;
      msg << at(source_, node_[key]) << ": key '" << key << "' = " << v << " is out of range; rule: "
          << (rule ? rule : "") ;
      throw InputError(msg.str());
    }
    return v;
  }
  std::string text(const std::string& key, const std::string& fallback) const {
    if (!has(key)) return fallback;
    if (!node_[key].IsScalar()) throw InputError(at(source_, node_[key]) + ": key '" + key + "': rule: a text value");
    return node_[key].Scalar();
  }
  Eigen::Vector3d vector3(const std::string& key, const Eigen::Vector3d& fallback) const {
    if (!has(key)) return fallback;
    const YAML::Node n = node_[key];
    if (!n.IsSequence() || n.size() != 3)
      throw InputError(at(source_, n) + ": key '" + key + "': rule: a list of 3 numbers, e.g. [0, 0, 0.1]");
    return Eigen::Vector3d(parse(n[0], key), parse(n[1], key), parse(n[2], key));
  }

 private:
  double parse(const YAML::Node& n, const std::string& key) const {
    double v = 0;
    if (n.IsScalar()) {
      const std::string& s = n.Scalar();
      const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
      if (ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(v)) return v;
    }
    throw InputError(at(source_, n) + ": key '" + key + "': '" + (n.IsScalar() ? n.Scalar() : "(not a scalar)") +
                     "' is not a number");
  }
  YAML::Node node_;
  std::string source_, what_;
};

YAML::Node load_yaml(const std::string& text, const std::string& source, const std::string& what) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML (" + e.msg + ")");
  }
  if (!root.IsDefined() || root.IsNull()) throw InputError(source + ": the " + what + " file is empty");
  return root;
}

std::string read_file(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the " + what + " file (no such file or not readable)");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool looks_like_file(const std::string& s) {
  return s.find('/') != std::string::npos || s.find('.') != std::string::npos;
}

Eigen::Isometry3d pose_from(const StrictMap& m) {
  const Eigen::Vector3d rpy = m.vector3("rpy", Eigen::Vector3d::Zero()) * kDeg;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = m.vector3("position", Eigen::Vector3d::Zero());
  return X;
}

Eigen::Isometry3d object_pose(const YAML::Node& node, const std::string& source, const TriangleMesh& mesh) {
  if (node.IsScalar()) {
    if (node.Scalar() == "stable") return stable_resting_pose(mesh);
    if (node.Scalar() == "standing") return standing_pose(mesh);
    throw InputError(at(source, node) + ": pose '" + node.Scalar() +
                     "'; rule: stable, standing or {position: [x, y, z], rpy: [r, p, y]}");
  }
  return pose_from(StrictMap(node, source, "pose", {"position", "rpy"}));
}

}  // namespace

Task parse_task_yaml(const std::string& text, const std::string& source) {
  const YAML::Node root = load_yaml(text, source, "task");
  const StrictMap m(root, source, "the task",
                    {"name", "approach", "approach_tolerance", "uncertainty", "interference_limit"});
  Task task;
  task.name = m.text("name", std::filesystem::path(source).stem().string());
  task.cone_half_angle = m.number("approach_tolerance", 45, 0, 180, "0 <= approach_tolerance <= 180 deg") * kDeg;
  if (m.has("approach")) {
    const YAML::Node a = m.get("approach");
    if (a.IsScalar()) {
      const std::string kind = a.Scalar();
      if (kind == "all") task.approach = Task::Approach::all;
      else if (kind == "top") task.approach = Task::Approach::top;
      else if (kind == "side") task.approach = Task::Approach::side;
      else throw InputError(at(source, a) + ": approach '" + kind +
                            "'; rule: all, top, side or {axis: [x, y, z], half_angle: DEG}");
    } else {
      const StrictMap cone(a, source, "approach", {"axis", "half_angle"});
      task.approach = Task::Approach::cone;
      task.cone_axis_W = cone.vector3("axis", -Eigen::Vector3d::UnitZ());
      if (!(task.cone_axis_W.norm() > 0)) throw InputError(at(source, a) + ": approach axis is zero; rule: a direction");
      task.cone_half_angle = cone.number("half_angle", 45, 0, 180, "0 <= half_angle <= 180 deg") * kDeg;
    }
  }
  if (m.has("uncertainty")) {
    const StrictMap u(m.get("uncertainty"), source, "uncertainty", {"distribution", "position", "angle"});
    const std::string dist = u.text("distribution", "uniform");
    if (dist == "uniform") task.distribution = Task::Distribution::uniform;
    else if (dist == "gaussian") task.distribution = Task::Distribution::gaussian;
    else throw InputError(at(source, u.get("distribution")) + ": distribution '" + dist + "'; rule: uniform or gaussian");
    task.position_spread = u.number("position", task.position_spread, 0, 1, "0 <= position <= 1 m");
    task.angle_spread = u.number("angle", task.angle_spread / kDeg, 0, 180, "0 <= angle <= 180 deg") * kDeg;
  }
  task.interference_limit = m.number("interference_limit", task.interference_limit, 0, INFINITY, "a number >= 0");
  return task;
}

Task load_task(const std::string& name_or_path) {
  if (!looks_like_file(name_or_path)) return builtin_task(name_or_path);
  return parse_task_yaml(read_file(name_or_path, "task"), name_or_path);
}

Scene parse_scene_yaml(const std::string& text, const std::string& source, const SceneObject& target,
                       const LoadOptions& mesh_options) {
  const YAML::Node root = load_yaml(text, source, "scene");
  const StrictMap m(root, source, "the scene", {"name", "table", "target", "neighbours", "obstacles", "friction", "gripper"});
  Scene scene = builtin_scene("table", target);
  scene.name = m.text("name", std::filesystem::path(source).stem().string());
  scene.neighbours.clear();
  if (m.has("table")) {
    const StrictMap t(m.get("table"), source, "table", {"size"});
    scene.table.size = t.vector3("size", scene.table.size);
    if (!(scene.table.size.array() > 0).all()) throw InputError(at(source, t.get("size")) + ": table size; rule: positive");
    scene.table.X_WB = Eigen::Isometry3d::Identity();
    scene.table.X_WB.translation() << 0, 0, -scene.table.size.z() / 2;
  }
  if (m.has("target")) {
    const StrictMap t(m.get("target"), source, "target", {"pose", "mass"});
    if (t.has("pose")) scene.target.X_WO = object_pose(t.get("pose"), source, *target.mesh);
    scene.target.mass = t.number("mass", target.mass, 1e-6, 1e4, "0 < mass <= 10000 kg");
  }
  if (m.has("neighbours")) {
    const YAML::Node list = m.get("neighbours");
    if (!list.IsSequence()) throw InputError(at(source, list) + ": neighbours: rule: a list");
    for (const auto& item : list) {
      const StrictMap n(item, source, "a neighbour", {"offset", "object", "pose", "mass"});
      SceneObject obj = scene.target;
      if (n.has("object")) {
        if (n.has("offset")) throw InputError(at(source, item) + ": a neighbour has either offset or object, not both");
        const ResolvedObject r = resolve_object(n.text("object", ""), mesh_options);
        obj.name = r.name;
        obj.mesh = std::make_shared<const TriangleMesh>(r.mesh);
        obj.X_WO = n.has("pose") ? object_pose(n.get("pose"), source, *obj.mesh) : stable_resting_pose(*obj.mesh);
      } else {
        obj.name = target.name + " (neighbour)";
        obj.X_WO.pretranslate(n.vector3("offset", Eigen::Vector3d::Zero()));
      }
      obj.mass = n.number("mass", obj.mass, 1e-6, 1e4, "0 < mass <= 10000 kg");
      scene.neighbours.push_back(obj);
    }
  }
  if (m.has("obstacles")) {
    const YAML::Node list = m.get("obstacles");
    if (!list.IsSequence()) throw InputError(at(source, list) + ": obstacles: rule: a list");
    for (const auto& item : list) {
      const StrictMap o(item, source, "an obstacle", {"size", "position", "rpy"});
      FixedBox box;
      box.size = o.vector3("size", Eigen::Vector3d::Zero());
      if (!(box.size.array() > 0).all()) throw InputError(at(source, item) + ": obstacle size; rule: three positive lengths");
      box.X_WB = pose_from(o);
      scene.obstacles.push_back(box);
    }
  }
  if (m.has("gripper")) {
    const StrictMap g(m.get("gripper"), source, "gripper", {"base_size", "base_mass"});
    scene.gripper_base.size = g.vector3("base_size", scene.gripper_base.size);
    if (!(scene.gripper_base.size.array() > 0).all())
      throw InputError(at(source, g.get("base_size")) + ": gripper base_size; rule: three positive lengths");
    scene.gripper_base.mass =
        g.number("base_mass", scene.gripper_base.mass, 1e-3, 1e3, "0.001 <= base_mass <= 1000 kg");
  }
  if (m.has("friction")) {
    const StrictMap f(m.get("friction"), source, "friction", {"finger_object", "object_table", "object_object"});
    scene.friction.finger_object = f.number("finger_object", scene.friction.finger_object, 0, 10, "0 <= mu <= 10");
    scene.friction.object_table = f.number("object_table", scene.friction.object_table, 0, 10, "0 <= mu <= 10");
    scene.friction.object_object = f.number("object_object", scene.friction.object_object, 0, 10, "0 <= mu <= 10");
  }
  return scene;
}

Scene load_scene(const std::string& name_or_path, const SceneObject& target, const LoadOptions& mesh_options) {
  if (!looks_like_file(name_or_path)) return builtin_scene(name_or_path, target);
  return parse_scene_yaml(read_file(name_or_path, "scene"), name_or_path, target, mesh_options);
}

}  // namespace glab
