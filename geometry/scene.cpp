#include "geometry/scene.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/errors.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/stable_pose.hpp"

namespace glab {

FingerPair Gripper::finger_pair(double opening) const {
  return custom_fingers ? make_finger_pair(design, opening, *custom_fingers) : make_finger_pair(design, opening);
}

FingerPair Gripper::collision_pair(double opening) const {
  if (custom_fingers) return finger_pair(opening);
  FingerMeshOptions coarse;
  coarse.face_resolution = 2 * std::max(design.length, design.depth);  // one grid cell: only the slope breaks split
  return make_finger_pair(design, opening, coarse);
}

Eigen::Isometry3d Gripper::X_GBase() const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() << 0, 0, -(design.length - design.tcp_offset) - base.size.z() / 2;
  return X;
}

bool Task::allows(const Eigen::Vector3d& approach_W) const {
  const Eigen::Vector3d a = approach_W.normalized();
  switch (approach) {
    case Approach::all: return true;
    case Approach::top: return a.dot(-Eigen::Vector3d::UnitZ()) >= std::cos(cone_half_angle) - 1e-12;
    case Approach::side: return std::abs(a.z()) <= std::sin(cone_half_angle) + 1e-12;
    case Approach::cone: return a.dot(cone_axis_W.normalized()) >= std::cos(cone_half_angle) - 1e-12;
  }
  return false;
}

Task builtin_task(const std::string& name) {
  Task t;
  t.name = name;
  if (name == "all") t.approach = Task::Approach::all;
  else if (name == "top") t.approach = Task::Approach::top;
  else if (name == "side") t.approach = Task::Approach::side;
  else throw InputError("task '" + name + "' is not built in; rule: all, top, side, or a task YAML file");
  return t;
}

std::vector<std::string> builtin_scene_names() { return {"auto", "rotor", "belt", "table"}; }

Eigen::Isometry3d standing_pose(const TriangleMesh& mesh) {
  const Eigen::AlignedBox3d box = mesh.bounding_box();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() << -box.center().x(), -box.center().y(), -box.min().z();
  return X;
}

Eigen::Isometry3d stable_resting_pose(const TriangleMesh& mesh) {
  const auto poses = resting_poses(mesh, compute_mass_properties(mesh).centroid);
  GLAB_ASSERT(!poses.empty());  // some hull facet always supports the centre of mass
  return poses.front().X_WO;
}

Scene builtin_scene(const std::string& requested, const SceneObject& object) {
  std::string name = requested;
  if (name == "auto") name = object.name == "rotorcap" ? "rotor" : "table";
  Scene scene;
  scene.name = name;
  scene.table.size = Eigen::Vector3d(0.5, 0.2, 0.02);
  scene.table.X_WB.translation() << 0, 0, -0.01;
  scene.target = object;
  double spacing = 0;
  if (name == "rotor") {
    scene.target.X_WO = standing_pose(*object.mesh);
    spacing = 0.05;
  } else if (name == "belt") {
    scene.target.X_WO = stable_resting_pose(*object.mesh);
    spacing = 0.125;
    scene.table.size = Eigen::Vector3d(0.6, 0.2, 0.02);
  } else if (name == "table") {
    scene.target.X_WO = stable_resting_pose(*object.mesh);
  } else {
    throw InputError("scene '" + requested + "' is not built in; rule: auto, rotor, belt, table, or a scene YAML file");
  }
  if (spacing > 0)
    for (double dx : {-spacing, spacing}) {
      SceneObject n = scene.target;
      n.name = object.name + (dx < 0 ? " (left neighbour)" : " (right neighbour)");
      n.X_WO.pretranslate(Eigen::Vector3d(dx, 0, 0));
      scene.neighbours.push_back(n);
    }
  return scene;
}

}  // namespace glab
