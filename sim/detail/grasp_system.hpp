// Internal to sim: a grasp's multibody system. GraspModel is what a scene and gripper give every grasp (contact
// geometry, mass properties, collision shapes), built once; GraspSystem is one grasp's Simbody system built from it.
//
// Bodies: the target and the movable neighbours (free bodies, inertia from their meshes), fixed obstacles (welded),
// the gripper base on a translation mobilizer moved by a prescribed motion (BaseMotion), and two fingers on sliders
// along +-x of G. Force elements, in this order: the weights, the fingers' servo and stops, the contact.
#pragma once

#include <Simbody.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "geometry/scene.hpp"
#include "sim/detail/contact_forces.hpp"
#include "sim/detail/gripper_forces.hpp"
#include "sim/detail/kinematic_moves.hpp"
#include "sim/grasp_simulator.hpp"

namespace glab {

struct GraspModel {
  GraspModel(const Scene& scene, const Gripper& gripper, const SimulationSettings& settings, double interference_limit);

  Scene scene;
  Gripper gripper;
  SimulationSettings settings;  // with the scene's friction
  double interference_limit;
  FingerPair closed_pair;  // finger meshes in their frames; placement comes from the sliders
  TriangleMesh base_mesh;  // the gripper body in G
  ContactGeometry target, base, right, left;
  ContactGeometry target_on_table;                       // coarser points against the table
  Eigen::Vector3d target_com = Eigen::Vector3d::Zero();  // in O
  // Inverse inertias about the centres of mass, in the bodies' frames, for the contact's rotational stiffness rate.
  Eigen::Matrix3d target_inverse_inertia = Eigen::Matrix3d::Zero();
  std::vector<Eigen::Matrix3d> neighbour_inverse_inertia;
  std::vector<Eigen::Vector3d> neighbour_com;
  double target_radius = 0;  // largest distance from the centre of mass to the surface
  SimTK::MassProperties target_mass, right_mass, left_mass;
  std::vector<SimTK::MassProperties> neighbour_mass;
  std::vector<ContactGeometry> neighbours, neighbours_on_table;  // one per neighbour (they may differ)
  std::vector<ContactGeometry> obstacles;
  std::vector<TriangleMesh> obstacle_meshes;
  // The kinematic moves: the open gripper's collision shapes, and the scene's at rest (target, table, neighbours,
  // obstacles, in that order).
  std::unique_ptr<CollisionShape> base_shape, right_shape, left_shape;
  Eigen::Isometry3d X_GBaseShape = Eigen::Isometry3d::Identity();  // base_shape's pose in G
  PlacedShapes world_shapes;
  std::vector<CollisionShape> owned_shapes;

  OpenGripperShapes open_gripper() const {
    return {base_shape.get(), right_shape.get(), left_shape.get(), X_GBaseShape, closed_pair.X_GR,
            closed_pair.X_GL};
  }

 private:
  void add_bodies_geometry();
  void add_collision_shapes();
};

// The contact pairs the step guards and the outcome read.
struct GraspPairs {
  int right_object = -1, left_object = -1;  // each finger against the target
  int target_table = -1;
  std::vector<int> support;        // objects against the table and fixed obstacles
  std::vector<int> gripper_fixed;  // the gripper against the table and fixed obstacles
  std::vector<int> gripper_free;   // a finger or the base against the target or a neighbour
  // Per pair, its two bodies as a reader names them ("the right finger", "the object 'rotorcap'", "the table"), for
  // the reasons a guard gives.
  std::vector<std::array<std::string, 2>> names;
};

class GraspSystem {
 public:
  // `path` and `command` are read by the base's motion and the servo at every step: they outlive the system.
  GraspSystem(const GraspModel& model, const Eigen::Isometry3d& X_WG, const BasePath* path, const ServoCommand* command);
  GraspSystem(const GraspSystem&) = delete;
  GraspSystem& operator=(const GraspSystem&) = delete;

  // The state at the start: objects at rest where the scene has them, fingers open, the base at its path's start;
  // the contact's skin lists built for it.
  SimTK::State initial_state();

  double finger_q(const SimTK::State& s, int finger) const;  // 0 right, 1 left: slider position (m)
  double finger_u(const SimTK::State& s, int finger) const;
  Eigen::Isometry3d X_WO(const SimTK::State& s) const;       // the target
  Eigen::Isometry3d X_WN(const SimTK::State& s, std::size_t neighbour) const;
  // The target in the gripper frame, shifted by the fingers' common sideways offset: slip is measured against the
  // fingers, which may drift sideways together.
  Eigen::Isometry3d X_GO(const SimTK::State& s) const;

  const GraspModel& model;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::GeneralForceSubsystem forces;
  SimTK::MobilizedBody::Free target;
  std::vector<SimTK::MobilizedBody::Free> neighbours;
  std::vector<SimTK::MobilizedBody::Weld> obstacles;
  SimTK::MobilizedBody::Translation base;
  SimTK::MobilizedBody::Slider right, left;
  double s_min = 0, s_max = 0;  // the sliders' stops (m)
  ContactForces* contact = nullptr;  // owned by `forces`
  FingerServo* servo = nullptr;      // owned by `forces`
  int b_target = -1, b_right = -1, b_left = -1;  // contact body handles
  GraspPairs pairs;

 private:
  void add_bodies(const Eigen::Isometry3d& X_WG, const BasePath* path);
  void add_contact();
};

}  // namespace glab
