// ContactForces' part in the linearly implicit step (sim/detail/implicit_forces.hpp): each point's derivatives summed
// per side during the force evaluation, and the sides' and bodies' terms mapped to the step's free speeds.
#include <cmath>

#include "geometry/errors.hpp"
#include "sim/detail/contact_forces.hpp"
#include "sim/detail/contact_law.hpp"
#include "sim/detail/simbody_convert.hpp"

namespace glab {

namespace {
Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& p) {
  return (Eigen::Matrix3d() << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0).finished();
}
}  // namespace

// H = h C + h^2 K = a n n^T + b (I - n n^T - t t^T): S^T H S = (a - b) s_n s_n^T - b s_t s_t^T + b S^T S, with
// s_x = S^T x = [p x x; x].
void ContactForces::add_point_terms(const Side& s, double h, const SimTK::Vec3& p, const SimTK::Vec3& n,
                                    const SimTK::Vec3& v_rel, const PointContact& c) {
  const double a = h * c.c_nn + h * h * c.k_nn, b = h * c.c_tt + h * h * c.k_tt;
  const Eigen::Vector3d pe = to_eigen(p);
  const auto rank_one = [&](const SimTK::Vec3& x, double weight) {
    Eigen::Matrix<double, 6, 1> sx;
    const SimTK::Vec3 m = SimTK::cross(p, x);
    sx << m[0], m[1], m[2], x[0], x[1], x[2];
    s.implicit_q.selfadjointView<Eigen::Lower>().rankUpdate(sx, weight);
  };
  rank_one(n, a - b);
  if (c.k_tt > 0 && c.along != SimTK::Vec3(0)) rank_one(c.along, -b);
  s.implicit_b0 += b;
  s.implicit_b1 += b * pe;
  s.implicit_b2.selfadjointView<Eigen::Lower>().rankUpdate(pe, b);
  // h^2 K v_rel, as a spatial force about B's origin.
  const double vn = SimTK::dot(n, v_rel), va = SimTK::dot(c.along, v_rel);
  const SimTK::Vec3 kv = (h * h) * (c.k_nn * vn * n + c.k_tt * (v_rel - vn * n - va * c.along));
  const SimTK::Vec3 m = SimTK::cross(p, kv);
  s.implicit_b.head<3>() += Eigen::Vector3d(m[0], m[1], m[2]);
  s.implicit_b.tail<3>() += Eigen::Vector3d(kv[0], kv[1], kv[2]);
  s.implicit_touched = true;
}

// The side's whole Q: the rank-one sums (lower triangle) and the isotropic part.
void ContactForces::finish_side_terms(const Side& s) {
  const Eigen::Matrix<double, 6, 6> full = s.implicit_q.selfadjointView<Eigen::Lower>();
  Eigen::Matrix<double, 6, 6>& q = s.implicit_q;
  q = full;
  const Eigen::Matrix3d b2 = s.implicit_b2.selfadjointView<Eigen::Lower>();
  const Eigen::Vector3d& b1 = s.implicit_b1;
  q.topLeftCorner<3, 3>() += b2.trace() * Eigen::Matrix3d::Identity() - b2;
  q.topRightCorner<3, 3>() += cross_matrix(b1);
  q.bottomLeftCorner<3, 3>() -= cross_matrix(b1);
  q.bottomRightCorner<3, 3>() += s.implicit_b0 * Eigen::Matrix3d::Identity();
}

void ContactForces::find_jacobians(const SimTK::State& state) const {
  jacobians_.assign(bodies_.size(), {});
  SimTK::Matrix J;
  const int nu = state.getNU();
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    for (const SimTK::MobilizedBody* m = bodies_[i].mob; !m->isGround(); m = &m->getParentMobilizedBody()) {
      const bool free_on_ground =
          SimTK::MobilizedBody::Free::isInstanceOf(*m) && m->getParentMobilizedBody().isGround();
      GLAB_ASSERT(free_on_ground || SimTK::MobilizedBody::Translation::isInstanceOf(*m) ||
                  SimTK::MobilizedBody::Slider::isInstanceOf(*m) || SimTK::MobilizedBody::Weld::isInstanceOf(*m));
    }
    matter_.calcFrameJacobian(state, bodies_[i].mobod, SimTK::Vec3(0), J);
    BodyJacobian& out = jacobians_[i];
    for (int j = 0; j < nu; ++j) {
      Eigen::Matrix<double, 6, 1> col;
      for (int r = 0; r < 6; ++r) col[r] = J(r, j);
      if (col.isZero(0.0)) continue;
      out.u.push_back(j);
      out.J.conservativeResize(6, out.J.cols() + 1);
      out.J.col(out.J.cols() - 1) = col;
    }
  }
}

void ContactForces::add_mass(const SimTK::State& state, const std::vector<int>& index_of_u, Eigen::MatrixXd& A) const {
  if (jacobians_.size() != bodies_.size()) find_jacobians(state);
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const BodyJacobian& body = jacobians_[b];
    int cols[8], idx[8], nc = 0;
    for (std::size_t k = 0; k < body.u.size(); ++k)
      if (index_of_u[static_cast<std::size_t>(body.u[k])] >= 0) {
        GLAB_ASSERT(nc < 8);
        cols[nc] = static_cast<int>(k);
        idx[nc++] = index_of_u[static_cast<std::size_t>(body.u[k])];
      }
    if (nc == 0) continue;
    // Phi = [[I_o, m [c]x], [-m [c]x, m I]] about the origin, in W.
    const SimTK::MassProperties& mp = bodies_[b].mob->getBodyMassProperties(state);
    const Eigen::Matrix3d R = to_eigen(bodies_[b].mob->getBodyTransform(state).R().asMat33());
    const double m = mp.getMass();
    const Eigen::Vector3d c = R * to_eigen(mp.getMassCenter());
    const SimTK::Mat33 I_B = mp.calcInertia().toMat33();
    const Eigen::Matrix3d I_o = R * to_eigen(I_B) * R.transpose();
    Eigen::Matrix<double, 6, 6> phi;
    phi << I_o, m * cross_matrix(c), -m * cross_matrix(c), m * Eigen::Matrix3d::Identity();
    for (int i = 0; i < nc; ++i) {
      const Eigen::Matrix<double, 6, 1> pj = phi * body.J.col(cols[i]);
      for (int j = 0; j < nc; ++j) A(idx[j], idx[i]) += body.J.col(cols[j]).dot(pj);
    }
  }
}

void ContactForces::mark_implicit_speeds(const SimTK::State& state, std::vector<char>& mark) const {
  if (jacobians_.size() != bodies_.size()) find_jacobians(state);
  for (const Pair& pair : pairs_)
    for (const Side& s : pair.sides) {
      if (!s.implicit_touched) continue;
      for (int u : jacobians_[static_cast<std::size_t>(s.from)].u) mark[static_cast<std::size_t>(u)] = 1;
      if (s.into != kTable)
        for (int u : jacobians_[static_cast<std::size_t>(s.into)].u) mark[static_cast<std::size_t>(u)] = 1;
    }
}

void ContactForces::add_implicit_terms(const SimTK::State& state, double h, const double* udot,
                                       const std::vector<int>& index_of_u, Eigen::MatrixXd& A,
                                       Eigen::VectorXd& rhs) const {
  GLAB_ASSERT(std::abs(h - implicit_h_) <= 1e-9 * h);  // the step's t1 - t0, rounded
  if (jacobians_.size() != bodies_.size()) find_jacobians(state);
  constexpr int kMaxColumns = 16;
  Eigen::Matrix<double, 6, kMaxColumns> G;
  int columns[kMaxColumns];
  for (const Pair& pair : pairs_)
    for (const Side& s : pair.sides) {
      if (!s.implicit_touched) continue;
      // G = T(o_A) R J_A - R J_B in B's frame: A's spatial velocity shifted to B's origin (v + o_A x w), less B's.
      const Eigen::Matrix3d R_BW = to_eigen((~s.implicit_X_WB.R()).asMat33());
      const Eigen::Vector3d o_A = to_eigen(s.implicit_X_BA.p());
      int nc = 0;
      const auto add = [&](const BodyJacobian& body, double sign, bool shift) {
        for (int k = 0; k < static_cast<int>(body.u.size()); ++k) {
          const Eigen::Vector3d w = R_BW * body.J.col(k).head<3>();
          Eigen::Vector3d v = R_BW * body.J.col(k).tail<3>();
          if (shift) v += o_A.cross(w);
          int c = 0;
          while (c < nc && columns[c] != body.u[static_cast<std::size_t>(k)]) ++c;
          if (c == nc) {
            GLAB_ASSERT(nc < kMaxColumns);
            columns[nc++] = body.u[static_cast<std::size_t>(k)];
            G.col(c).setZero();
          }
          G.col(c).head<3>() += sign * w;
          G.col(c).tail<3>() += sign * v;
        }
      };
      add(jacobians_[static_cast<std::size_t>(s.from)], 1, true);
      if (s.into != kTable) add(jacobians_[static_cast<std::size_t>(s.into)], -1, false);
      Eigen::Matrix<double, 6, 1> a = Eigen::Matrix<double, 6, 1>::Zero();
      for (int c = 0; c < nc; ++c) a += G.col(c) * (h * udot[columns[c]]);
      const Eigen::Matrix<double, 6, 1> y = s.implicit_q * a + s.implicit_b;
      for (int c = 0; c < nc; ++c) {
        const int j = index_of_u[static_cast<std::size_t>(columns[c])];
        if (j < 0) continue;
        rhs[j] -= G.col(c).dot(y);
        const Eigen::Matrix<double, 6, 1> qg = s.implicit_q * G.col(c);
        for (int r = 0; r < nc; ++r) {
          const int i = index_of_u[static_cast<std::size_t>(columns[r])];
          if (i >= 0) A(i, j) += G.col(r).dot(qg);
        }
      }
    }
}

}  // namespace glab
