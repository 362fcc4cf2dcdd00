#include "sim/detail/contact_forces.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "geometry/errors.hpp"

namespace glab {
namespace {

SimTK::Vec3 to_simtk(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d to_eigen(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }

// Signed distance from p to an axis-aligned box of half extents h about the origin, and where negative the outward
// normal of the nearest face. Exact, so 1-Lipschitz like the fields. Forced inline: left out of line by the
// compiler, its calls were 1.6 % of a rotorcap grasp's instructions.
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

ContactGeometry ContactGeometry::make(const TriangleMesh& mesh, double spacing, double cell, bool with_field) {
  GLAB_ASSERT(spacing > 0 && !mesh.faces.empty());
  ContactGeometry g;
  std::vector<double> cdf;
  double area = 0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) cdf.push_back(area += mesh.face_area(f));
  const std::size_t n = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(area / (spacing * spacing))));
  // The R3 low-discrepancy sequence (Roberts): evenly spread, deterministic, no clumps of pseudo-random points.
  const double phi = 1.2207440846057596, a1 = 1 / phi, a2 = a1 / phi, a3 = a2 / phi;
  for (std::size_t i = 0; i < n; ++i) {
    const double pick = std::fmod(0.5 + a1 * static_cast<double>(i), 1.0) * area;
    double u = std::fmod(0.5 + a2 * static_cast<double>(i), 1.0), v = std::fmod(0.5 + a3 * static_cast<double>(i), 1.0);
    const std::size_t f = std::min<std::size_t>(
        static_cast<std::size_t>(std::upper_bound(cdf.begin(), cdf.end(), pick) - cdf.begin()), mesh.faces.size() - 1);
    if (u + v > 1) {
      u = 1 - u;
      v = 1 - v;
    }
    const auto& t = mesh.faces[f];
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    g.points.push_back(a + u * (mesh.vertices[t[1]] - a) + v * (mesh.vertices[t[2]] - a));
  }
  g.point_area = area / static_cast<double>(n);
  const Eigen::AlignedBox3d box = mesh.bounding_box();
  g.box_min = box.min();
  g.box_max = box.max();
  // Clusters: the points binned on a grid of kClusterCell (a few tens of points each), in a stable order.
  constexpr double kClusterCell = 8e-3;
  auto cell_of = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d c = ((p - box.min()) / kClusterCell).array().floor();
    return std::array<long, 3>{static_cast<long>(c.z()), static_cast<long>(c.y()), static_cast<long>(c.x())};
  };
  std::vector<int> order(g.points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return cell_of(g.points[a]) < cell_of(g.points[b]); });
  std::vector<Eigen::Vector3d> sorted;
  for (int i : order) sorted.push_back(g.points[i]);
  g.points = std::move(sorted);
  for (std::size_t i = 0; i < g.points.size();) {
    std::size_t j = i;
    Eigen::AlignedBox3d cb;
    while (j < g.points.size() && cell_of(g.points[j]) == cell_of(g.points[i])) cb.extend(g.points[j++]);
    ContactGeometry::Cluster c{cb.center(), 0.0, static_cast<int>(i), static_cast<int>(j)};
    for (std::size_t k = i; k < j; ++k) c.radius = std::max(c.radius, (g.points[k] - c.centre).norm());
    g.clusters.push_back(c);
    i = j;
  }
  g.bound_centre = box.center();
  g.bound_radius = box.diagonal().norm() / 2;
  if (with_field) {
    // A part past about 118 mm gets a coarser field, so that memory stays bounded (signed_distance.hpp).
    const double fitted = SignedDistanceField::fitted_cell(box.sizes(), cell);
    g.field = SignedDistanceField::shared(mesh, fitted, SignedDistanceField::contact_band(fitted));
  }
  return g;
}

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
  for (std::size_t pi = 0; pi < pairs_.size(); ++pi) {
    const Pair& pair = pairs_[pi];
    const ContactMaterial& m = pair.material;
    pair.touching = false;
    pair.depth = 0;
    const double share = pair.sides.size() == 2 ? 0.5 : 1.0;  // each side carries half of a two-sided contact
    for (const Side& s : pair.sides) {
      if (s.skin.empty()) continue;
      const Body& A = bodies_[s.from];
      const bool on_table = s.into == kTable;
      const ContactGeometry& ga = on_table ? *A.table_geometry : *A.geometry;
      // Poses and velocities once per side; point velocities and the resultant wrench by hand (per-point Simbody
      // calls cost more than the contact law itself).
      const SimTK::Transform& X_WA = X_W_[s.from];
      const SimTK::SpatialVec& V_WA = V_W_[s.from];
      SimTK::Transform X_WB;
      SimTK::SpatialVec V_WB(SimTK::Vec3(0), SimTK::Vec3(0));
      const ContactGeometry* gb = nullptr;
      if (!on_table) {
        X_WB = X_W_[s.into];
        V_WB = V_W_[s.into];
        gb = bodies_[s.into].geometry;
      } else {
        X_WB = X_WT_;
      }
      // The whole contact law in B's frame, where the anchors live: poses and velocities are brought into B once per
      // side, and only the side's resultant goes back to W.
      const SimTK::Rotation R_BW = ~X_WB.R();
      // The same expression as relative_pose(), so at the committed poses its value is the committed one.
      const SimTK::Transform X_BA = at_commit ? s.X_BA_committed : ~X_WB * X_WA;
      const SimTK::Vec3 w_A = R_BW * V_WA[0], v_A = R_BW * V_WA[1];  // A's angular velocity and origin's velocity
      const SimTK::Vec3 w_B = R_BW * V_WB[0], v_B = R_BW * V_WB[1];
      const SimTK::Vec3& o_A = X_BA.p();  // A's origin in B
      // The relative velocity at p, (v_A + w_A x (p - o_A)) - (v_B + w_B x p), as one cross product a point.
      const SimTK::Vec3 v_rel0 = v_A - v_B - SimTK::cross(w_A, o_A), w_rel = w_A - w_B;
      // The centres of mass in B: the lever arms of the rotational stiffness rate.
      const SimTK::Vec3 com_A = X_BA * A.com_B;
      const SimTK::Vec3 com_B = on_table ? SimTK::Vec3(0) : bodies_[s.into].com_B;
      const bool a_turns = A.turns, b_turns = !on_table && bodies_[s.into].turns;
      // A's inverse inertia re-expressed in B once, so each point's lever arm stays in B: R_BA I_A^-1 R_AB.
      Eigen::Matrix3d inverse_inertia_A_in_B = Eigen::Matrix3d::Zero();
      if (a_turns) {
        const SimTK::Mat33& R = X_BA.R().asMat33();
        const Eigen::Matrix3d R_BA = (Eigen::Matrix3d() << R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                      R(2, 1), R(2, 2)).finished();
        inverse_inertia_A_in_B = R_BA * A.inverse_inertia_B * R_BA.transpose();
      }
      const double w = ga.point_area * share;
      // In B: A's force, and the moment sum of p x f about B's origin (A's torque about its own origin is then
      // that sum minus o_A x force: one cross product a point fewer).
      SimTK::Vec3 force_a(0), moment_b(0);
      const bool full_pass = !s.active_valid || travel_bound(X_BA, s.X_BA_active, ga) > 0.5 * kActiveMargin;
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
        if (on_table) {
          d = box_distance(p, table_half_, &n);
        } else {
          Eigen::Vector3d grad;
          d = gb->field->distance(to_eigen(p), &grad);
          if (d < 0) {
            const double g = grad.norm();
            if (!(g > 0)) d = 0;
            else n = to_simtk(grad / g);
          }
        }
        if (full_pass && d < kActiveMargin) s.active.push_back(i);
        if (d >= 0) {
          s.proposed_stuck[i] = 0;
          continue;
        }
        const double depth = -d;
        if (depth > max_depth_) {
          max_depth_ = depth;
          deepest_pair_ = static_cast<int>(pi);
        }
        pair.touching = true;
        pair.depth = std::max(pair.depth, depth);
        const SimTK::Vec3 v_rel = v_rel0 + SimTK::cross(w_rel, p);
        const double v_n = SimTK::dot(v_rel, n);
        const double f_n =
            m.stiffness * w * depth * (1 + depth / m.stiffening) * std::max(0.0, 1 - m.dissipation * v_n);
        const double k_n = m.stiffness * w * (1 + 2 * depth / m.stiffening);  // d f_n / d depth
        body_stiffness_[static_cast<std::size_t>(s.from)] += k_n;
        if (!on_table) body_stiffness_[static_cast<std::size_t>(s.into)] += k_n;
        // About the centre of mass: k_n (r x n)^T I^-1 (r x n), the spring's rate through its lever arm.
        if (a_turns) {
          const Eigen::Vector3d arm = to_eigen(SimTK::cross(p - com_A, n));
          body_turn_rate_[static_cast<std::size_t>(s.from)] += k_n * arm.dot(inverse_inertia_A_in_B * arm);
        }
        if (b_turns) {
          const Eigen::Vector3d arm = to_eigen(SimTK::cross(p - com_B, n));
          body_turn_rate_[static_cast<std::size_t>(s.into)] += k_n * arm.dot(bodies_[s.into].inverse_inertia_B * arm);
        }
        // Bristle: stretch from the anchor (in B), tangential part only.
        const SimTK::Vec3 q = s.stuck[i] ? to_simtk(s.anchor[i]) : p;
        SimTK::Vec3 stretch = p - q;
        stretch -= SimTK::dot(stretch, n) * n;
        const SimTK::Vec3 v_t = v_rel - v_n * n;
        SimTK::Vec3 f_t = -(m.bristle_stiffness * w) * stretch - (m.bristle_damping * w) * v_t;
        const double cap = m.friction * f_n, ft = f_t.norm();
        SimTK::Vec3 new_anchor = q;
        if (ft > cap) {
          f_t *= cap / ft;
          const double len = stretch.norm(), allowed = cap / (m.bristle_stiffness * w);
          if (len > allowed) new_anchor = p - stretch * (allowed / len);  // slide the anchor along
        }
        s.proposed_stuck[i] = 1;
        s.proposed[i] = to_eigen(new_anchor);
        const SimTK::Vec3 f = f_n * n + f_t;
        force_a += f;
        moment_b += SimTK::cross(p, f);
        if (samples)
          samples->push_back({static_cast<int>(pi), s.from, s.into, to_eigen(X_WB * p), to_eigen(X_WB.R() * n),
                              to_eigen(X_WB.R() * f)});
      }
      if (body_forces) {
        const SimTK::Vec3 force_W = X_WB.R() * force_a;
        const SimTK::Vec3 torque_a = moment_b - SimTK::cross(o_A, force_a);  // about A's origin
        (*body_forces)[A.mobod] += SimTK::SpatialVec(X_WB.R() * torque_a, force_W);
        if (!on_table) (*body_forces)[bodies_[s.into].mobod] += SimTK::SpatialVec(X_WB.R() * -moment_b, -force_W);
      }
    }
  }
  stiffness_rate_ = 0;
  for (std::size_t b = 0; b < bodies_.size(); ++b)
    stiffness_rate_ = std::max(stiffness_rate_, body_stiffness_[b] * bodies_[b].inverse_mass + body_turn_rate_[b]);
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
