#include "sim/detail/contact_forces.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/errors.hpp"

namespace glab {
namespace {

SimTK::Vec3 to_simtk(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d to_eigen(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }

// The body's pose; the half-space (table) is the world itself.
SimTK::Transform pose(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s,
                      SimTK::MobilizedBodyIndex b) {
  return matter.getMobilizedBody(b).getBodyTransform(s);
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
  if (with_field)
    g.field = std::make_shared<const SignedDistanceField>(SignedDistanceField::build(mesh, cell, std::max(4e-3, 4 * cell)));
  return g;
}

int ContactForces::add_body(SimTK::MobilizedBodyIndex mobod, const ContactGeometry* geometry) {
  bodies_.push_back({mobod, geometry});
  return static_cast<int>(bodies_.size()) - 1;
}

int ContactForces::add_pair(int a, int b, const ContactMaterial& material) {
  Pair p;
  p.material = material;
  auto side = [&](int from, int into) {
    Side s;
    s.from = from;
    s.into = into;
    const std::size_t n = bodies_[from].geometry->points.size();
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
  commits_ = 1;
  max_depth_ = 0;
  refresh_skin(state);
}

void ContactForces::refresh_skin(const SimTK::State& state) {
  for (auto& p : pairs_)
    for (auto& s : p.sides) {
      const ContactGeometry& from = *bodies_[s.from].geometry;
      const SimTK::Transform X_WA = pose(matter_, state, bodies_[s.from].mobod);
      const SimTK::Transform X_BW =
          s.into == kHalfSpace ? SimTK::Transform() : ~pose(matter_, state, bodies_[s.into].mobod);
      std::vector<int> skin;
      for (std::size_t i = 0; i < from.points.size(); ++i) {
        const SimTK::Vec3 p_W = X_WA * to_simtk(from.points[i]);
        const double d = s.into == kHalfSpace ? p_W[2] : bodies_[s.into].geometry->field->distance(to_eigen(X_BW * p_W));
        if (d < skin_) skin.push_back(static_cast<int>(i));
      }
      // Points leaving the skin are not touching; their anchors lapse.
      std::vector<char> keep(from.points.size(), 0);
      for (int i : skin) keep[i] = 1;
      for (std::size_t i = 0; i < keep.size(); ++i)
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
  if (commits_++ % 8 == 0) refresh_skin(state);
}

template <typename Visit>
void ContactForces::evaluate(const SimTK::State& state, Visit&& visit) const {
  for (std::size_t pi = 0; pi < pairs_.size(); ++pi) {
    const Pair& pair = pairs_[pi];
    const ContactMaterial& m = pair.material;
    pair.touching = false;
    const double share = pair.sides.size() == 2 ? 0.5 : 1.0;  // each side carries half of a two-sided contact
    for (const Side& s : pair.sides) {
      const Body& A = bodies_[s.from];
      const bool half_space = s.into == kHalfSpace;
      const SimTK::MobilizedBody& mob_a = matter_.getMobilizedBody(A.mobod);
      const SimTK::Transform X_WA = mob_a.getBodyTransform(state);
      SimTK::Transform X_WB;
      const SimTK::MobilizedBody* mob_b = nullptr;
      if (!half_space) {
        mob_b = &matter_.getMobilizedBody(bodies_[s.into].mobod);
        X_WB = mob_b->getBodyTransform(state);
      }
      const double w = A.geometry->point_area * share;
      for (int i : s.skin) {
        const SimTK::Vec3 p_A = to_simtk(A.geometry->points[i]);
        const SimTK::Vec3 p_W = X_WA * p_A;
        SimTK::Vec3 p_B(0), n_W(0, 0, 1);
        double d;
        if (half_space) {
          d = p_W[2];
          n_W = SimTK::Vec3(0, 0, 1);
        } else {
          p_B = ~X_WB * p_W;
          Eigen::Vector3d grad;
          d = bodies_[s.into].geometry->field->distance(to_eigen(p_B), &grad);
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
        max_depth_ = std::max(max_depth_, depth);
        pair.touching = true;
        SimTK::Vec3 v_rel = mob_a.findStationVelocityInGround(state, p_A);
        if (mob_b) v_rel -= mob_b->findStationVelocityInGround(state, p_B);
        const double v_n = SimTK::dot(v_rel, n_W);
        const double f_n = m.stiffness * w * depth * std::max(0.0, 1 - m.dissipation * v_n);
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
        s.proposed[i] = to_eigen(half_space ? new_anchor_W : ~X_WB * new_anchor_W);
        const SimTK::Vec3 f_W = f_n * n_W + f_t;
        visit(static_cast<int>(pi), s, mob_a, p_A, mob_b, p_B, p_W, n_W, f_W);
      }
    }
  }
}

void ContactForces::calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                              SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  evaluate(state, [&](int, const Side&, const SimTK::MobilizedBody& a, const SimTK::Vec3& p_A,
                      const SimTK::MobilizedBody* b, const SimTK::Vec3& p_B, const SimTK::Vec3&, const SimTK::Vec3&,
                      const SimTK::Vec3& f_W) {
    a.applyForceToBodyPoint(state, p_A, f_W, body_forces);
    if (b) b->applyForceToBodyPoint(state, p_B, -f_W, body_forces);
  });
}

std::vector<ContactSample> ContactForces::contacts(const SimTK::State& state) const {
  std::vector<ContactSample> out;
  evaluate(state, [&](int pair, const Side& s, const SimTK::MobilizedBody&, const SimTK::Vec3&,
                      const SimTK::MobilizedBody*, const SimTK::Vec3&, const SimTK::Vec3& p_W, const SimTK::Vec3& n_W,
                      const SimTK::Vec3& f_W) {
    out.push_back({pair, s.from, s.into, to_eigen(p_W), to_eigen(n_W), to_eigen(f_W)});
  });
  return out;
}

bool ContactForces::pair_touching(int pair) const { return pairs_[pair].touching; }

}  // namespace glab
