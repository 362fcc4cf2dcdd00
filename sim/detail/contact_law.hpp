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
// For the linearly implicit step (implicit_forces.hpp) the point also gives the derivatives of its force on this
// body with respect to the relative displacement and velocity at p, df = -K dx - C dv:
//   K = k_n (1 - c v_n) n n^T + s k_t w T,   C = k w d (1 + d/d0) c n n^T + s c_t w T
// with T the tangent plane's projector while the bristle holds (s = 1), and while it slides (s = cap/|f_t|) that
// projector less the sliding direction: the capped force does not grow along it. Left out at slip: the cap's growth
// with the normal force, mu (df_n) along, which would make K unsymmetric (the normal terms already stiffen the step
// there). A test compares all of it with differences of the law.
#pragma once

#include <Simbody.h>

#include "sim/contact_types.hpp"

namespace glab {

struct PointContact {
  SimTK::Vec3 force;   // on this body: f_n n + f_t
  SimTK::Vec3 anchor;  // the bristle's anchor to keep for the next step
  double normal_force = 0;     // f_n
  double normal_stiffness = 0; // k_n
  // K and C above as their coefficients, filled only when point_contact is asked to linearize: K = k_nn n n^T +
  // k_tt (I - n n^T - a a^T), likewise C, with a the sliding direction (0 while the bristle holds).
  double k_nn = 0, k_tt = 0, c_nn = 0, c_tt = 0;
  SimTK::Vec3 along{0, 0, 0};
};

// Forced inline: it runs once per touching point and force evaluation.
[[gnu::always_inline]] inline PointContact point_contact(const ContactMaterial& m, double w, double depth,
                                                         const SimTK::Vec3& p, const SimTK::Vec3& n,
                                                         const SimTK::Vec3& v_rel, const SimTK::Vec3& anchor,
                                                         bool linearize = false) {
  PointContact out;
  const double v_n = SimTK::dot(v_rel, n);
  const double elastic = m.stiffness * w * depth * (1 + depth / m.stiffening);
  const double damping_factor = std::max(0.0, 1 - m.dissipation * v_n);
  out.normal_force = elastic * damping_factor;
  out.normal_stiffness = m.stiffness * w * (1 + 2 * depth / m.stiffening);
  const SimTK::Vec3& q = anchor;
  SimTK::Vec3 stretch = p - q;
  stretch -= SimTK::dot(stretch, n) * n;
  const SimTK::Vec3 v_t = v_rel - v_n * n;
  SimTK::Vec3 f_t = -(m.bristle_stiffness * w) * stretch - (m.bristle_damping * w) * v_t;
  const double cap = m.friction * out.normal_force, ft = f_t.norm();
  out.anchor = q;
  const bool slides = ft > cap;
  double scale = 1;
  SimTK::Vec3 along(0);
  if (slides) {
    scale = cap / ft;
    along = f_t / ft;
    f_t *= scale;
    const double len = stretch.norm(), allowed = cap / (m.bristle_stiffness * w);
    if (len > allowed) out.anchor = p - stretch * (allowed / len);  // slide the anchor along
  }
  out.force = out.normal_force * n + f_t;
  if (linearize) {
    out.k_nn = out.normal_stiffness * damping_factor;
    out.k_tt = scale * m.bristle_stiffness * w;
    out.c_nn = damping_factor > 0 ? elastic * m.dissipation : 0.0;
    out.c_tt = scale * m.bristle_damping * w;
    out.along = along;
  }
  return out;
}

}  // namespace glab
