// Internal to sim: compliant contact between rigid bodies for grasp simulation, as one Simbody force element.
//
// Each body has surface sample points (area-weighted) and, when it can be penetrated, a signed distance field. For a
// pair (A, B), A's points are tested in B's field and B's in A's, each with half its area, so concave shapes
// (a cutout cradling a cylinder) act as they are. The table is an analytic box (its exact signed distance), so
// nothing rests on air beyond its edges.
// Per penetrating point of area w and depth d: normal pressure k w d (1 + c v_in), v_in the approach speed; friction
// from an elastic-plastic "bristle" anchored where the point first touched: a tangential spring-damper capped at
// mu f_n. The anchor slides along when the cap is reached, so a held object does not creep (regularised Coulomb
// creeps), which is what makes fixed-step explicit integration usable. Anchors change only between steps (commit()).
// A skin list per side (points within `skin` of contact) keeps the cost to the contact zone. A side's list is rebuilt
// only once its two bodies have moved relative to each other (a bound from their actual relative pose) as far as
// the nearest point outside the skin was from contact, so bodies at rest with each other (a held object, the
// neighbours on the table) or far apart are seldom re-scanned. Within the skin, a force evaluation looks only at the points that were within
// kActiveMargin at its last full pass, until the bodies have moved by half of that: the others cannot touch yet.
// Both bounds are exact (the trilinear field changes by at most sqrt(3) times a point's travel), so the forces are
// the same as testing every point every time.
#pragma once

#include <Simbody.h>

#include <Eigen/Core>

#include <memory>
#include <vector>

#include "sim/contact_types.hpp"
#include "sim/detail/contact_geometry.hpp"

namespace glab {

struct PointContact;

class ContactForces : public SimTK::Force::Custom::Implementation {
 public:
  static constexpr int kTable = -1;  // body index for the table
  // Decides only which skin points each evaluation visits, never the forces; 0.3 mm visits the fewest on the
  // rotorcap grasps (docs/performance.md).
  static constexpr double kActiveMargin = 0.3e-3;  // m

  // `skin`: candidate distance (m).
  ContactForces(const SimTK::SimbodyMatterSubsystem& matter, double skin) : matter_(matter), skin_(skin) {}

  // The table: a fixed box of half extents `half_size` centred at X_WT.
  void set_table(const SimTK::Transform& X_WT, const SimTK::Vec3& half_size) {
    X_WT_ = X_WT;
    table_half_ = half_size;
  }
  // Bodies by their mobilized-body index; returns the handle used in pairs.
  // `table_geometry` (coarser points) is what touches the table; by default the body's own.
  // `inverse_mass`: 1/kg along the body's free directions (0 for a prescribed or fixed body), for the stiffness rate;
  // `inverse_inertia_B`: the inverse of its inertia about `com_B` (its centre of mass), in its frame, when it may
  // turn (zero otherwise): a light part touched far from its centre turns faster than it translates.
  int add_body(SimTK::MobilizedBodyIndex mobod, const ContactGeometry* geometry,
               const ContactGeometry* table_geometry = nullptr, double inverse_mass = 0,
               const Eigen::Matrix3d& inverse_inertia_B = Eigen::Matrix3d::Zero(),
               const Eigen::Vector3d& com_B = Eigen::Vector3d::Zero());
  // A pair; body_b may be kTable. Returns the pair index.
  int add_pair(int body_a, int body_b, const ContactMaterial& material);

  // Between steps: accept the anchors the last force evaluation proposed; rebuild the skin lists of the sides
  // whose bodies have moved far enough.
  void commit(const SimTK::State& state);
  // Before a run: forget anchors and build the skin lists for `state`.
  void reset(const SimTK::State& state);

  std::vector<ContactSample> contacts(const SimTK::State& state) const;  // evaluates at `state`
  double max_penetration() const { return max_depth_; }                  // since reset()
  int deepest_pair() const { return deepest_pair_; }
  bool pair_touching(int pair) const;                                   // at the last evaluation
  double pair_depth(int pair) const;                                    // deepest point, at the last evaluation
  // The largest contact stiffness rate (1/s^2) of any body at the last evaluation: per body, the sum over its
  // touching points of k_n (1/m + (r x n)^T I^-1 (r x n)), translation and rotation about its centre of mass together
  // (a bound on the largest eigenvalue of M^-1 K): an explicit step h is stable
  // while sqrt of it times h stays well below 2. Conforming contact (a molded finger) can exceed that at the usual
  // step; the simulator then sub-steps.
  double stiffness_rate() const { return stiffness_rate_; }
  // With an impact horizon h > 0 (0, the default, turns this off): the fastest approach at the last evaluation
  // (m/s, 0 when nothing approaches) of a touching point, or of one that would touch within h at its present speed:
  // an impact, now or within the next step.
  double approach_speed() const { return approach_speed_; }
  void set_impact_horizon(double horizon) { impact_horizon_ = horizon; }

  // The linearly implicit step (implicit_forces.hpp). With h > 0 each force evaluation also sums, per side, its
  // points' derivatives (contact_law.hpp: df = -K dx - C dv at p) as Q = sum S^T (h C + h^2 K) S and
  // b = sum S^T h^2 K v_rel, S(p) = [-[p]x  I] taking a spatial velocity about B's origin to the velocity at p; 0
  // turns it off (the forces are the same either way).
  void set_implicit_step(double h) { implicit_h_ = h; }
  // The speeds the last evaluation's implicit terms involve (of the bodies on touching sides, prescribed or not):
  // `mark[u]` is set for each.
  void mark_implicit_speeds(const SimTK::State& s, std::vector<char>& mark) const;
  // Adds the last evaluation's terms to the step's system, (M + h C + h^2 K) du = rhs, in the speeds `index_of_u`
  // numbers (-1: not solved for, as the prescribed): `A` += G^T Q G and `rhs` -= G^T (Q G (h udot) + b), G a side's
  // relative spatial velocity from the speeds. `s` is the evaluated state.
  void add_implicit_terms(const SimTK::State& s, double h, const double* udot, const std::vector<int>& index_of_u,
                          Eigen::MatrixXd& A, Eigen::VectorXd& rhs) const;
  // M's block of the speeds `index_of_u` numbers, added to `A`: the sum over the bodies of J^T Phi J, Phi a body's
  // spatial inertia about its origin in W. Every body of the system is a contact body.
  void add_mass(const SimTK::State& s, const std::vector<int>& index_of_u, Eigen::MatrixXd& A) const;

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  struct Body {
    SimTK::MobilizedBodyIndex mobod;
    const SimTK::MobilizedBody* mob;
    const ContactGeometry* geometry;
    const ContactGeometry* table_geometry;
    double inverse_mass;
    Eigen::Matrix3d inverse_inertia_B;
    SimTK::Vec3 com_B;
    bool turns;
  };
  struct Side {  // points of `from` tested against `into`
    int from, into;
    std::vector<int> skin;              // candidate point indices
    std::vector<Eigen::Vector3d> anchor;  // in `into`'s frame
    std::vector<char> stuck;            // anchor valid
    mutable std::vector<Eigen::Vector3d> proposed;
    mutable std::vector<char> proposed_stuck;
    SimTK::Transform X_BA_scanned;  // the relative pose at the last rebuild (B = the table's frame for the table)
    SimTK::Transform X_BA_committed;  // the relative pose at the last commit()
    double safe_travel = 0;         // how far A may move in B from there before the skin must be rebuilt
    // Of the skin, the points within kActiveMargin at the last full pass over it, and the pose of that pass.
    mutable std::vector<int> active;
    mutable SimTK::Transform X_BA_active;
    mutable bool active_valid = false;
    mutable bool full_pass_uncommitted = false;  // proposals were made for the whole skin since the last commit
    std::vector<char> mark;                     // scratch for skin rebuilds, one per point
    // The implicit step's sums at the last evaluation (set_implicit_step), in B's frame about B's origin.
    // Q's part from the points' isotropic tangential terms b I, kept as sum b, sum b p, sum b p p^T (S^T S is
    // [[|p|^2 I - p p^T, [p]x], [-[p]x, I]]) and added to implicit_q when the side is assembled.
    mutable double implicit_b0 = 0;
    mutable Eigen::Vector3d implicit_b1;
    mutable Eigen::Matrix3d implicit_b2;
    mutable Eigen::Matrix<double, 6, 6> implicit_q;
    mutable Eigen::Matrix<double, 6, 1> implicit_b;
    mutable SimTK::Transform implicit_X_WB, implicit_X_BA;
    mutable bool implicit_touched = false;
  };
  struct Pair {
    ContactMaterial material;
    std::vector<Side> sides;
    mutable bool touching = false;
    mutable double depth = 0;
  };
  // Forces at `state`: added to `body_forces` and/or listed in `samples` (either may be null).
  void evaluate(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>* body_forces,
                std::vector<ContactSample>* samples) const;
  struct SideMotion {
    SimTK::Transform X_WB, X_BA;
    SimTK::Vec3 v_rel0, w_rel;  // the relative velocity at p in B is v_rel0 + w_rel x p
    SimTK::Vec3 com_A, com_B;   // in B
    bool a_turns = false, b_turns = false;
    Eigen::Matrix3d inverse_inertia_A_in_B = Eigen::Matrix3d::Zero();
    const ContactGeometry* gb = nullptr;  // B's geometry; null for the table
  };
  SideMotion side_motion(const Side& side, bool at_commit) const;
  void predict_impact(const SideMotion& k, const SimTK::Vec3& p, const SimTK::Vec3& outward, double d) const;
  static void add_point_terms(const Side& side, double h, const SimTK::Vec3& p, const SimTK::Vec3& n,
                              const SimTK::Vec3& v_rel, const PointContact& c);
  static void finish_side_terms(const Side& side);
  void evaluate_side(int pair_index, const Pair& pair, const Side& side, double share, bool at_commit,
                     SimTK::Vector_<SimTK::SpatialVec>* body_forces, std::vector<ContactSample>* samples) const;
  void refresh_skin(Side& side) { refresh_skin(side, relative_pose(side)); }  // at the loaded poses
  void refresh_skin(Side& side, const SimTK::Transform& X_BA);
  // Body poses (and velocities) read once per evaluation: each Simbody accessor is a state-cache lookup, too
  // costly to repeat per side and point.
  void load_poses(const SimTK::State& state, bool velocities) const;
  SimTK::Transform relative_pose(const Side& side) const;  // of the loaded poses
  const ContactGeometry& points_of(const Side& side) const;

  const SimTK::SimbodyMatterSubsystem& matter_;
  double skin_;
  std::vector<Body> bodies_;
  std::vector<Pair> pairs_;
  SimTK::Transform X_WT_;
  SimTK::Vec3 table_half_{1e3, 1e3, 1e3};
  mutable std::vector<SimTK::Transform> X_W_;
  // The poses commit() loaded: the next force evaluation is at the same state, and when it finds the same poses (bit
  // for bit) it takes the sides' relative poses from there instead of composing them again.
  std::vector<SimTK::Transform> X_W_committed_;
  bool committed_valid_ = false;
  mutable std::vector<SimTK::SpatialVec> V_W_;
  mutable double max_depth_ = 0;
  mutable double stiffness_rate_ = 0;
  mutable double approach_speed_ = 0;
  double impact_horizon_ = 0;
  mutable std::vector<double> body_stiffness_;  // N/m, at the last evaluation
  mutable std::vector<double> body_turn_rate_;  // 1/s^2: rotational stiffness through the inverse inertia
  mutable int deepest_pair_ = -1;
  double implicit_h_ = 0;
  // Each body's frame Jacobian ([w; v] of its origin in W) on the speeds it depends on. The grasp systems' bodies
  // hang from the ground by free mobilizers (whose speeds are in the ground's axes), translations and sliders on
  // them, or welds: no rotation in any chain, so their Jacobians do not change with the state and are taken once.
  struct BodyJacobian {
    std::vector<int> u;
    Eigen::Matrix<double, 6, Eigen::Dynamic> J;
  };
  void find_jacobians(const SimTK::State& s) const;
  mutable std::vector<BodyJacobian> jacobians_;
};

}  // namespace glab
