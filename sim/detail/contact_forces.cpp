#include "sim/detail/contact_forces.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "geometry/errors.hpp"
#include "sim/detail/contact_law.hpp"
#include "sim/detail/simbody_convert.hpp"

namespace glab {
namespace {

// Signed distance from p to an axis-aligned box of half extents h about the origin, and where negative the outward
// normal of the nearest face. Exact, so 1-Lipschitz like the fields. Forced inline: it runs once per point near the
// table and force evaluation.
[[gnu::always_inline]] inline double box_distance(const SimTK::Vec3& p, const SimTK::Vec3& h, SimTK::Vec3* normal) {
  const SimTK::Vec3 q(std::abs(p[0]) - h[0], std::abs(p[1]) - h[1], std::abs(p[2]) - h[2]);
  const double inside = std::max(q[0], std::max(q[1], q[2]));
  if (inside >= 0) {
    const SimTK::Vec3 o(std::max(q[0], 0.0), std::max(q[1], 0.0), std::max(q[2], 0.0));
    return o.norm();
  }
  if (normal) {
    const int axis = q[0] == inside ? 0 : q[1] == inside ? 1 : 2;
    *normal = SimTK::Vec3(0);
    (*normal)[axis] = p[axis] < 0 ? -1 : 1;
  }
  return inside;
}

// A bound on how far any of the points of `g` has moved between the relative poses X0 and X: the travel of their
// bounding sphere's centre plus the rotation's displacement about it, |(R - R0) r| <= sqrt(3 - trace(R0^T R)) |r|.
double travel_bound(const SimTK::Transform& X, const SimTK::Transform& X0, const ContactGeometry& g) {
  const SimTK::Mat33& R = X.R().asMat33();
  const SimTK::Mat33& R0 = X0.R().asMat33();
  double trace = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) trace += R(i, j) * R0(i, j);
  const SimTK::Vec3 c = to_simtk(g.bound_centre);
  return (X * c - X0 * c).norm() + std::sqrt(std::max(0.0, 3 - trace)) * g.bound_radius;
}

}  // namespace

int ContactForces::add_body(SimTK::MobilizedBodyIndex mobod, const ContactGeometry* geometry,
                            const ContactGeometry* table_geometry, double inverse_mass,
                            const Eigen::Matrix3d& inverse_inertia_B, const Eigen::Vector3d& com_B) {
  bodies_.push_back({mobod, &matter_.getMobilizedBody(mobod), geometry, table_geometry ? table_geometry : geometry,
                     inverse_mass, inverse_inertia_B, to_simtk(com_B), inverse_inertia_B.norm() > 0});
  return static_cast<int>(bodies_.size()) - 1;
}

int ContactForces::add_pair(int a, int b, const ContactMaterial& material) {
  Pair p;
  p.material = material;
  auto side = [&](int from, int into) {
    Side s;
    s.from = from;
    s.into = into;
    const std::size_t n = (into == kTable ? bodies_[from].table_geometry : bodies_[from].geometry)->points.size();
    s.anchor.assign(n, Eigen::Vector3d::Zero());
    s.stuck.assign(n, 0);
    s.proposed.assign(n, Eigen::Vector3d::Zero());
    s.proposed_stuck.assign(n, 0);
    return s;
  };
  if (b == kTable) {
    p.sides.push_back(side(a, b));
  } else {
    if (bodies_[b].geometry->field) p.sides.push_back(side(a, b));
    if (bodies_[a].geometry->field) p.sides.push_back(side(b, a));
  }
  GLAB_ASSERT(!p.sides.empty());
  pairs_.push_back(std::move(p));
  return static_cast<int>(pairs_.size()) - 1;
}

void ContactForces::reset(const SimTK::State& state) {
  max_depth_ = 0;
  committed_valid_ = false;
  load_poses(state, false);
  for (auto& p : pairs_)
    for (auto& s : p.sides) {
      std::fill(s.stuck.begin(), s.stuck.end(), 0);
      s.skin.clear();
      refresh_skin(s);
    }
}

const ContactGeometry& ContactForces::points_of(const Side& s) const {
  const Body& A = bodies_[s.from];
  return s.into == kTable ? *A.table_geometry : *A.geometry;
}

void ContactForces::load_poses(const SimTK::State& state, bool velocities) const {
  X_W_.resize(bodies_.size());
  V_W_.resize(bodies_.size());
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    X_W_[b] = bodies_[b].mob->getBodyTransform(state);
    if (velocities) V_W_[b] = bodies_[b].mob->getBodyVelocity(state);
  }
}

SimTK::Transform ContactForces::relative_pose(const Side& s) const {
  const SimTK::Transform& X_WA = X_W_[s.from];
  if (s.into == kTable) return ~X_WT_ * X_WA;
  return ~X_W_[s.into] * X_WA;
}

void ContactForces::refresh_skin(Side& s, const SimTK::Transform& X_BA) {
  const Body& A = bodies_[s.from];
  const bool on_table = s.into == kTable;
  const ContactGeometry& from = on_table ? *A.table_geometry : *A.geometry;
  s.X_BA_scanned = X_BA;
  std::vector<int> skin;
  // Alongside the skin, how far A may move in B before a point outside the skin could touch: the next rebuild is
  // due then. Box and sphere distances are exact; a field lookup d allows d / sqrt(3) (its gradient bound).
  double safe = INFINITY;
  constexpr double kInvSqrt3 = 0.57735026918962573;
  // Broad phase: bodies whose bounding spheres are farther apart than the skin have no candidates.
  const SimTK::Vec3 centre_B = X_BA * to_simtk(from.bound_centre);
  double sphere_gap;
  if (on_table) {
    sphere_gap = box_distance(centre_B, table_half_, nullptr) - from.bound_radius;
  } else {
    const ContactGeometry& gb = *bodies_[s.into].geometry;
    sphere_gap = (centre_B - to_simtk(gb.bound_centre)).norm() - from.bound_radius - gb.bound_radius;
  }
  if (sphere_gap > skin_) {
    safe = sphere_gap;
  } else if (on_table) {
    for (const auto& c : from.clusters) {
      const double gap = box_distance(X_BA * to_simtk(c.centre), table_half_, nullptr) - c.radius;
      if (gap >= skin_) {
        safe = std::min(safe, gap);
        continue;
      }
      for (int i = c.begin; i < c.end; ++i) {
        const double d = box_distance(X_BA * to_simtk(from.points[i]), table_half_, nullptr);
        if (d < skin_) skin.push_back(i);
        else safe = std::min(safe, d);
      }
    }
  } else {
    // A cluster whose sphere stays farther than the skin from B's bounding box has no candidates; the rest are
    // looked up in B's field.
    const ContactGeometry& gb = *bodies_[s.into].geometry;
    for (const auto& c : from.clusters) {
      const Eigen::Vector3d cluster_B = to_eigen(X_BA * to_simtk(c.centre));
      const double gap = (cluster_B.cwiseMax(gb.box_min).cwiseMin(gb.box_max) - cluster_B).norm() - c.radius;
      if (gap >= skin_) {
        safe = std::min(safe, gap);
        continue;
      }
      for (int i = c.begin; i < c.end; ++i) {
        const double d = gb.field->distance(to_eigen(X_BA * to_simtk(from.points[i])));
        if (d < skin_) skin.push_back(i);
        else safe = std::min(safe, d * kInvSqrt3);
      }
    }
  }
  s.safe_travel = safe;
  // Points leaving the skin are not touching; their anchors lapse. Only old skin points can hold an anchor.
  s.mark.resize(from.points.size(), 0);
  for (int i : skin) s.mark[i] = 1;
  for (int i : s.skin)
    if (!s.mark[i]) s.stuck[i] = 0;
  for (int i : skin) s.mark[i] = 0;
  s.skin = std::move(skin);
  s.active_valid = false;
}

void ContactForces::commit(const SimTK::State& state) {
  load_poses(state, false);
  X_W_committed_ = X_W_;
  committed_valid_ = true;
  for (auto& p : pairs_)
    for (auto& s : p.sides) {
      // Points off the active list were proposed "not stuck" by the last full pass: commit them once only.
      for (int i : s.full_pass_uncommitted || !s.active_valid ? s.skin : s.active) {
        s.stuck[i] = s.proposed_stuck[i];
        s.anchor[i] = s.proposed[i];
      }
      s.full_pass_uncommitted = false;
      // Rebuild before a point outside the skin could reach contact unseen.
      s.X_BA_committed = relative_pose(s);
      const double travel = travel_bound(s.X_BA_committed, s.X_BA_scanned, points_of(s));
      if (travel > 0.9 * s.safe_travel) refresh_skin(s, s.X_BA_committed);
    }
}

void ContactForces::evaluate(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>* body_forces,
                             std::vector<ContactSample>* samples) const {
  load_poses(state, true);
  static_assert(sizeof(SimTK::Transform) == 12 * sizeof(double), "compared as bytes: no padding");
  const bool at_commit = committed_valid_ && X_W_committed_.size() == X_W_.size() &&
                         std::memcmp(X_W_committed_.data(), X_W_.data(), X_W_.size() * sizeof(SimTK::Transform)) == 0;
  body_stiffness_.assign(bodies_.size(), 0.0);
  body_turn_rate_.assign(bodies_.size(), 0.0);
  approach_speed_ = 0;
  for (std::size_t pi = 0; pi < pairs_.size(); ++pi) {
    const Pair& pair = pairs_[pi];
    pair.touching = false;
    pair.depth = 0;
    const double share = pair.sides.size() == 2 ? 0.5 : 1.0;  // each side carries half of a two-sided contact
    for (const Side& s : pair.sides) evaluate_side(static_cast<int>(pi), pair, s, share, at_commit, body_forces, samples);
  }
  stiffness_rate_ = 0;
  for (std::size_t b = 0; b < bodies_.size(); ++b)
    stiffness_rate_ = std::max(stiffness_rate_, body_stiffness_[b] * bodies_[b].inverse_mass + body_turn_rate_[b]);
}

// A side's relative motion, in B's frame, where the contact law and the anchors live: poses and velocities are
// brought into B once per side (per-point Simbody calls cost more than the contact law itself), and only the side's
// resultant goes back to W.
ContactForces::SideMotion ContactForces::side_motion(const Side& s, bool at_commit) const {
  SideMotion k;
  const Body& A = bodies_[s.from];
  const bool on_table = s.into == kTable;
  const SimTK::Transform& X_WA = X_W_[s.from];
  const SimTK::SpatialVec& V_WA = V_W_[s.from];
  SimTK::SpatialVec V_WB(SimTK::Vec3(0), SimTK::Vec3(0));
  if (!on_table) {
    k.X_WB = X_W_[s.into];
    V_WB = V_W_[s.into];
    k.gb = bodies_[s.into].geometry;
  } else {
    k.X_WB = X_WT_;
  }
  const SimTK::Rotation R_BW = ~k.X_WB.R();
  // The same expression as relative_pose(), so at the committed poses its value is the committed one.
  k.X_BA = at_commit ? s.X_BA_committed : ~k.X_WB * X_WA;
  const SimTK::Vec3 w_A = R_BW * V_WA[0], v_A = R_BW * V_WA[1];  // A's angular velocity and origin's velocity
  const SimTK::Vec3 w_B = R_BW * V_WB[0], v_B = R_BW * V_WB[1];
  // The relative velocity at p, (v_A + w_A x (p - o_A)) - (v_B + w_B x p), as one cross product a point.
  k.v_rel0 = v_A - v_B - SimTK::cross(w_A, k.X_BA.p());
  k.w_rel = w_A - w_B;
  // The centres of mass in B: the lever arms of the rotational stiffness rate.
  k.com_A = k.X_BA * A.com_B;
  k.com_B = on_table ? SimTK::Vec3(0) : bodies_[s.into].com_B;
  k.a_turns = A.turns;
  k.b_turns = !on_table && bodies_[s.into].turns;
  // A's inverse inertia re-expressed in B once, so each point's lever arm stays in B: R_BA I_A^-1 R_AB.
  if (k.a_turns) {
    const Eigen::Matrix3d R_BA = to_eigen(k.X_BA.R().asMat33());
    k.inverse_inertia_A_in_B = R_BA * A.inverse_inertia_B * R_BA.transpose();
  }
  return k;
}

// A point d >= 0 from contact that closes it within impact_horizon_ at its present speed is an impact to come.
void ContactForces::predict_impact(const SideMotion& k, const SimTK::Vec3& p, const SimTK::Vec3& outward,
                                   double d) const {
  const double g = outward.norm();
  if (!(g > 0)) return;
  const double closing = -SimTK::dot(k.v_rel0 + SimTK::cross(k.w_rel, p), outward) / g;
  if (closing * impact_horizon_ > d) approach_speed_ = std::max(approach_speed_, closing);
}

// One side of a pair: the points of `s.from` in the other body, each through the contact law (contact_law.hpp).
void ContactForces::evaluate_side(int pi, const Pair& pair, const Side& s, double share, bool at_commit,
                                  SimTK::Vector_<SimTK::SpatialVec>* body_forces,
                                  std::vector<ContactSample>* samples) const {
  const ContactMaterial& m = pair.material;
  s.implicit_touched = false;
  if (s.skin.empty()) return;
  const Body& A = bodies_[s.from];
  const bool on_table = s.into == kTable;
  const ContactGeometry& ga = on_table ? *A.table_geometry : *A.geometry;
  const SideMotion k = side_motion(s, at_commit);
  const SimTK::Transform& X_WB = k.X_WB;
  const SimTK::Transform& X_BA = k.X_BA;
  const SimTK::Vec3& o_A = X_BA.p();  // A's origin in B
  const double w = ga.point_area * share;
  // In B: A's force, and the moment sum of p x f about B's origin (A's torque about its own origin is then
  // that sum minus o_A x force: one cross product a point fewer).
  SimTK::Vec3 force_a(0), moment_b(0);
  const bool full_pass = !s.active_valid || travel_bound(X_BA, s.X_BA_active, ga) > 0.5 * kActiveMargin;
  if (implicit_h_ > 0) {
    s.implicit_q.setZero();
    s.implicit_b.setZero();
    s.implicit_b0 = 0;
    s.implicit_b1.setZero();
    s.implicit_b2.setZero();
    s.implicit_X_WB = X_WB;
    s.implicit_X_BA = X_BA;
  }
  if (full_pass) {
    s.full_pass_uncommitted = true;
    s.active.clear();
    s.X_BA_active = X_BA;
    s.active_valid = true;
  }
  for (int i : full_pass ? s.skin : s.active) {
    const SimTK::Vec3 p = X_BA * to_simtk(ga.points[i]);
    SimTK::Vec3 n(0, 0, 1);  // from B into A
    double d;
    Eigen::Vector3d grad = Eigen::Vector3d::Zero();
    if (on_table) {
      d = box_distance(p, table_half_, &n);
    } else {
      d = k.gb->field->distance(to_eigen(p), &grad);
      if (d < 0) {
        const double g = grad.norm();
        if (!(g > 0)) d = 0;
        else n = to_simtk(Eigen::Vector3d(grad / g));
      }
    }
    if (full_pass && d < kActiveMargin) s.active.push_back(i);
    if (d >= 0) {
      s.proposed_stuck[i] = 0;
      if (impact_horizon_ > 0 && d < kActiveMargin) predict_impact(k, p, on_table ? n : to_simtk(grad), d);
      continue;
    }
    const double depth = -d;
    if (depth > max_depth_) {
      max_depth_ = depth;
      deepest_pair_ = pi;
    }
    pair.touching = true;
    pair.depth = std::max(pair.depth, depth);
    const SimTK::Vec3 v_rel = k.v_rel0 + SimTK::cross(k.w_rel, p);
    if (impact_horizon_ > 0) approach_speed_ = std::max(approach_speed_, -SimTK::dot(v_rel, n));
    const PointContact c =
        point_contact(m, w, depth, p, n, v_rel, s.stuck[i] ? to_simtk(s.anchor[i]) : p, implicit_h_ > 0);
    if (implicit_h_ > 0) add_point_terms(s, implicit_h_, p, n, v_rel, c);
    const double k_n = c.normal_stiffness;
    body_stiffness_[static_cast<std::size_t>(s.from)] += k_n;
    if (!on_table) body_stiffness_[static_cast<std::size_t>(s.into)] += k_n;
    // About the centre of mass: k_n (r x n)^T I^-1 (r x n), the spring's rate through its lever arm.
    if (k.a_turns) {
      const Eigen::Vector3d arm = to_eigen(SimTK::cross(p - k.com_A, n));
      body_turn_rate_[static_cast<std::size_t>(s.from)] += k_n * arm.dot(k.inverse_inertia_A_in_B * arm);
    }
    if (k.b_turns) {
      const Eigen::Vector3d arm = to_eigen(SimTK::cross(p - k.com_B, n));
      body_turn_rate_[static_cast<std::size_t>(s.into)] += k_n * arm.dot(bodies_[s.into].inverse_inertia_B * arm);
    }
    s.proposed_stuck[i] = 1;
    s.proposed[i] = to_eigen(c.anchor);
    const SimTK::Vec3& f = c.force;
    force_a += f;
    moment_b += SimTK::cross(p, f);
    if (samples)
      samples->push_back({pi, s.from, s.into, to_eigen(X_WB * p), to_eigen(X_WB.R() * n),
                          to_eigen(X_WB.R() * f)});
  }
  if (s.implicit_touched) finish_side_terms(s);
  if (body_forces) {
    const SimTK::Vec3 force_W = X_WB.R() * force_a;
    const SimTK::Vec3 torque_a = moment_b - SimTK::cross(o_A, force_a);  // about A's origin
    (*body_forces)[A.mobod] += SimTK::SpatialVec(X_WB.R() * torque_a, force_W);
    if (!on_table) (*body_forces)[bodies_[s.into].mobod] += SimTK::SpatialVec(X_WB.R() * -moment_b, -force_W);
  }
}

void ContactForces::calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                              SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  evaluate(state, &body_forces, nullptr);
}

std::vector<ContactSample> ContactForces::contacts(const SimTK::State& state) const {
  std::vector<ContactSample> out;
  evaluate(state, nullptr, &out);
  return out;
}

bool ContactForces::pair_touching(int pair) const { return pairs_[pair].touching; }
double ContactForces::pair_depth(int pair) const { return pairs_[pair].depth; }

}  // namespace glab
