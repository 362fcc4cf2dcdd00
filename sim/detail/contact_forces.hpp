// Internal to sim: compliant contact between rigid bodies for grasp simulation, as one Simbody force element.
// Compiled as C++17 with the other Simbody users (Simbody 3.7's headers do not compile as C++20).
//
// Each body has surface sample points (area-weighted) and, when it can be penetrated, a signed distance field. For a
// pair (A, B), A's points are tested in B's field and B's in A's, each with half its area, so concave shapes
// (a cutout cradling a cylinder) act as they are. The table is an analytic half-space z <= 0.
// Per penetrating point of area w and depth d: normal pressure k w d (1 + c v_in), v_in the approach speed; friction
// from an elastic-plastic "bristle" anchored where the point first touched: a tangential spring-damper capped at
// mu f_n. The anchor slides along when the cap is reached, so a held object does not creep (regularised Coulomb
// creeps), which is what makes fixed-step explicit integration usable. Anchors change only between steps (commit()).
// A skin list per pair (points within `skin` of contact, refreshed every few steps) keeps the cost to the contact
// zone.
#pragma once

#include <Simbody.h>

#include <memory>
#include <vector>

#include "sim/contact_types.hpp"

namespace glab {

class ContactForces : public SimTK::Force::Custom::Implementation {
 public:
  static constexpr int kHalfSpace = -1;  // body index for the table

  // `skin`: candidate distance (m); `step`: the integrator's fixed step (s), for the refresh interval.
  ContactForces(const SimTK::SimbodyMatterSubsystem& matter, double skin, double step)
      : matter_(matter), skin_(skin), step_(step) {}

  // Bodies by their mobilized-body index; returns the handle used in pairs.
  // `table_geometry` (coarser points) is what touches the table; by default the body's own.
  int add_body(SimTK::MobilizedBodyIndex mobod, const ContactGeometry* geometry,
               const ContactGeometry* table_geometry = nullptr);
  // A pair; body_b may be kHalfSpace. Returns the pair index.
  int add_pair(int body_a, int body_b, const ContactMaterial& material);

  // Between steps: accept the anchors the last force evaluation proposed; refresh skin lists every `every` calls.
  void commit(const SimTK::State& state);
  // Before a run: forget anchors and build the skin lists for `state`.
  void reset(const SimTK::State& state);

  std::vector<ContactSample> contacts(const SimTK::State& state) const;  // evaluates at `state`
  double max_penetration() const { return max_depth_; }                  // since reset()
  int deepest_pair() const { return deepest_pair_; }
  bool pair_touching(int pair) const;                                   // at the last evaluation

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  struct Body {
    SimTK::MobilizedBodyIndex mobod;
    const SimTK::MobilizedBody* mob;
    const ContactGeometry* geometry;
    const ContactGeometry* table_geometry;
  };
  struct Side {  // points of `from` tested against `into`
    int from, into;
    std::vector<int> skin;              // candidate point indices
    std::vector<Eigen::Vector3d> anchor;  // in `into`'s frame
    std::vector<char> stuck;            // anchor valid
    mutable std::vector<Eigen::Vector3d> proposed;
    mutable std::vector<char> proposed_stuck;
  };
  struct Pair {
    ContactMaterial material;
    std::vector<Side> sides;
    mutable bool touching = false;
  };
  // Forces at `state`: added to `body_forces` and/or listed in `samples` (either may be null).
  void evaluate(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>* body_forces,
                std::vector<ContactSample>* samples) const;
  void refresh_skin(const SimTK::State& state);

  const SimTK::SimbodyMatterSubsystem& matter_;
  double skin_, step_;
  std::vector<Body> bodies_;
  std::vector<Pair> pairs_;
  int commits_ = 0;
  mutable double max_depth_ = 0;
  mutable int deepest_pair_ = -1;
};

}  // namespace glab
