#include "sim/detail/contact_forces.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/errors.hpp"

namespace glab {
namespace {

SimTK::Vec3 to_simtk(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d to_eigen(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }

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
  g.bound_centre = box.center();
  g.bound_radius = box.diagonal().norm() / 2;
  if (with_field) {
    g.field = std::make_shared<const SignedDistanceField>(SignedDistanceField::build(mesh, cell, std::max(4e-3, 4 * cell)));
    g.field_centre = box.center();
    g.field_radius = box.diagonal().norm() / 2 + g.field->band();
  }
  return g;
}

int ContactForces::add_body(SimTK::MobilizedBodyIndex mobod, const ContactGeometry* geometry,
                            const ContactGeometry* table_geometry) {
  bodies_.push_back({mobod, &matter_.getMobilizedBody(mobod), geometry, table_geometry ? table_geometry : geometry});
  return static_cast<int>(bodies_.size()) - 1;
}

int ContactForces::add_pair(int a, int b, const ContactMaterial& material) {
  Pair p;
  p.material = material;
  auto side = [&](int from, int into) {
    Side s;
    s.from = from;
    s.into = into;
    const std::size_t n = (into == kHalfSpace ? bodies_[from].table_geometry : bodies_[from].geometry)->points.size();
    s.anchor.assign(n, Eigen::Vector3d::Zero());
    s.stuck.assign(n, 0);
    s.proposed.assign(n, Eigen::Vector3d::Zero());
    s.proposed_stuck.assign(n, 0);
    return s;
  };
  if (b == kHalfSpace) {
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
  for (auto& p : pairs_)
    for (auto& s : p.sides) std::fill(s.stuck.begin(), s.stuck.end(), 0);
  commits_ = 0;
  max_depth_ = 0;
  refresh_skin(state);
}

void ContactForces::refresh_skin(const SimTK::State& state) {
  for (auto& p : pairs_)
    for (auto& s : p.sides) {
      const Body& A = bodies_[s.from];
      const bool half_space = s.into == kHalfSpace;
      const ContactGeometry& from = half_space ? *A.table_geometry : *A.geometry;
      const SimTK::Transform X_WA = A.mob->getBodyTransform(state);
      std::vector<int> skin;
      // Broad phase: bodies whose bounding spheres are farther apart than the skin have no candidates.
      const SimTK::Vec3 centre_W = X_WA * to_simtk(from.bound_centre);
      bool far = false;
      if (half_space) {
        far = centre_W[2] - from.bound_radius > skin_;
      } else {
        const Body& B = bodies_[s.into];
        const SimTK::Vec3 other_W = B.mob->getBodyTransform(state) * to_simtk(B.geometry->bound_centre);
        far = (centre_W - other_W).norm() > from.bound_radius + B.geometry->bound_radius + skin_;
      }
      if (far) {
        // no candidates
      } else if (half_space) {
        // Height above the table without transforming every point: z = (R^T e_z) . p + p_z.
        const SimTK::Vec3 up_A = ~X_WA.R() * SimTK::Vec3(0, 0, 1);
        const double z0 = X_WA.p()[2];
        for (std::size_t i = 0; i < from.points.size(); ++i)
          if (SimTK::dot(up_A, to_simtk(from.points[i])) + z0 < skin_) skin.push_back(static_cast<int>(i));
      } else {
        const Body& B = bodies_[s.into];
        const SimTK::Transform X_BA = ~B.mob->getBodyTransform(state) * X_WA;
        // Cull in A's own frame against a sphere holding B's field, then look up the survivors.
        const Eigen::Vector3d centre_A = to_eigen(~X_BA * to_simtk(B.geometry->field_centre));
        const double reach = B.geometry->field_radius + skin_;
        for (std::size_t i = 0; i < from.points.size(); ++i) {
          if ((from.points[i] - centre_A).squaredNorm() > reach * reach) continue;
          if (B.geometry->field->distance(to_eigen(X_BA * to_simtk(from.points[i]))) < skin_)
            skin.push_back(static_cast<int>(i));
        }
      }
      // Points leaving the skin are not touching; their anchors lapse. Only old skin points can hold an anchor.
      std::vector<char> keep(from.points.size(), 0);
      for (int i : skin) keep[i] = 1;
      for (int i : s.skin)
        if (!keep[i]) s.stuck[i] = 0;
      s.skin = std::move(skin);
    }
}

void ContactForces::commit(const SimTK::State& state) {
  for (auto& p : pairs_)
    for (auto& s : p.sides)
      for (int i : s.skin) {
        s.stuck[i] = s.proposed_stuck[i];
        s.anchor[i] = s.proposed[i];
      }
  // Refresh the skin lists before any point could have crossed half the skin: the interval follows the fastest body.
  double v_max = 0;
  for (const Body& b : bodies_) {
    const SimTK::SpatialVec& V = b.mob->getBodyVelocity(state);
    v_max = std::max(v_max, V[1].norm() + V[0].norm() * 0.1);  // 0.1 m: a generous body radius
  }
  const int interval = std::clamp(static_cast<int>(0.5 * skin_ / (std::max(v_max, 1e-6) * step_)), 1, 64);
  if (++commits_ >= interval) {
    refresh_skin(state);
    commits_ = 0;
  }
}

void ContactForces::evaluate(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>* body_forces,
                             std::vector<ContactSample>* samples) const {
  for (std::size_t pi = 0; pi < pairs_.size(); ++pi) {
    const Pair& pair = pairs_[pi];
    const ContactMaterial& m = pair.material;
    pair.touching = false;
    const double share = pair.sides.size() == 2 ? 0.5 : 1.0;  // each side carries half of a two-sided contact
    for (const Side& s : pair.sides) {
      if (s.skin.empty()) continue;
      const Body& A = bodies_[s.from];
      const bool half_space = s.into == kHalfSpace;
      const ContactGeometry& ga = half_space ? *A.table_geometry : *A.geometry;
      // Poses and velocities once per side; point velocities and the resultant wrench by hand (per-point Simbody
      // calls cost more than the contact law itself).
      const SimTK::Transform& X_WA = A.mob->getBodyTransform(state);
      const SimTK::SpatialVec& V_WA = A.mob->getBodyVelocity(state);
      SimTK::Transform X_WB;
      SimTK::SpatialVec V_WB(SimTK::Vec3(0), SimTK::Vec3(0));
      const ContactGeometry* gb = nullptr;
      if (!half_space) {
        X_WB = bodies_[s.into].mob->getBodyTransform(state);
        V_WB = bodies_[s.into].mob->getBodyVelocity(state);
        gb = bodies_[s.into].geometry;
      }
      const SimTK::Transform X_BW = ~X_WB;
      const double w = ga.point_area * share;
      SimTK::Vec3 force_a(0), torque_a(0), force_b(0), torque_b(0);
      for (int i : s.skin) {
        const SimTK::Vec3 p_W = X_WA * to_simtk(ga.points[i]);
        SimTK::Vec3 n_W(0, 0, 1);
        double d;
        if (half_space) {
          d = p_W[2];
        } else {
          Eigen::Vector3d grad;
          d = gb->field->distance(to_eigen(X_BW * p_W), &grad);
          if (d < 0) {
            const double g = grad.norm();
            if (!(g > 0)) d = 0;
            else n_W = X_WB.R() * to_simtk(grad / g);
          }
        }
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
        const SimTK::Vec3 r_a = p_W - X_WA.p(), r_b = p_W - X_WB.p();
        const SimTK::Vec3 v_rel = (V_WA[1] + SimTK::cross(V_WA[0], r_a)) - (V_WB[1] + SimTK::cross(V_WB[0], r_b));
        const double v_n = SimTK::dot(v_rel, n_W);
        const double f_n =
            m.stiffness * w * depth * (1 + depth / m.stiffening) * std::max(0.0, 1 - m.dissipation * v_n);
        // Bristle: stretch from the anchor (in B, carried with it), tangential part only.
        const SimTK::Vec3 q_W = s.stuck[i] ? (half_space ? to_simtk(s.anchor[i]) : X_WB * to_simtk(s.anchor[i])) : p_W;
        SimTK::Vec3 stretch = p_W - q_W;
        stretch -= SimTK::dot(stretch, n_W) * n_W;
        const SimTK::Vec3 v_t = v_rel - v_n * n_W;
        SimTK::Vec3 f_t = -(m.bristle_stiffness * w) * stretch - (m.bristle_damping * w) * v_t;
        const double cap = m.friction * f_n, ft = f_t.norm();
        SimTK::Vec3 new_anchor_W = q_W;
        if (ft > cap) {
          f_t *= cap / ft;
          const double len = stretch.norm(), allowed = cap / (m.bristle_stiffness * w);
          if (len > allowed) new_anchor_W = p_W - stretch * (allowed / len);  // slide the anchor along
        }
        s.proposed_stuck[i] = 1;
        s.proposed[i] = to_eigen(half_space ? new_anchor_W : X_BW * new_anchor_W);
        const SimTK::Vec3 f_W = f_n * n_W + f_t;
        force_a += f_W;
        torque_a += SimTK::cross(r_a, f_W);
        force_b -= f_W;
        torque_b -= SimTK::cross(r_b, f_W);
        if (samples) samples->push_back({static_cast<int>(pi), s.from, s.into, to_eigen(p_W), to_eigen(n_W), to_eigen(f_W)});
      }
      if (body_forces) {
        (*body_forces)[A.mobod] += SimTK::SpatialVec(torque_a, force_a);
        if (!half_space) (*body_forces)[bodies_[s.into].mobod] += SimTK::SpatialVec(torque_b, force_b);
      }
    }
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

}  // namespace glab
