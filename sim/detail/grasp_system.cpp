#include "sim/detail/grasp_system.hpp"

#include <Eigen/LU>

#include "geometry/errors.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/shapes.hpp"
#include "sim/detail/simbody_convert.hpp"

namespace glab {

GraspModel::GraspModel(const Scene& scene_in, const Gripper& gripper_in, const SimulationSettings& settings_in,
                       double limit)
    : scene(scene_in), gripper(gripper_in), settings(settings_in), interference_limit(limit) {
  settings.finger_object.friction = scene.friction.finger_object;
  settings.object_table.friction = scene.friction.object_table;
  settings.object_object.friction = scene.friction.object_object;
  closed_pair = gripper.finger_pair(gripper.design.max_opening());
  base_mesh = gripper.body_G();
  add_bodies_geometry();
  add_collision_shapes();
}

void GraspModel::add_bodies_geometry() {
  const SimulationSettings& s = settings;
  target = ContactGeometry::make(*scene.target.mesh, s.sample_spacing, s.field_cell);
  target_on_table = ContactGeometry::make(*scene.target.mesh, 2 * s.sample_spacing, s.field_cell, false);
  const MassProperties mp = compute_mass_properties(*scene.target.mesh);
  target_com = mp.centroid;
  target_inverse_inertia = mp.inertia_for_mass(scene.target.mass).inverse();
  target_mass = to_simtk(mp, scene.target.mass);
  for (const auto& n : scene.neighbours) {
    const MassProperties mpn = compute_mass_properties(*n.mesh);
    neighbour_com.push_back(mpn.centroid);
    neighbour_inverse_inertia.push_back(mpn.inertia_for_mass(n.mass).inverse());
    neighbour_mass.push_back(to_simtk(mpn, n.mass));
  }
  right_mass = to_simtk(compute_mass_properties(closed_pair.right_F), s.finger_mass);
  left_mass = to_simtk(compute_mass_properties(closed_pair.left_L), s.finger_mass);
  for (const auto& v : scene.target.mesh->vertices) target_radius = std::max(target_radius, (v - target_com).norm());
  base = ContactGeometry::make(base_mesh, s.sample_spacing * 2, 1e-3);
  right = ContactGeometry::make(closed_pair.right_F, s.sample_spacing, s.field_cell);
  left = ContactGeometry::make(closed_pair.left_L, s.sample_spacing, s.field_cell);
  for (const auto& n : scene.neighbours) {
    // Neighbours are often copies of the target (the rotor scene): they share its geometry, which also keeps the
    // fields' memory, and so the cache misses of their lookups, down.
    const bool as_target = n.mesh == scene.target.mesh || (n.mesh->vertices == scene.target.mesh->vertices &&
                                                         n.mesh->faces == scene.target.mesh->faces);
    neighbours.push_back(as_target ? target : ContactGeometry::make(*n.mesh, s.sample_spacing, s.field_cell));
    neighbours_on_table.push_back(
        as_target ? target_on_table : ContactGeometry::make(*n.mesh, 2 * s.sample_spacing, s.field_cell, false));
  }
  for (const auto& o : scene.obstacles) {
    obstacle_meshes.push_back(make_box(o.size));
    obstacles.push_back(ContactGeometry::make(obstacle_meshes.back(), s.sample_spacing * 2, 1e-3));
  }
}

void GraspModel::add_collision_shapes() {
  auto [body_shape, X_GBody] = gripper.body_collision();
  base_shape = std::make_unique<CollisionShape>(std::move(body_shape));
  X_GBaseShape = X_GBody;
  // Placed by closed_pair's frames, which the coarse pair shares.
  const FingerPair coarse = gripper.collision_pair(gripper.design.max_opening());
  GLAB_ASSERT(coarse.X_GR.matrix() == closed_pair.X_GR.matrix() && coarse.X_GL.matrix() == closed_pair.X_GL.matrix());
  right_shape = std::make_unique<CollisionShape>(CollisionShape::from_mesh(coarse.right_F));
  left_shape = std::make_unique<CollisionShape>(CollisionShape::from_mesh(coarse.left_L));
  owned_shapes.reserve(2 + scene.neighbours.size() + scene.obstacles.size());
  owned_shapes.push_back(CollisionShape::from_mesh(*scene.target.mesh));
  owned_shapes.push_back(CollisionShape::box(scene.table.size));
  for (const auto& n : scene.neighbours) owned_shapes.push_back(CollisionShape::from_mesh(*n.mesh));
  for (const auto& o : scene.obstacles) owned_shapes.push_back(CollisionShape::box(o.size));
  std::size_t k = 0;
  world_shapes.push_back({&owned_shapes[k++], scene.target.X_WO});
  world_shapes.push_back({&owned_shapes[k++], scene.table.X_WB});
  for (const auto& n : scene.neighbours) world_shapes.push_back({&owned_shapes[k++], n.X_WO});
  for (const auto& o : scene.obstacles) world_shapes.push_back({&owned_shapes[k++], o.X_WB});
}

GraspSystem::GraspSystem(const GraspModel& m, const Eigen::Isometry3d& X_WG, const BasePath* path,
                         const ServoCommand* command)
    : model(m), matter(system), forces(system) {
  // g times the down direction, as Force::Gravity(forces, matter, -ZAxis, 9.81) forms it.
  SimTK::Force::Custom gravity(forces, new BodyWeights(matter, 9.81 * SimTK::UnitVec3(-SimTK::ZAxis)));
  matter.setShowDefaultGeometry(false);
  add_bodies(X_WG, path);
  const FingerDesign& design = model.gripper.design;
  s_min = design.min_opening() / 2;
  s_max = design.max_opening() / 2;
  servo = new FingerServo(right, left, design.force, command, s_min, s_max);
  SimTK::Force::Custom servo_force(forces, servo);
  add_contact();
}

void GraspSystem::add_bodies(const Eigen::Isometry3d& X_WG, const BasePath* path) {
  target = SimTK::MobilizedBody::Free(matter.Ground(), SimTK::Transform(), SimTK::Body::Rigid(model.target_mass),
                                      SimTK::Transform());
  for (const auto& mass : model.neighbour_mass)
    neighbours.emplace_back(matter.Ground(), SimTK::Transform(), SimTK::Body::Rigid(mass), SimTK::Transform());
  for (const auto& o : model.scene.obstacles)
    obstacles.emplace_back(matter.Ground(), to_simtk(o.X_WB),
                           SimTK::Body::Rigid(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::Inertia(1))),
                           SimTK::Transform());
  const SimTK::Body::Rigid base_body(
      SimTK::MassProperties(model.gripper.body.mass, SimTK::Vec3(0), SimTK::Inertia(1e-3)));
  // Base frame = G; its mobilizer frame F on the ground is the world rotated into G, so q = R_GW p_WG.
  base = SimTK::MobilizedBody::Translation(matter.Ground(), SimTK::Transform(to_simtk(Eigen::Matrix3d(X_WG.linear()))),
                                           base_body, SimTK::Transform());
  SimTK::Motion::Custom base_motion(base, new BaseMotion(path));
  const FingerDesign& design = model.gripper.design;
  const double z_base = -(design.length - design.tcp_offset);
  // Right finger: slides along +x of G; its body frame is the finger frame of finger.hpp.
  right = SimTK::MobilizedBody::Slider(base, SimTK::Transform(SimTK::Vec3(0, 0, z_base)),
                                       SimTK::Body::Rigid(model.right_mass),
                                       SimTK::Transform(~to_simtk(Eigen::Matrix3d(model.closed_pair.X_GR.linear()))));
  const SimTK::Rotation flip(SimTK::Pi, SimTK::ZAxis);  // the left slider's axis is -x of G
  left = SimTK::MobilizedBody::Slider(
      base, SimTK::Transform(flip, SimTK::Vec3(0, 0, z_base)), SimTK::Body::Rigid(model.left_mass),
      SimTK::Transform(~(~flip * to_simtk(Eigen::Matrix3d(model.closed_pair.X_GL.linear())))));
}

void GraspSystem::add_contact() {
  const GraspModel& m = model;
  const SimulationSettings& set = m.settings;
  const Scene& scene = m.scene;
  contact = new ContactForces(matter, set.contact_skin);
  contact->set_table(to_simtk(scene.table.X_WB), to_simtk(Eigen::Vector3d(scene.table.size / 2)));
  b_target = contact->add_body(target.getMobilizedBodyIndex(), &m.target, &m.target_on_table, 1 / scene.target.mass,
                               m.target_inverse_inertia, m.target_com);
  b_right = contact->add_body(right.getMobilizedBodyIndex(), &m.right, nullptr, 1 / set.finger_mass);
  b_left = contact->add_body(left.getMobilizedBodyIndex(), &m.left, nullptr, 1 / set.finger_mass);
  const int b_base = contact->add_body(base.getMobilizedBodyIndex(), &m.base);
  auto pair = [&](int a, int b, const ContactMaterial& material, std::string name_a, std::string name_b) {
    const int p = contact->add_pair(a, b, material);
    if (pairs.names.size() <= static_cast<std::size_t>(p)) pairs.names.resize(static_cast<std::size_t>(p) + 1);
    pairs.names[static_cast<std::size_t>(p)] = {std::move(name_a), std::move(name_b)};
    return p;
  };
  const std::string target_name = "the object '" + scene.target.name + "'";
  const std::pair<int, const char*> gripper[] = {{b_right, "the right finger"}, {b_left, "the left finger"},
                                                 {b_base, "the gripper base"}};
  pairs.right_object = pair(b_right, b_target, set.finger_object, gripper[0].second, target_name);
  pairs.left_object = pair(b_left, b_target, set.finger_object, gripper[1].second, target_name);
  pairs.target_table = pair(b_target, ContactForces::kTable, set.object_table, target_name, "the table");
  pairs.support = {pairs.target_table};
  pairs.gripper_free = {pairs.right_object, pairs.left_object,
                        pair(b_base, b_target, set.finger_object, gripper[2].second, target_name)};
  for (const auto& [g, name] : gripper)
    pairs.gripper_fixed.push_back(pair(g, ContactForces::kTable, set.object_table, name, "the table"));
  std::vector<int> neighbour_bodies;
  for (std::size_t i = 0; i < neighbours.size(); ++i) {
    const int b = contact->add_body(neighbours[i].getMobilizedBodyIndex(), &m.neighbours[i], &m.neighbours_on_table[i],
                                    1 / scene.neighbours[i].mass, m.neighbour_inverse_inertia[i], m.neighbour_com[i]);
    neighbour_bodies.push_back(b);
    const std::string name = "the neighbour '" + scene.neighbours[i].name + "'";
    pairs.support.push_back(pair(b, ContactForces::kTable, set.object_table, name, "the table"));
    for (const auto& [g, gname] : gripper) pairs.gripper_free.push_back(pair(g, b, set.finger_object, gname, name));
    pair(b_target, b, set.object_object, target_name, name);
  }
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const int b = contact->add_body(obstacles[i].getMobilizedBodyIndex(), &m.obstacles[i]);
    const std::string name = "obstacle " + std::to_string(i + 1);
    for (const auto& [g, gname] : gripper) pairs.gripper_fixed.push_back(pair(g, b, set.object_table, gname, name));
    pairs.support.push_back(pair(b_target, b, set.object_table, target_name, name));
    for (std::size_t k = 0; k < neighbour_bodies.size(); ++k)
      pairs.support.push_back(pair(neighbour_bodies[k], b, set.object_table,
                                   "the neighbour '" + scene.neighbours[k].name + "'", name));
  }
  SimTK::Force::Custom contact_force(forces, contact);
}

SimTK::State GraspSystem::initial_state() {
  SimTK::State state = system.realizeTopology();
  target.setQToFitTransform(state, to_simtk(model.scene.target.X_WO));
  for (std::size_t i = 0; i < neighbours.size(); ++i)
    neighbours[i].setQToFitTransform(state, to_simtk(model.scene.neighbours[i].X_WO));
  right.setOneQ(state, SimTK::MobilizerQIndex(0), s_max);
  left.setOneQ(state, SimTK::MobilizerQIndex(0), s_max);
  // Objects start exactly on the table; they settle by their resting penetration (about 4 um) in the first steps.
  // The base's prescribed position is applied before the skin lists are built: they must hold every point near
  // contact at the poses the first force evaluation sees.
  system.realize(state, SimTK::Stage::Time);
  system.prescribeQ(state);
  system.realize(state, SimTK::Stage::Position);
  contact->reset(state);
  return state;
}

double GraspSystem::finger_q(const SimTK::State& s, int finger) const {
  return (finger == 0 ? right : left).getOneQ(s, SimTK::MobilizerQIndex(0));
}
double GraspSystem::finger_u(const SimTK::State& s, int finger) const {
  return (finger == 0 ? right : left).getOneU(s, SimTK::MobilizerUIndex(0));
}
Eigen::Isometry3d GraspSystem::X_WO(const SimTK::State& s) const { return to_eigen(target.getBodyTransform(s)); }
Eigen::Isometry3d GraspSystem::X_WN(const SimTK::State& s, std::size_t i) const {
  return to_eigen(neighbours[i].getBodyTransform(s));
}
Eigen::Isometry3d GraspSystem::X_GO(const SimTK::State& s) const {
  Eigen::Isometry3d X = to_eigen(~base.getBodyTransform(s) * target.getBodyTransform(s));
  X.translation().x() -= (finger_q(s, 0) - finger_q(s, 1)) / 2;
  return X;
}

}  // namespace glab
