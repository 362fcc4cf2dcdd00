// Internal to sim: the contact law at one penetrating sample point (the model: docs/physics.md, "Contact").
//
// A point of area w at depth d, moving at v_rel relative to the other body, with outward normal n (from the other
// body into this one):
//   normal force    f_n = k w d (1 + d/d0) max(0, 1 - c v_n),     v_n = v_rel . n (negative while approaching)
//   its stiffness   k_n = d f_n / d d = k w (1 + 2 d/d0)          (undamped; for the step's stability bound)
//   bristle         f_t = -k_t w s - c_t w v_t,  s the tangential stretch from the anchor, v_t the tangential speed
//   Coulomb cap     |f_t| <= mu f_n; past it f_t is scaled onto the cap and the anchor slides along s until the
//                   spring alone carries the cap, |s| = mu f_n / (k_t w).
// A point that just touched anchors where it is (anchor = p). Everything is in the other body's frame.
#pragma once

#include <Simbody.h>

#include "sim/contact_types.hpp"

namespace glab {

struct PointContact {
  SimTK::Vec3 force;   // on this body: f_n n + f_t
  SimTK::Vec3 anchor;  // the bristle's anchor to keep for the next step
  double normal_force = 0;     // f_n
  double normal_stiffness = 0; // k_n
};

// Forced inline: it runs once per touching point and force evaluation.
[[gnu::always_inline]] inline PointContact point_contact(const ContactMaterial& m, double w, double depth,
                                                         const SimTK::Vec3& p, const SimTK::Vec3& n,
                                                         const SimTK::Vec3& v_rel, const SimTK::Vec3& anchor) {
  PointContact out;
  const double v_n = SimTK::dot(v_rel, n);
  out.normal_force = m.stiffness * w * depth * (1 + depth / m.stiffening) * std::max(0.0, 1 - m.dissipation * v_n);
  out.normal_stiffness = m.stiffness * w * (1 + 2 * depth / m.stiffening);
  const SimTK::Vec3& q = anchor;
  SimTK::Vec3 stretch = p - q;
  stretch -= SimTK::dot(stretch, n) * n;
  const SimTK::Vec3 v_t = v_rel - v_n * n;
  SimTK::Vec3 f_t = -(m.bristle_stiffness * w) * stretch - (m.bristle_damping * w) * v_t;
  const double cap = m.friction * out.normal_force, ft = f_t.norm();
  out.anchor = q;
  if (ft > cap) {
    f_t *= cap / ft;
    const double len = stretch.norm(), allowed = cap / (m.bristle_stiffness * w);
    if (len > allowed) out.anchor = p - stretch * (allowed / len);  // slide the anchor along
  }
  out.force = out.normal_force * n + f_t;
  return out;
}

}  // namespace glab
