#include "geometry/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "geometry/errors.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/signed_distance.hpp"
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

Eigen::Isometry3d Gripper::X_GJ() const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() << 0, 0, -(design.length - design.tcp_offset) - body.mount.thickness;
  return X;
}

TriangleMesh Gripper::body_G() const { return body.surface(X_GJ()); }

std::pair<CollisionShape, Eigen::Isometry3d> Gripper::body_collision() const {
  if (const BodyPart* box = body.single_box()) return {CollisionShape::box(box->size), X_GJ() * box->X_JP};
  return {CollisionShape::from_mesh(body.surface()), X_GJ()};
}

void validate(const Gripper& gripper) {
  validate(gripper.design);
  validate(gripper.body);
  try {
    validate(gripper.body.mount, gripper.design);
  } catch (const InputError& e) {
    throw InputError(gripper.body.source + ": " + e.what());  // the gripper file the mount is written in
  }
  auto g = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return std::string(buf);
  };
  if (gripper.design.stroke > gripper.body.max_stroke)
    throw InputError("design '" + gripper.design.name + "': stroke " + g(gripper.design.stroke) +
                     " m exceeds the jaw travel of the gripper body (" + gripper.body.source + ", max_stroke " +
                     g(gripper.body.max_stroke) + " m); rule: stroke <= max_stroke");
  // The body may touch the fingers' bases (they stand on its mounting plane) but not reach into them anywhere along
  // the jaws' travel: the fingers are tested 0.1 mm clear of the plane, closed, half open and open.
  const auto [body_shape, X_GB] = gripper.body_collision();
  Eigen::Isometry3d lift = Eigen::Isometry3d::Identity();
  lift.translation().z() = 1e-4;
  const double d_min = gripper.design.min_opening(), d_max = gripper.design.max_opening();
  for (const double opening : {d_min, (d_min + d_max) / 2, d_max}) {
    const FingerPair pair = gripper.collision_pair(opening);
    const CollisionShape right = CollisionShape::from_mesh(pair.right_F), left = CollisionShape::from_mesh(pair.left_L);
    if (collide(body_shape, X_GB, right, lift * pair.X_GR) || collide(body_shape, X_GB, left, lift * pair.X_GL))
      throw InputError(gripper.body.source + ": the gripper body reaches into the fingers of design '" +
                       gripper.design.name + "' at an opening of " + g(opening * 1e3) + " mm; rule: the body stays " +
                       "behind the jaws' mounting plane (z <= 0 in the jaw frame) wherever the fingers travel");
  }
}

std::vector<Clearance> gripper_clearances(const Scene& scene, const Gripper& gripper, const Eigen::Isometry3d& X_WG) {
  const FingerPair open = gripper.collision_pair(gripper.design.max_opening());
  const auto [body_shape, X_GB] = gripper.body_collision();
  const CollisionShape right = CollisionShape::from_mesh(open.right_F), left = CollisionShape::from_mesh(open.left_L);
  struct Other {
    std::string name;
    CollisionShape shape;
    Eigen::Isometry3d X_W;
  };
  std::vector<Other> others;
  others.push_back({"table", CollisionShape::box(scene.table.size), scene.table.X_WB});
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i)
    others.push_back({"obstacle " + std::to_string(i + 1), CollisionShape::box(scene.obstacles[i].size),
                      scene.obstacles[i].X_WB});
  for (std::size_t i = 0; i < scene.neighbours.size(); ++i)
    others.push_back({"neighbour " + std::to_string(i + 1) + " " + scene.neighbours[i].name,
                      CollisionShape::from_mesh(*scene.neighbours[i].mesh), scene.neighbours[i].X_WO});
  std::vector<Clearance> out;
  for (const Other& o : others) {
    out.push_back({"gripper body", o.name, distance(body_shape, X_WG * X_GB, o.shape, o.X_W)});
    out.push_back({"open fingers", o.name,
                   std::min(distance(right, X_WG * open.X_GR, o.shape, o.X_W),
                            distance(left, X_WG * open.X_GL, o.shape, o.X_W))});
  }
  return out;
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

namespace {

Eigen::AlignedBox3d world_box(const Eigen::AlignedBox3d& box, const Eigen::Isometry3d& X_WB) {
  Eigen::AlignedBox3d out;
  for (int c = 0; c < 8; ++c) out.extend(X_WB * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
  return out;
}

}  // namespace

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
  // A part wider than the paper's stands its copies 5 mm apart, and the table grows to hold them: the scenes' spacings
  // are the paper's for its parts, and copies of a wider one overlapped.
  const Eigen::Vector3d size_W = world_box(object.mesh->bounding_box(), scene.target.X_WO).sizes();
  if (spacing > 0) spacing = std::max(spacing, size_W.x() + 5e-3);
  scene.table.size.x() = std::max(scene.table.size.x(), 2 * spacing + size_W.x() + 0.05);
  scene.table.size.y() = std::max(scene.table.size.y(), size_W.y() + 0.05);
  if (spacing > 0)
    for (double dx : {-spacing, spacing}) {
      SceneObject n = scene.target;
      n.name = object.name + (dx < 0 ? " (left neighbour)" : " (right neighbour)");
      n.X_WO.pretranslate(Eigen::Vector3d(dx, 0, 0));
      scene.neighbours.push_back(n);
    }
  return scene;
}

namespace {

// A body of the overlap test: its signed distance (negative inside) at a world point, and its world bounding box.
struct OverlapBody {
  std::string name;
  Eigen::AlignedBox3d box_W;
  bool movable = false;
  double band = INFINITY;  // distances are exact up to this depth
  std::function<double(const Eigen::Vector3d&)> distance_W;
};

OverlapBody mesh_body(const std::string& name, const SceneObject& o) {
  OverlapBody b;
  b.name = name;
  b.movable = true;
  const Eigen::AlignedBox3d box_O = o.mesh->bounding_box();
  b.box_W = world_box(box_O, o.X_WO);
  const double cell = SignedDistanceField::fitted_cell(box_O.sizes(), 1e-3);
  const auto field = SignedDistanceField::shared(*o.mesh, cell, SignedDistanceField::contact_band(cell));
  b.band = field->band();
  const Eigen::Isometry3d X_OW = o.X_WO.inverse();
  b.distance_W = [field, X_OW](const Eigen::Vector3d& p_W) { return field->distance(X_OW * p_W); };
  return b;
}

OverlapBody box_body(const std::string& name, const FixedBox& f) {
  OverlapBody b;
  b.name = name;
  const Eigen::Vector3d half = f.size / 2;
  b.box_W = world_box(Eigen::AlignedBox3d(-half, half), f.X_WB);
  const Eigen::Isometry3d X_BW = f.X_WB.inverse();
  b.distance_W = [half, X_BW](const Eigen::Vector3d& p_W) {  // the exact signed distance of a box
    const Eigen::Vector3d q = (X_BW * p_W).cwiseAbs() - half;
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
  };
  return b;
}

// The grid points of `overlap` in [lo, hi) (indices per axis), searched for the deepest point inside both bodies.
// A block is skipped when no point of it can be deeper than `deepest`: signed distances change by at most kSlope
// times the distance moved (a box's exact distance by 1; a field's trilinear interpolation of clamped node
// distances by at most sqrt(3), its 16-bit rounding included), so at a point within r of the block's centre c,
// min(-da, -db) <= min(-da(c), -db(c)) + kSlope r. The answer is the whole grid's, to the bit: the maximum does not
// depend on the order the points are visited in. A block of at most 4^3 points is searched point by point. The
// search ends once a point is `cap` deep: the fields' distances are exact only to their bands, so no deeper answer
// exists (overlap reports "at least" that depth).
struct OverlapGrid {
  const OverlapBody& a;
  const OverlapBody& b;
  Eigen::Vector3d origin;
  double step;
  double cap;
  Eigen::Vector3d point(int i, int j, int k) const { return origin + step * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5); }

  void search(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi, double& deepest) const {
    constexpr double kSlope = 2;
    if (deepest >= cap) return;
    const Eigen::Vector3d p_lo = point(lo.x(), lo.y(), lo.z()), p_hi = point(hi.x() - 1, hi.y() - 1, hi.z() - 1);
    const Eigen::Vector3d c = (p_lo + p_hi) / 2;
    const double r = (p_hi - p_lo).norm() / 2;
    if (std::min(-a.distance_W(c), -b.distance_W(c)) + kSlope * r <= deepest) return;
    const Eigen::Vector3i size = hi - lo;
    if (size.maxCoeff() <= 4) {
      for (int k = lo.z(); k < hi.z(); ++k)
        for (int j = lo.y(); j < hi.y(); ++j)
          for (int i = lo.x(); i < hi.x(); ++i) {
            const Eigen::Vector3d p = point(i, j, k);
            const double da = a.distance_W(p);
            if (da >= -deepest) continue;
            deepest = std::max(deepest, std::min(-da, -b.distance_W(p)));
          }
      return;
    }
    int axis = 0;  // halve the longest side
    size.maxCoeff(&axis);
    Eigen::Vector3i mid_hi = hi, mid_lo = lo;
    mid_hi[axis] = mid_lo[axis] = lo[axis] + size[axis] / 2;
    search(lo, mid_hi, deepest);
    search(mid_lo, hi, deepest);
  }
};

// Twice the largest depth inside both a and b over a grid on their common box (0 when they do not overlap).
Interpenetration overlap(const OverlapBody& a, const OverlapBody& b) {
  Interpenetration out{a.name, b.name, 0, false};
  const Eigen::AlignedBox3d common = a.box_W.intersection(b.box_W);
  if (common.isEmpty()) return out;
  constexpr double kMaxPoints = 4e6;
  const double step = std::max(0.25e-3, std::cbrt(std::max(common.volume(), 0.0) / kMaxPoints));
  Eigen::Vector3i n;
  for (int d = 0; d < 3; ++d) n[d] = static_cast<int>(std::floor(common.sizes()[d] / step)) + 1;
  const double bound = std::min(a.band, b.band);
  double deepest = 0;
  OverlapGrid{a, b, common.min(), step, bound}.search(Eigen::Vector3i::Zero(), n, deepest);
  out.at_least = deepest >= bound;
  out.depth = 2 * std::min(deepest, bound);
  return out;
}

}  // namespace

std::optional<Interpenetration> deepest_interpenetration(const Scene& scene, double tolerance) {
  std::vector<OverlapBody> bodies;
  bodies.push_back(mesh_body("target " + scene.target.name, scene.target));
  for (std::size_t i = 0; i < scene.neighbours.size(); ++i)
    bodies.push_back(mesh_body("neighbour " + std::to_string(i + 1) + " " + scene.neighbours[i].name,
                               scene.neighbours[i]));
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i)
    bodies.push_back(box_body("obstacle " + std::to_string(i + 1), scene.obstacles[i]));
  bodies.push_back(box_body("table", scene.table));
  std::optional<Interpenetration> worst;
  for (std::size_t i = 0; i < bodies.size(); ++i)
    for (std::size_t j = i + 1; j < bodies.size(); ++j) {
      if (!bodies[i].movable && !bodies[j].movable) continue;
      const Interpenetration o = overlap(bodies[i], bodies[j]);
      if (o.depth > tolerance && (!worst || o.depth > worst->depth)) worst = o;
    }
  return worst;
}

}  // namespace glab
