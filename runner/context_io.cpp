#include "runner/context_io.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

#include "geometry/errors.hpp"
#include "geometry/objects.hpp"
#include "runner/detail/yaml_map.hpp"

namespace glab {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Isometry3d pose_from(const StrictMap& m) {
  const Eigen::Vector3d rpy = m.vector3("rpy", Eigen::Vector3d::Zero());
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = rotation_from_rpy_degrees(rpy.x(), rpy.y(), rpy.z());
  X.translation() = m.vector3("position", Eigen::Vector3d::Zero());
  return X;
}

Eigen::Isometry3d object_pose(const YAML::Node& node, const std::string& source, const TriangleMesh& mesh) {
  if (node.IsScalar()) {
    if (node.Scalar() == "stable") return stable_resting_pose(mesh);
    if (node.Scalar() == "standing") return standing_pose(mesh);
    throw InputError(yaml_at(source, node) + ": pose '" + node.Scalar() +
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
      else throw InputError(yaml_at(source, a) + ": approach '" + kind +
                            "'; rule: all, top, side or {axis: [x, y, z], half_angle: DEG}");
    } else {
      const StrictMap cone(a, source, "approach", {"axis", "half_angle"});
      task.approach = Task::Approach::cone;
      const Eigen::Vector3d axis = cone.vector3("axis", -Eigen::Vector3d::UnitZ());
      // Scaled by its largest component before normalizing: the norm of [1e200, 1e200, 0] overflows, of 1e-200's
      // underflows.
      const double largest = axis.cwiseAbs().maxCoeff();
      if (!(largest > 0)) throw InputError(cone.at("axis") + ": approach axis is zero; rule: a direction");
      task.cone_axis_W = (axis / largest).normalized();
      task.cone_half_angle = cone.number("half_angle", 45, 0, 180, "0 <= half_angle <= 180 deg") * kDeg;
    }
  }
  if (m.has("uncertainty")) {
    const StrictMap u(m.get("uncertainty"), source, "uncertainty", {"distribution", "position", "angle"});
    const std::string dist = u.text("distribution", "uniform");
    if (dist == "uniform") task.distribution = Task::Distribution::uniform;
    else if (dist == "gaussian") task.distribution = Task::Distribution::gaussian;
    else throw InputError(yaml_at(source, u.get("distribution")) + ": distribution '" + dist + "'; rule: uniform or gaussian");
    task.position_spread = u.number("position", task.position_spread, 0, 1, "0 <= position <= 1 m");
    task.angle_spread = u.number("angle", task.angle_spread / kDeg, 0, 180, "0 <= angle <= 180 deg") * kDeg;
  }
  task.interference_limit = m.number("interference_limit", task.interference_limit, 0, INFINITY, "a number >= 0");
  return task;
}

Task load_task(const std::string& name_or_path) {
  if (!looks_like_path(name_or_path)) return builtin_task(name_or_path);
  return parse_task_yaml(read_text_file(name_or_path, "task"), name_or_path);
}

namespace {

// Bodies may touch at the start (an object resting on the table) but not overlap: a simulation that starts with a
// body inside another pushes them apart with forces no real cell has.
constexpr double kOverlapTolerance = 0.5e-3;  // m

void require_apart(const Scene& scene, const std::string& source) {
  if (const auto o = deepest_interpenetration(scene, kOverlapTolerance)) {
    char rest[160];
    std::snprintf(rest, sizeof rest, " overlap by %s%.1f mm as placed; rule: bodies start apart (overlapping at most "
                  "%g mm)", o->at_least ? "at least " : "", o->depth * 1e3, kOverlapTolerance * 1e3);
    throw InputError(source + ": " + o->a + " and " + o->b + rest);
  }
}

}  // namespace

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
    if (!(scene.table.size.array() > 0).all()) throw InputError(yaml_at(source, t.get("size")) + ": table size; rule: positive");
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
    if (!list.IsSequence()) throw InputError(yaml_at(source, list) + ": neighbours: rule: a list");
    for (const auto& item : list) {
      const StrictMap n(item, source, "a neighbour", {"offset", "object", "pose", "mass"});
      SceneObject obj = scene.target;
      if (n.has("object")) {
        if (n.has("offset")) throw InputError(yaml_at(source, item) + ": a neighbour has either offset or object, not both");
        const ResolvedObject r = resolve_object(n.text("object", ""), mesh_options);
        try {
          require_simulatable(r, "neighbour");
        } catch (const InputError& e) {
          throw InputError(n.at("object") + ": " + e.what());
        }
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
    if (!list.IsSequence()) throw InputError(yaml_at(source, list) + ": obstacles: rule: a list");
    for (const auto& item : list) {
      const StrictMap o(item, source, "an obstacle", {"size", "position", "rpy"});
      FixedBox box;
      box.size = o.vector3("size", Eigen::Vector3d::Zero());
      if (!(box.size.array() > 0).all()) throw InputError(yaml_at(source, item) + ": obstacle size; rule: three positive lengths");
      box.X_WB = pose_from(o);
      scene.obstacles.push_back(box);
    }
  }
  if (m.has("gripper")) {
    const StrictMap g(m.get("gripper"), source, "gripper", {"base_size", "base_mass"});
    scene.gripper_base.size = g.vector3("base_size", scene.gripper_base.size);
    if (!(scene.gripper_base.size.array() > 0).all())
      throw InputError(yaml_at(source, g.get("base_size")) + ": gripper base_size; rule: three positive lengths");
    scene.gripper_base.mass =
        g.number("base_mass", scene.gripper_base.mass, 1e-3, 1e3, "0.001 <= base_mass <= 1000 kg");
  }
  if (m.has("friction")) {
    const StrictMap f(m.get("friction"), source, "friction", {"finger_object", "object_table", "object_object"});
    scene.friction.finger_object = f.number("finger_object", scene.friction.finger_object, 0, 10, "0 <= mu <= 10");
    scene.friction.object_table = f.number("object_table", scene.friction.object_table, 0, 10, "0 <= mu <= 10");
    scene.friction.object_object = f.number("object_object", scene.friction.object_object, 0, 10, "0 <= mu <= 10");
  }
  require_apart(scene, source);
  return scene;
}

std::vector<std::string> scene_mesh_files(const std::string& text, const std::string& source) {
  const YAML::Node root = load_yaml(text, source, "scene");
  std::vector<std::string> files;
  if (!root.IsMap() || !root["neighbours"] || !root["neighbours"].IsSequence()) return files;
  for (const auto& item : root["neighbours"])
    if (item.IsMap() && item["object"] && item["object"].IsScalar() && looks_like_path(item["object"].Scalar()))
      files.push_back(item["object"].Scalar());
  return files;
}

Scene load_scene(const std::string& name_or_path, const SceneObject& target, const LoadOptions& mesh_options) {
  if (!looks_like_path(name_or_path)) {
    Scene scene = builtin_scene(name_or_path, target);
    require_apart(scene, "scene " + name_or_path);  // copies of a large part laid out closer than its size
    return scene;
  }
  return parse_scene_yaml(read_text_file(name_or_path, "scene"), name_or_path, target, mesh_options);
}

}  // namespace glab
