#include "sim/grasp_simulator.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <tuple>

#include "geometry/collision.hpp"
#include "geometry/errors.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/shapes.hpp"
#include "sim/detail/contact_forces.hpp"
#include "sim/detail/semi_explicit_euler.hpp"

namespace glab {

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::success: return "success";
    case Outcome::missed: return "missed";
    case Outcome::dropped: return "dropped";
    case Outcome::slipped: return "slipped";
    case Outcome::collision: return "collision";
    case Outcome::interference: return "interference";
    case Outcome::unstable: return "unstable";
  }
  return "?";
}

SimulationSettings::SimulationSettings() {
  finger_object.friction = 0.11;
  object_table.friction = 0.26;
  object_table.stiffness = 2e8;  // broad flat contacts: softer keeps the explicit step stable (K = k A)
  object_table.stiffening = 0.2e-3;
  object_table.bristle_stiffness = 5e7;
  object_table.bristle_damping = 5e4;
  object_object.friction = 0.4;
  object_object.stiffness = 2e8;
  object_object.stiffening = 0.2e-3;
  object_object.bristle_stiffness = 5e7;
  object_object.bristle_damping = 5e4;
}

namespace {

SimTK::Vec3 vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d eig(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }
SimTK::Rotation rot(const Eigen::Matrix3d& R) {
  SimTK::Mat33 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = R(i, j);
  return SimTK::Rotation(m, true);
}
// Element by element: an Eigen block bound to a temporary here trips GCC 12's -Wmaybe-uninitialized under ASan.
SimTK::Transform xform(const Eigen::Isometry3d& X) {
  SimTK::Mat33 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = X.matrix()(i, j);
  return {SimTK::Rotation(m, true), SimTK::Vec3(X.matrix()(0, 3), X.matrix()(1, 3), X.matrix()(2, 3))};
}
Eigen::Isometry3d iso(const SimTK::Transform& X) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.linear()(i, j) = X.R().asMat33()(i, j);
  out.translation() = eig(X.p());
  return out;
}

// A mesh's mass properties (`compute_mass_properties`) at `mass`, as Simbody's.
SimTK::MassProperties simbody_mass_properties(const MassProperties& mp, double mass) {
  const Eigen::Matrix3d I = mp.inertia_for_mass(mass);  // about the centroid
  const SimTK::Inertia I_c(SimTK::Mat33(I(0, 0), I(0, 1), I(0, 2), I(1, 0), I(1, 1), I(1, 2), I(2, 0), I(2, 1), I(2, 2)));
  const SimTK::Vec3 c = vec(mp.centroid);
  return SimTK::MassProperties(mass, c, I_c.shiftFromMassCenter(c, mass));
}

// The base's path in its mobilizer frame F (= world rotated into G): straight along the approach, then up.
struct BasePath {
  Eigen::Matrix3d R_GW;
  Eigen::Vector3d start_W, grasp_W;
  double t_move = 0, move_time = 0;   // approach phase
  double lift_start = INFINITY, lift_height = 0, lift_speed = 0;
  Eigen::Vector3d position_W(double t) const {
    Eigen::Vector3d p = grasp_W;
    if (t < t_move + move_time)
      p = start_W + (grasp_W - start_W) * std::clamp((t - t_move) / std::max(move_time, 1e-12), 0.0, 1.0);
    if (t > lift_start) p.z() += std::min(lift_height, lift_speed * (t - lift_start));
    return p;
  }
  Eigen::Vector3d velocity_W(double t) const {
    if (t >= t_move && t < t_move + move_time) return (grasp_W - start_W) / move_time;
    if (t > lift_start && lift_speed * (t - lift_start) < lift_height) return {0, 0, lift_speed};
    return Eigen::Vector3d::Zero();
  }
};

class BaseMotion : public SimTK::Motion::Custom::Implementation {
 public:
  explicit BaseMotion(const BasePath* path) : path_(path) {}
  SimTK::Motion::Level getLevel(const SimTK::State&) const override { return SimTK::Motion::Position; }
  void calcPrescribedPosition(const SimTK::State& s, int nq, SimTK::Real* q) const override {
    const Eigen::Vector3d p = path_->R_GW * path_->position_W(s.getTime());
    for (int i = 0; i < nq; ++i) q[i] = p[i];
  }
  void calcPrescribedPositionDot(const SimTK::State& s, int nq, SimTK::Real* qdot) const override {
    const Eigen::Vector3d v = path_->R_GW * path_->velocity_W(s.getTime());
    for (int i = 0; i < nq; ++i) qdot[i] = v[i];
  }
  void calcPrescribedPositionDotDot(const SimTK::State&, int nq, SimTK::Real* qdotdot) const override {
    for (int i = 0; i < nq; ++i) qdotdot[i] = 0;
  }

 private:
  const BasePath* path_;
};

// Gravity on every body, as SimTK::Force::Gravity computes it (the same expressions, so the same bits: each body's
// weight m g at its centre of mass, as a spatial force about its origin), without that element's per-step cost
// (a lazily validated cache entry read at every step). It must be
// the system's first force element, where Force::Gravity was, so the body forces are summed in the same order.
class BodyWeights : public SimTK::Force::Custom::Implementation {
 public:
  BodyWeights(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::Vec3& gravity) : matter_(matter), gravity_(gravity) {}
  void realizeTopology(SimTK::State&) const override {
    bodies_.clear();
    for (SimTK::MobilizedBodyIndex b(1); b < matter_.getNumBodies(); ++b) {
      const SimTK::MobilizedBody& mobod = matter_.getMobilizedBody(b);
      const SimTK::MassProperties& mp = mobod.getBody().getDefaultRigidBodyMassProperties();
      bodies_.push_back({&mobod, mp.getMass(), mp.getMassCenter()});
    }
  }
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector&) const override {
    for (const Weighed& b : bodies_) {
      const SimTK::Vec3 p_CB_G = b.mobod->getBodyTransform(s).R() * b.com_B;
      const SimTK::Vec3 F_CB_G = b.mass * gravity_;
      body_forces[b.mobod->getMobilizedBodyIndex()] += SimTK::SpatialVec(p_CB_G % F_CB_G, F_CB_G);
    }
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  struct Weighed {
    const SimTK::MobilizedBody* mobod;
    double mass;
    SimTK::Vec3 com_B;
  };
  const SimTK::SimbodyMatterSubsystem& matter_;
  SimTK::Vec3 gravity_;
  mutable std::vector<Weighed> bodies_;  // filled when the topology is realized, once every body exists
};

// Both fingers: position servo on a closing ramp, saturated at the force limit; the sideways mode damped.
struct ServoCommand {
  double close_start = INFINITY;
  double open = 0, target_min = 0, speed = 0.1;
};
class FingerServo : public SimTK::Force::Custom::Implementation {
 public:
  // The joint stops at [s_min, s_max] are Force::MobilityLinearStop's law (stiffness 1e5 N/m, dissipation 1 s/m),
  // computed here and applied before the servo, as those elements, created just before this one, were; without their
  // per-step cost (two force elements reading their parameters through the state's cache).
  FingerServo(const SimTK::MobilizedBody& right, const SimTK::MobilizedBody& left, double force_limit,
              const ServoCommand* cmd, double s_min, double s_max)
      : right_(right), left_(left), limit_(force_limit), cmd_(cmd), s_min_(s_min), s_max_(s_max) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobility) const override {
    const double t = s.getTime();
    double target = cmd_->open, target_v = 0;
    if (t > cmd_->close_start) {
      target = cmd_->open - cmd_->speed * (t - cmd_->close_start);
      target_v = -cmd_->speed;
      if (target < cmd_->target_min) {
        target = cmd_->target_min;
        target_v = 0;
      }
    }
    const double qr = right_.getOneQ(s, SimTK::MobilizerQIndex(0)), ql = left_.getOneQ(s, SimTK::MobilizerQIndex(0));
    const double ur = right_.getOneU(s, SimTK::MobilizerUIndex(0)), ul = left_.getOneU(s, SimTK::MobilizerUIndex(0));
    auto servo = [&](double q, double u) {
      return std::clamp(kKp * (target - q) + kKv * (target_v - u), -limit_, limit_);
    };
    // MobilityLinearStop: beyond a bound, k x (1 +- d qdot), only ever pushing back; qdot = u on a slider.
    auto stop = [&](const SimTK::MobilizedBody& finger, double q, double u) {
      if (q > s_max_) {
        const double x = q - s_max_, fraw = kStopK * x * (1 + kStopD * u);
        finger.applyOneMobilityForce(s, SimTK::MobilizerUIndex(0), std::min(0.0, -fraw), mobility);
      } else if (q < s_min_) {
        const double x = q - s_min_, fraw = kStopK * x * (1 - kStopD * u);
        finger.applyOneMobilityForce(s, SimTK::MobilizerUIndex(0), std::max(0.0, -fraw), mobility);
      }
    };
    stop(right_, qr, ur);
    stop(left_, ql, ul);
    const double sideways = kCouple * (ur - ul) / 2;
    right_.applyOneMobilityForce(s, SimTK::MobilizerUIndex(0), servo(qr, ur) - sideways, mobility);
    left_.applyOneMobilityForce(s, SimTK::MobilizerUIndex(0), servo(ql, ul) + sideways, mobility);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  // Gains chosen for a 0.05 kg finger and 0.5 ms explicit steps: Kv h / m = 0.4, Kp h^2 / m = 0.05.
  static constexpr double kKp = 1e4, kKv = 40, kCouple = 20;
  static constexpr double kStopK = 1e5, kStopD = 1.0;  // N/m, s/m
  const SimTK::MobilizedBody &right_, &left_;
  double limit_;
  const ServoCommand* cmd_;
  double s_min_, s_max_;
};

}  // namespace

struct GraspSimulator::Shared {
  Scene scene;
  Gripper gripper;
  SimulationSettings settings;
  double interference_limit;
  FingerPair closed_pair;  // finger meshes in their frames; placement comes from the sliders
  TriangleMesh base_mesh;
  ContactGeometry target, base, right, left;
  ContactGeometry target_on_table;               // coarser points against the table
  Eigen::Vector3d target_com = Eigen::Vector3d::Zero();  // in O
  // Inverse inertias about the centres of mass, in the bodies' frames, for the contact's rotational stiffness rate.
  Eigen::Matrix3d target_inverse_inertia = Eigen::Matrix3d::Zero();
  std::vector<Eigen::Matrix3d> neighbour_inverse_inertia;
  std::vector<Eigen::Vector3d> neighbour_com;
  double target_radius = 0;                      // largest distance from the centre of mass to the surface
  // The bodies' Simbody mass properties, the same for every grasp (computing them from the meshes per grasp cost
  // 0.2% of a grasp).
  SimTK::MassProperties target_mass, right_mass, left_mass;
  std::vector<SimTK::MassProperties> neighbour_mass;
  std::vector<ContactGeometry> neighbours, neighbours_on_table;  // one per neighbour (they may differ)
  std::vector<ContactGeometry> obstacles;
  std::vector<TriangleMesh> obstacle_meshes;
  // Kinematic approach: the open gripper's collision shapes.
  std::unique_ptr<CollisionShape> base_shape, right_shape, left_shape;
  std::vector<std::pair<const CollisionShape*, Eigen::Isometry3d>> world_shapes;
  std::vector<CollisionShape> owned_shapes;
};

GraspSimulator::~GraspSimulator() = default;

GraspSimulator::GraspSimulator(const Scene& scene, const Gripper& gripper, const SimulationSettings& settings,
                               double interference_limit) {
  validate(gripper.design);
  auto shared = std::make_shared<Shared>();
  shared->scene = scene;
  shared->gripper = gripper;
  shared->settings = settings;
  shared->settings.finger_object.friction = scene.friction.finger_object;
  shared->settings.object_table.friction = scene.friction.object_table;
  shared->settings.object_object.friction = scene.friction.object_object;
  shared->interference_limit = interference_limit;
  const SimulationSettings& s = shared->settings;
  shared->closed_pair = gripper.finger_pair(gripper.design.max_opening());
  shared->base_mesh = transformed(make_box(gripper.base.size), Eigen::Affine3d(gripper.X_GBase().matrix()));  // in G
  shared->target = ContactGeometry::make(*scene.target.mesh, s.sample_spacing, s.field_cell);
  shared->target_on_table = ContactGeometry::make(*scene.target.mesh, 2 * s.sample_spacing, s.field_cell, false);
  {
    const MassProperties mp = compute_mass_properties(*scene.target.mesh);
    shared->target_com = mp.centroid;
    shared->target_inverse_inertia = mp.inertia_for_mass(scene.target.mass).inverse();
    shared->target_mass = simbody_mass_properties(mp, scene.target.mass);
  }
  for (const auto& n : scene.neighbours) {
    const MassProperties mp = compute_mass_properties(*n.mesh);
    shared->neighbour_com.push_back(mp.centroid);
    shared->neighbour_inverse_inertia.push_back(mp.inertia_for_mass(n.mass).inverse());
    shared->neighbour_mass.push_back(simbody_mass_properties(mp, n.mass));
  }
  shared->right_mass = simbody_mass_properties(compute_mass_properties(shared->closed_pair.right_F), s.finger_mass);
  shared->left_mass = simbody_mass_properties(compute_mass_properties(shared->closed_pair.left_L), s.finger_mass);
  for (const auto& v : scene.target.mesh->vertices)
    shared->target_radius = std::max(shared->target_radius, (v - shared->target_com).norm());
  shared->base = ContactGeometry::make(shared->base_mesh, s.sample_spacing * 2, 1e-3);
  shared->right = ContactGeometry::make(shared->closed_pair.right_F, s.sample_spacing, s.field_cell);
  shared->left = ContactGeometry::make(shared->closed_pair.left_L, s.sample_spacing, s.field_cell);
  for (const auto& n : scene.neighbours) {
    // Neighbours are often copies of the target (the rotor scene): they share its geometry, which also keeps the
    // fields' memory, and so the cache misses of their lookups, down.
    const bool as_target = n.mesh == scene.target.mesh || (n.mesh->vertices == scene.target.mesh->vertices &&
                                                         n.mesh->faces == scene.target.mesh->faces);
    shared->neighbours.push_back(as_target ? shared->target
                                           : ContactGeometry::make(*n.mesh, s.sample_spacing, s.field_cell));
    shared->neighbours_on_table.push_back(
        as_target ? shared->target_on_table : ContactGeometry::make(*n.mesh, 2 * s.sample_spacing, s.field_cell, false));
  }
  for (const auto& o : scene.obstacles) {
    shared->obstacle_meshes.push_back(make_box(o.size));
    shared->obstacles.push_back(ContactGeometry::make(shared->obstacle_meshes.back(), s.sample_spacing * 2, 1e-3));
  }
  shared->base_shape = std::make_unique<CollisionShape>(CollisionShape::box(gripper.base.size));
  {
    // Placed by closed_pair's frames, which the coarse pair shares.
    const FingerPair coarse = gripper.collision_pair(gripper.design.max_opening());
    GLAB_ASSERT(coarse.X_GR.matrix() == shared->closed_pair.X_GR.matrix() &&
                coarse.X_GL.matrix() == shared->closed_pair.X_GL.matrix());
    shared->right_shape = std::make_unique<CollisionShape>(CollisionShape::from_mesh(coarse.right_F));
    shared->left_shape = std::make_unique<CollisionShape>(CollisionShape::from_mesh(coarse.left_L));
  }
  shared->owned_shapes.reserve(2 + scene.neighbours.size() + scene.obstacles.size());
  shared->owned_shapes.push_back(CollisionShape::from_mesh(*scene.target.mesh));
  shared->owned_shapes.push_back(CollisionShape::box(scene.table.size));
  for (const auto& n : scene.neighbours) shared->owned_shapes.push_back(CollisionShape::from_mesh(*n.mesh));
  for (const auto& o : scene.obstacles) shared->owned_shapes.push_back(CollisionShape::box(o.size));
  std::size_t k = 0;
  shared->world_shapes.push_back({&shared->owned_shapes[k++], scene.target.X_WO});
  shared->world_shapes.push_back({&shared->owned_shapes[k++], scene.table.X_WB});
  for (const auto& n : scene.neighbours) shared->world_shapes.push_back({&shared->owned_shapes[k++], n.X_WO});
  for (const auto& o : scene.obstacles) shared->world_shapes.push_back({&shared->owned_shapes[k++], o.X_WB});
  shared_ = shared;
}

namespace {
constexpr double kMaxSpeed = 100;  // m/s or rad/s, any generalized speed: above it the run blew up
// Simbody's exception texts run over several lines: one line of at most 300 characters for a record.
std::string one_line(const char* text) {
  std::string out;
  for (const char* c = text; *c && out.size() < 300; ++c)
    if (*c != '\n') out += *c;
    else if (!out.empty() && out.back() != ' ') out += ' ';
  return out;
}
}  // namespace

GraspRecord GraspSimulator::simulate(const Eigen::Isometry3d& X_WG) const {
  // A run that Simbody rejects anywhere (a state gone wild) is an unstable run, recorded, never a crash.
  try {
    return simulate_run(X_WG);
  } catch (const std::exception& e) {
    GraspRecord r;
    r.outcome = Outcome::unstable;
    r.end_reason = "the simulation failed: " + one_line(e.what());
    return r;
  }
}

GraspRecord GraspSimulator::simulate_run(const Eigen::Isometry3d& X_WG) const {
  const auto wall_start = std::chrono::steady_clock::now();
  const Shared& sh = *shared_;
  const SimulationSettings& set = sh.settings;
  const FingerDesign& design = sh.gripper.design;
  const Scene& scene = sh.scene;
  GraspRecord rec;

  // The path: from `standoff` back along the approach to the grasp pose; kinematically skipped up to
  // `approach_gap` before the first contact of the open gripper with anything.
  BasePath path;
  path.R_GW = X_WG.linear().transpose();
  path.grasp_W = X_WG.translation();
  const Eigen::Vector3d approach_W = X_WG.linear().col(2);
  double start_back = set.standoff;
  bool path_blocked_at_start = false;
  if (set.kinematic_approach) {
    auto free_at = [&](double back) {
      Eigen::Isometry3d X = X_WG;
      X.translation() -= back * approach_W;
      const std::pair<const CollisionShape*, Eigen::Isometry3d> parts[3] = {
          {sh.base_shape.get(), X * sh.gripper.X_GBase()},
          {sh.right_shape.get(), X * sh.closed_pair.X_GR},
          {sh.left_shape.get(), X * sh.closed_pair.X_GL}};
      for (const auto& [shape, X_W] : parts)
        for (const auto& [other, X_Wo] : sh.world_shapes)
          if (collide(*shape, X_W, *other, X_Wo)) return false;
      return true;
    };
    // The last contact-free distance walking in from the standoff, to 1 mm, then the gap before it.
    double contact_at = -1;
    path_blocked_at_start = !free_at(set.standoff);
    // The standoff itself was just found free: walk in from one step inside it.
    for (double back = set.standoff - 5e-3; back > 0 && !path_blocked_at_start; back -= 5e-3)
      if (!free_at(back)) {
        contact_at = back;
        break;
      }
    if (contact_at > 0) {
      double lo = contact_at, hi = std::min(set.standoff, contact_at + 5e-3);  // lo collides, hi is free
      while (hi - lo > 1e-3) {
        const double mid = (lo + hi) / 2;
        (free_at(mid) ? hi : lo) = mid;
      }
      start_back = std::min(set.standoff, hi + set.approach_gap);
    } else {
      start_back = std::min(set.standoff, set.approach_gap);
    }
  }
  path.start_W = path.grasp_W - start_back * approach_W;
  path.t_move = set.settle_time;
  path.move_time = start_back / set.approach_speed;
  path.lift_height = set.lift_height;
  path.lift_speed = set.lift_speed;

  if (path_blocked_at_start) {
    rec.outcome = Outcome::collision;
    rec.end_reason = "the approach path starts inside an obstacle or object";
    rec.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall_start).count();
    return rec;
  }

  // The multibody system.
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  // g times the down direction, as Force::Gravity(forces, matter, -ZAxis, 9.81) forms it.
  SimTK::Force::Custom gravity(forces, new BodyWeights(matter, 9.81 * SimTK::UnitVec3(-SimTK::ZAxis)));
  matter.setShowDefaultGeometry(false);

  SimTK::Body::Rigid target_body(sh.target_mass);
  SimTK::MobilizedBody::Free target(matter.Ground(), SimTK::Transform(), target_body, SimTK::Transform());
  std::vector<SimTK::MobilizedBody::Free> neighbours;
  for (const auto& mass : sh.neighbour_mass) {
    SimTK::Body::Rigid body(mass);
    neighbours.emplace_back(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
  }
  std::vector<SimTK::MobilizedBody::Weld> obstacles;
  for (const auto& o : scene.obstacles) {
    SimTK::Body::Rigid body(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::Inertia(1)));
    obstacles.emplace_back(matter.Ground(), xform(o.X_WB), body, SimTK::Transform());
  }
  SimTK::Body::Rigid base_body(SimTK::MassProperties(sh.gripper.base.mass, SimTK::Vec3(0), SimTK::Inertia(1e-3)));
  // Base frame = G; its mobilizer frame F on the ground is the world rotated into G, so q = R_GW p_WG.
  SimTK::MobilizedBody::Translation base(matter.Ground(), SimTK::Transform(rot(X_WG.linear())), base_body,
                                         SimTK::Transform());
  SimTK::Motion::Custom base_motion(base, new BaseMotion(&path));
  const double z_base = -(design.length - design.tcp_offset);
  SimTK::Body::Rigid finger_body(sh.right_mass);
  // Right finger: slides along +x of G; its body frame is the finger frame of finger.hpp.
  SimTK::MobilizedBody::Slider right(base, SimTK::Transform(SimTK::Vec3(0, 0, z_base)), finger_body,
                                     SimTK::Transform(~rot(sh.closed_pair.X_GR.linear())));
  const SimTK::Rotation flip(SimTK::Pi, SimTK::ZAxis);  // the left slider's axis is -x of G
  SimTK::Body::Rigid left_body(sh.left_mass);
  SimTK::MobilizedBody::Slider left(base, SimTK::Transform(flip, SimTK::Vec3(0, 0, z_base)), left_body,
                                    SimTK::Transform(~(~flip * rot(sh.closed_pair.X_GL.linear()))));
  const double s_min = design.min_opening() / 2, s_max = design.max_opening() / 2;
  ServoCommand cmd;
  cmd.open = s_max;
  cmd.target_min = s_min - 0.02;
  cmd.speed = set.close_speed;
  SimTK::Force::Custom servo(forces, new FingerServo(right, left, design.force, &cmd, s_min, s_max));

  auto* contact = new ContactForces(matter, set.contact_skin);
  contact->set_table(xform(scene.table.X_WB), SimTK::Vec3(scene.table.size.x(), scene.table.size.y(), scene.table.size.z()) / 2);
  const int b_target = contact->add_body(target.getMobilizedBodyIndex(), &sh.target, &sh.target_on_table,
                                         1 / scene.target.mass, sh.target_inverse_inertia, sh.target_com);
  const int b_right = contact->add_body(right.getMobilizedBodyIndex(), &sh.right, nullptr, 1 / set.finger_mass);
  const int b_left = contact->add_body(left.getMobilizedBodyIndex(), &sh.left, nullptr, 1 / set.finger_mass);
  const int b_base = contact->add_body(base.getMobilizedBodyIndex(), &sh.base);
  std::vector<int> gripper_fixed_pairs, object_finger_pairs(2);
  std::vector<int> gripper_free_pairs;  // a finger or the base against the object or a neighbour
  std::vector<int> neighbour_bodies;
  object_finger_pairs[0] = contact->add_pair(b_right, b_target, set.finger_object);
  object_finger_pairs[1] = contact->add_pair(b_left, b_target, set.finger_object);
  const int target_table_pair = contact->add_pair(b_target, ContactForces::kTable, set.object_table);
  std::vector<int> support_pairs = {target_table_pair};  // objects against the table and fixed obstacles
  gripper_free_pairs = {object_finger_pairs[0], object_finger_pairs[1],
                        contact->add_pair(b_base, b_target, set.finger_object)};
  for (int g : {b_right, b_left, b_base}) gripper_fixed_pairs.push_back(contact->add_pair(g, ContactForces::kTable, set.object_table));
  for (std::size_t i = 0; i < neighbours.size(); ++i) {
    const int b = contact->add_body(neighbours[i].getMobilizedBodyIndex(), &sh.neighbours[i],
                                    &sh.neighbours_on_table[i], 1 / scene.neighbours[i].mass,
                                    sh.neighbour_inverse_inertia[i], sh.neighbour_com[i]);
    neighbour_bodies.push_back(b);
    support_pairs.push_back(contact->add_pair(b, ContactForces::kTable, set.object_table));
    for (int g : {b_right, b_left, b_base}) gripper_free_pairs.push_back(contact->add_pair(g, b, set.finger_object));
    contact->add_pair(b_target, b, set.object_object);
  }
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const int b = contact->add_body(obstacles[i].getMobilizedBodyIndex(), &sh.obstacles[i]);
    for (int g : {b_right, b_left, b_base}) gripper_fixed_pairs.push_back(contact->add_pair(g, b, set.object_table));
    support_pairs.push_back(contact->add_pair(b_target, b, set.object_table));
    for (int n : neighbour_bodies) support_pairs.push_back(contact->add_pair(n, b, set.object_table));
  }
  SimTK::Force::Custom contact_force(forces, contact);

  SimTK::State state = system.realizeTopology();
  target.setQToFitTransform(state, xform(scene.target.X_WO));
  for (std::size_t i = 0; i < neighbours.size(); ++i) neighbours[i].setQToFitTransform(state, xform(scene.neighbours[i].X_WO));
  right.setOneQ(state, SimTK::MobilizerQIndex(0), s_max);
  left.setOneQ(state, SimTK::MobilizerQIndex(0), s_max);
  // Objects start exactly on the table; they settle by their resting penetration (about 4 um) in the first steps.
  // The base's prescribed position is applied before the skin lists are built: they must hold every point near
  // contact at the poses the first force evaluation sees (built at the base's unprescribed q, they missed a neighbour
  // the base touched at the start, and the first steps' forces depended on the skin's size).
  system.realize(state, SimTK::Stage::Time);
  system.prescribeQ(state);
  system.realize(state, SimTK::Stage::Position);
  contact->reset(state);

  SimTK::SemiExplicitEulerIntegrator integ(system, set.step);
  integ.setAllowInterpolation(false);  // sub-steps must be real steps, not interpolated states
  SemiExplicitEulerStep direct_step(system, integ);
  std::size_t steps_done = 0;  // of the whole run, sub-steps included
  // Starts (and restarts) the integration at `s`. The integrator's first stepTo() after an initialization only
  // reports the start of a continuous interval, without stepping: it is taken here, so that every step() advances.
  auto restart = [&](const SimTK::State& s) {
    integ.initialize(s);
    if (set.stepper == Stepper::simbody_integrator) {
      const double t = integ.getState().getTime();
      integ.stepTo(t);
      GLAB_ASSERT(integ.getState().getTime() == t && integ.getNumStepsTaken() == 0);
    }
  };
  restart(state);
  auto advance_to = [&](double t1) {
    if (set.stepper == Stepper::direct) direct_step.step_to(t1);
    else integ.stepTo(t1);
    ++steps_done;
  };
  auto now = [&]() -> const SimTK::State& { return integ.getState(); };
  // The object in the gripper frame, shifted by the fingers' common sideways offset: slip is measured against the
  // fingers, which may drift sideways together.
  auto X_GO = [&]() {
    Eigen::Isometry3d X = iso(~base.getBodyTransform(now()) * target.getBodyTransform(now()));
    const double sideways = (right.getOneQ(now(), SimTK::MobilizerQIndex(0)) - left.getOneQ(now(), SimTK::MobilizerQIndex(0))) / 2;
    X.translation().x() -= sideways;
    return X;
  };
  const auto neighbours_before = [&] {
    std::vector<Eigen::Isometry3d> poses;
    for (const auto& n : neighbours) poses.push_back(iso(n.getBodyTransform(now())));
    return poses;
  }();
  const Eigen::Vector3d p_target0 = iso(target.getBodyTransform(now())).translation();
  const double z_target0 = p_target0.z();

  double failed_at = -1;  // when the integrator threw: the state is then not to be read
  auto steps_taken = [&] { return steps_done; };
  std::size_t phase = 0, phase_began = 0;  // the current phase (GraspRecord::phase_steps) and its first step
  auto begin_phase = [&](std::size_t next) {
    rec.phase_steps[phase] = steps_taken() - phase_began;
    phase_began = steps_taken();
    phase = next;
  };
  auto finish = [&](Outcome o, const std::string& why) {
    rec.outcome = o;
    rec.end_reason = why;
    rec.sim_time = failed_at >= 0 ? failed_at : now().getTime();
    rec.steps = steps_taken();
    rec.phase_steps[phase] = rec.steps - phase_began;
    rec.max_penetration = contact->max_penetration();
    rec.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall_start).count();
    if (failed_at < 0) rec.object_displacement = (iso(target.getBodyTransform(now())).translation() - p_target0).norm();
    return rec;
  };
  // One step; false when the run became unstable or hit a fixed obstacle.
  std::string stop_reason;
  Outcome stop_outcome = Outcome::unstable;
  double stiffness_rate = 0;
  auto step = [&]() {
    // One step of `set.step`, in equal sub-steps when the contact is stiffer than that step can integrate well
    // (omega h <= 1.2: semi-explicit Euler diverges at 2 undamped, and earlier with the contact's damping; 1.6 let a
    // fifth of the rotorcap's side grasps blow up): conforming contact such as a molded finger's, or a light part
    // squeezed far from its centre of mass.
    // The rate is held (decaying over ~35 ms) after a stiff contact: one that chatters on and off would otherwise be
    // re-entered at the full step at every impact, pumping energy in.
    stiffness_rate = std::max(contact->stiffness_rate(), 0.99 * stiffness_rate);
    const double omega_h = std::sqrt(stiffness_rate) * set.step;
    const int substeps = std::clamp(static_cast<int>(std::ceil(omega_h / 1.2)), 1, 16);
    const double t0 = now().getTime();
    for (int k = 1; k <= substeps; ++k) {
      try {
        advance_to(k == substeps ? t0 + set.step : t0 + set.step * k / substeps);
      } catch (const std::exception& e) {  // Simbody rejects a state gone wild (e.g. an inertia off its rules)
        stop_reason = "the integrator failed: " + one_line(e.what());
        failed_at = t0;
        stop_outcome = Outcome::unstable;
        return false;
      }
      contact->commit(now());
    }
    const SimTK::Vector& q = now().getQ();
    for (int i = 0; i < q.size(); ++i)
      if (!std::isfinite(q[i])) {
        stop_reason = "the state became non-finite";
        stop_outcome = Outcome::unstable;
        return false;
      }
    // Energy blow-up: nothing in a grasp moves at 100 m/s or spins at 100 rad/s (a dropped part reaches ~1.5 m/s);
    // a body flung that fast was launched by a contact the step could not resolve.
    const SimTK::Vector& u = now().getU();
    for (int i = 0; i < u.size(); ++i)
      if (!(std::abs(u[i]) < kMaxSpeed)) {
        stop_reason = std::string("energy blow-up: a speed of ") + std::to_string(std::abs(u[i])) +
                      " m/s or rad/s (the limit is 100)";
        stop_outcome = Outcome::unstable;
        return false;
      }
    // Before the close only the gripper moves things: an object pressed deep into the table or an obstacle was driven
    // there by the arm, which a real arm's force limit would stop.
    if (now().getTime() < cmd.close_start) {
      for (int p : support_pairs)
        if (contact->pair_depth(p) > set.press_limit) {
          stop_reason = "the gripper pressed an object into the table or an obstacle";
          stop_outcome = Outcome::collision;
          return false;
        }
      // The same, seen from the gripper: an object that cannot give way (held by the table, an obstacle or another
      // object) lets the arm's prescribed path drive the gripper into it.
      for (int p : gripper_free_pairs)
        if (contact->pair_depth(p) > set.jam_limit) {
          stop_reason = "the gripper pressed into an object that could not give way";
          stop_outcome = Outcome::collision;
          return false;
        }
    }
    if (contact->max_penetration() > set.unstable_penetration) {
      // An object falling out of the hand lands hard on the (soft) table: that is a drop, not an instability.
      if (cmd.close_start < now().getTime() && contact->deepest_pair() == target_table_pair) {
        stop_reason = "the object fell onto the table";
        stop_outcome = Outcome::dropped;
        return false;
      }
      stop_reason = "penetration beyond " + std::to_string(set.unstable_penetration * 1e3) + " mm (pair " +
                    std::to_string(contact->deepest_pair()) + ")";
      stop_outcome = Outcome::unstable;
      return false;
    }
    for (int p : gripper_fixed_pairs)
      if (contact->pair_touching(p)) {
        stop_reason = "the gripper touched the table or a fixed obstacle";
        stop_outcome = Outcome::collision;
        return false;
      }
    return true;
  };
  auto run_until = [&](double t_end, auto&& done) {
    while (now().getTime() < t_end - 1e-12) {
      if (!step()) return false;
      if (done()) return true;
    }
    return true;
  };
  auto never = [] { return false; };

  // Settle and approach.
  if (!run_until(path.t_move + path.move_time + set.dwell_time, never)) return finish(stop_outcome, stop_reason);
  rec.X_GO_before = X_GO();
  // Close until the fingers stop (speed < 1 mm/s for 10 steps) or close_time runs out.
  cmd.close_start = now().getTime();
  begin_phase(1);
  if (set.kinematic_close) {
    // The fingers close through free space at the ramp's speed: start them, moving at that speed, `approach_gap`
    // before the first contact of either with anything in front of them, as the approach does. Per finger and body,
    // by sphere tracing: a move by the least surface distance less the gap cannot reach a contact. Within the gap, a
    // body is passed only while the distance does not shrink with each small move and the finger does not touch it
    // (it is behind the finger, as a neighbour shoved aside during the approach, or alongside, as the table).
    const Eigen::Vector3d x_G = X_WG.linear().col(0);
    const Eigen::Isometry3d X_WR = iso(right.getBodyTransform(now())), X_WL = iso(left.getBodyTransform(now()));
    std::vector<std::pair<const CollisionShape*, Eigen::Isometry3d>> others = sh.world_shapes;
    others[0].second = iso(target.getBodyTransform(now()));
    for (std::size_t i = 0; i < neighbours.size(); ++i) others[2 + i].second = iso(neighbours[i].getBodyTransform(now()));
    const double qr = right.getOneQ(now(), SimTK::MobilizerQIndex(0)), ql = left.getOneQ(now(), SimTK::MobilizerQIndex(0));
    double travel = std::max(0.0, std::min(qr, ql) - s_min);
    constexpr double kProbe = 0.5e-3;  // m: the small move within the gap
    for (const auto& [finger, X_WF, sign] : {std::tuple{sh.right_shape.get(), X_WR, -1.0},
                                             std::tuple{sh.left_shape.get(), X_WL, 1.0}})
      for (const auto& [other, X_Wo] : others) {
        // Structured bindings captured through references of their own (clang 14 cannot capture them).
        const CollisionShape& f = *finger;
        const CollisionShape& o = *other;
        const Eigen::Isometry3d &X_WFi = X_WF, &X_Woi = X_Wo;
        const double side = sign;
        auto gap_at = [&](double t) { return distance(f, Eigen::Translation3d(side * t * x_G) * X_WFi, o, X_Woi); };
        double t = 0, d = gap_at(0);
        for (int k = 0; k < 64 && t < travel; ++k) {
          if (d >= set.approach_gap + kProbe) {
            t = std::min(travel, t + d - set.approach_gap);
            d = gap_at(t);
            continue;
          }
          const double d_next = gap_at(t + kProbe);
          // Closing in, or still touching (friction with it must be simulated): stop here. An equal gap is a
          // surface alongside.
          if (!(d_next >= d - 1e-7 && d_next > 0)) break;
          t += kProbe;
          d = d_next;
        }
        travel = std::min(travel, t);
      }
    if (travel > 0) {
      SimTK::State s = now();
      right.setOneQ(s, SimTK::MobilizerQIndex(0), qr - travel);
      left.setOneQ(s, SimTK::MobilizerQIndex(0), ql - travel);
      right.setOneU(s, SimTK::MobilizerUIndex(0), -set.close_speed);
      left.setOneU(s, SimTK::MobilizerUIndex(0), -set.close_speed);
      cmd.open = std::max(qr, ql) - travel;
      restart(s);
      contact->commit(now());
    }
  }
  rec.close_start = cmd.close_start;
  int still = 0;
  const bool closed_early = [&] {
    const double t_end = cmd.close_start + set.close_time;
    while (now().getTime() < t_end - 1e-12) {
      if (!step()) return false;
      const double ur = right.getOneU(now(), SimTK::MobilizerUIndex(0)), ul = left.getOneU(now(), SimTK::MobilizerUIndex(0));
      still = (std::abs(ur) < 1e-3 && std::abs(ul) < 1e-3 && now().getTime() > cmd.close_start + 0.02) ? still + 1 : 0;
      if (set.early_stop && still >= 10) return true;
    }
    return true;
  }();
  if (!closed_early && !stop_reason.empty()) return finish(stop_outcome, stop_reason);
  rec.touching_right = contact->pair_touching(object_finger_pairs[0]);
  rec.touching_left = contact->pair_touching(object_finger_pairs[1]);
  if (!rec.touching_right || !rec.touching_left) {
    rec.X_GO_after = X_GO();
    return finish(Outcome::missed, "the closed fingers do not both touch the object");
  }
  const Eigen::Isometry3d X_GO_closed = X_GO();
  // Lift, then hold until the object rests in the hand.
  path.lift_start = now().getTime();
  begin_phase(2);
  rec.lift_start = path.lift_start;
  const double lift_end = path.lift_start + set.lift_height / set.lift_speed;
  rec.hold_start = lift_end;
  if (!run_until(lift_end, never)) return finish(stop_outcome, stop_reason);
  begin_phase(3);
  // Creep is drift, not the elastic settling of the bristles when the lift stops: measured from 50 ms into the hold.
  Eigen::Isometry3d X_GO_settled = X_GO();
  bool settled_mark = false;
  // At rest: the object moved less than 10 um in the hand over the last 10 ms (1 mm/s), at least 50 ms into the hold.
  std::vector<Eigen::Vector3d> window;
  const std::size_t window_steps = static_cast<std::size_t>(std::lround(0.01 / set.step));
  const double hold_end = lift_end + set.hold_time;
  bool rested = false;
  if (!run_until(hold_end, [&] {
        const Eigen::Isometry3d cur = X_GO();
        if (!settled_mark && now().getTime() >= lift_end + 0.05) {
          X_GO_settled = cur;
          settled_mark = true;
        }
        window.push_back(cur.translation());
        if (window.size() > window_steps + 1) window.erase(window.begin());
        rested = set.early_stop && settled_mark && window.size() > window_steps &&
                 (window.back() - window.front()).norm() < 1e-5;
        return rested;
      }))
    return finish(stop_outcome, stop_reason);

  rec.X_GO_after = X_GO();
  rec.slip = (rec.X_GO_after.translation() - X_GO_closed.translation()).norm();
  rec.hold_creep = settled_mark ? (rec.X_GO_after.translation() - X_GO_settled.translation()).norm() : 0.0;
  rec.lift_gain = iso(target.getBodyTransform(now())).translation().z() - z_target0;
  for (std::size_t i = 0; i < neighbours.size(); ++i) {
    const Eigen::Isometry3d after = iso(neighbours[i].getBodyTransform(now()));
    rec.interference += (after.translation() - neighbours_before[i].translation()).norm() +
                        Eigen::AngleAxisd(after.linear() * neighbours_before[i].linear().transpose()).angle();
  }
  system.realize(now(), SimTK::Stage::Position);
  for (const ContactSample& c : contact->contacts(now())) {
    if (c.body != b_target && c.other != b_target) continue;
    ContactSample on_object = c;
    if (c.other == b_target) {  // the force acts on the other body: flip it onto the object
      on_object.force_W = -c.force_W;
      on_object.normal_W = -c.normal_W;
      std::swap(on_object.body, on_object.other);
    }
    rec.object_contacts.push_back(on_object);
    rec.contact_finger.push_back(on_object.other == b_right ? 0 : on_object.other == b_left ? 1 : -1);
  }
  rec.touching_right = contact->pair_touching(object_finger_pairs[0]);
  rec.touching_left = contact->pair_touching(object_finger_pairs[1]);
  const std::string ended = rested ? "the object rests in the hand" : "the hold time ran out";
  {
    // Wrench space of the final finger contacts: per finger, up to 3 points spread by farthest-point sampling (a 6-D
    // hull grows fast with its points: 6 per finger cost 90 ms a grasp, 3 cost a few).
    std::vector<Eigen::Vector3d> points, normals;
    for (int finger = 0; finger < 2; ++finger) {
      std::vector<std::size_t> mine;
      for (std::size_t i = 0; i < rec.object_contacts.size(); ++i)
        if (rec.contact_finger[i] == finger) mine.push_back(i);
      std::vector<std::size_t> chosen;
      while (!mine.empty() && chosen.size() < 3) {
        std::size_t best = 0;
        double best_d = -1;
        for (std::size_t k = 0; k < mine.size(); ++k) {
          double d = chosen.empty() ? -static_cast<double>(k) : INFINITY;  // first: the first listed
          for (std::size_t c : chosen)
            d = std::min(d, (rec.object_contacts[mine[k]].point_W - rec.object_contacts[c].point_W).norm());
          if (d > best_d) {
            best_d = d;
            best = k;
          }
        }
        chosen.push_back(mine[best]);
        mine.erase(mine.begin() + static_cast<std::ptrdiff_t>(best));
      }
      for (std::size_t c : chosen) {
        points.push_back(rec.object_contacts[c].point_W);
        normals.push_back(rec.object_contacts[c].normal_W);
      }
    }
    const Eigen::Vector3d com_W = iso(target.getBodyTransform(now())) * sh.target_com;
    const auto hull_start = std::chrono::steady_clock::now();
    rec.wrench = grasp_wrench_quality(points, normals, com_W, scene.friction.finger_object, sh.target_radius);
    rec.wrench_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - hull_start).count();
  }
  if (!rec.touching_right || !rec.touching_left || rec.lift_gain < 0.5 * set.lift_height)
    return finish(Outcome::dropped, "the object is no longer held after the lift");
  if (rec.slip > set.slip_limit) return finish(Outcome::slipped, "the object slid in the hand beyond the slip limit");
  if (rec.interference > sh.interference_limit)
    return finish(Outcome::interference, "neighbours moved beyond the interference limit");
  return finish(Outcome::success, ended);
}

}  // namespace glab
