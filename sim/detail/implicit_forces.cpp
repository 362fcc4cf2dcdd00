#include "sim/detail/implicit_forces.hpp"

#include <Eigen/Cholesky>
#include <stdexcept>

#include "geometry/errors.hpp"

namespace glab {

void ImplicitForces::correct(const SimTK::State& s, double h, SimTK::Vector& u1) {
  const int nu = s.getNU();
  if (index_of_u_.size() != static_cast<std::size_t>(nu)) {
    index_of_u_.assign(static_cast<std::size_t>(nu), -1);
    mark_.assign(static_cast<std::size_t>(nu), 0);
    is_free_.assign(static_cast<std::size_t>(nu), 0);
    for (SimTK::UIndex u : matter_.getFreeUIndex(s)) is_free_[static_cast<std::size_t>(int(u))] = 1;
    for (int i = 0; i < 2; ++i) finger_u_[i] = int(servo_.finger(i).getFirstUIndex(s));
  }
  // The speeds solved for: the free ones the linearized forces reach. The others keep the explicit step's value
  // (nothing stiff acts on them, and their block of the system is M alone).
  std::fill(mark_.begin(), mark_.end(), 0);
  for (int u : finger_u_) mark_[static_cast<std::size_t>(u)] = 1;
  contact_.mark_implicit_speeds(s, mark_);
  active_.clear();
  for (int u = 0; u < nu; ++u) {
    const bool solved = mark_[static_cast<std::size_t>(u)] && is_free_[static_cast<std::size_t>(u)];
    index_of_u_[static_cast<std::size_t>(u)] = solved ? static_cast<int>(active_.size()) : -1;
    if (solved) active_.push_back(u);
  }
  const int na = static_cast<int>(active_.size());
  if (na == 0) return;
  A_.setZero(na, na);
  rhs_.setZero(na);
  GLAB_ASSERT(s.getUDot().hasContiguousData() && s.getU().hasContiguousData() && u1.hasContiguousData());
  const double* udot = s.getUDot().getContiguousScalarData();
  const double* u0 = s.getU().getContiguousScalarData();
  // The fingers' servo, stops and sideways damper, on the sliders' own speeds (qdot = u).
  const FingerServo::Linearization fl = servo_.linearization(s);
  for (int i = 0; i < 2; ++i) {
    const int ai = index_of_u_[static_cast<std::size_t>(finger_u_[i])];
    if (ai < 0) continue;
    A_(ai, ai) += h * h * fl.stiffness[i];
    rhs_[ai] -= h * h * fl.stiffness[i] * (u0[finger_u_[i]] + h * udot[finger_u_[i]]);
    for (int j = 0; j < 2; ++j) {
      const int aj = index_of_u_[static_cast<std::size_t>(finger_u_[j])];
      if (aj < 0) continue;
      A_(ai, aj) += h * fl.damping[i][j];
      rhs_[ai] -= h * fl.damping[i][j] * h * udot[finger_u_[j]];
    }
  }
  contact_.add_implicit_terms(s, h, udot, index_of_u_, A_, rhs_);
  contact_.add_mass(s, index_of_u_, A_);
  const Eigen::LLT<Eigen::MatrixXd> llt(A_);
  // M is positive definite and the linearized terms semi-definite: only a state gone non-finite fails here.
  if (llt.info() != Eigen::Success) throw std::runtime_error("the implicit step's matrix is not positive definite");
  const Eigen::VectorXd du = llt.solve(rhs_);
  double* u1p = u1.updContiguousScalarData();
  for (int i = 0; i < na; ++i) u1p[active_[static_cast<std::size_t>(i)]] += du[i];
}

}  // namespace glab
