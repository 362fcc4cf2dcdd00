#include "sim/detail/gripper_forces.hpp"

#include <algorithm>

namespace glab {

Eigen::Vector3d BasePath::position_W(double t) const {
  Eigen::Vector3d p = grasp_W;
  if (t < t_move + move_time)
    p = start_W + (grasp_W - start_W) * std::clamp((t - t_move) / std::max(move_time, 1e-12), 0.0, 1.0);
  if (t > lift_start) p.z() += std::min(lift_height, lift_speed * (t - lift_start));
  return p;
}

Eigen::Vector3d BasePath::velocity_W(double t) const {
  if (t >= t_move && t < t_move + move_time) return (grasp_W - start_W) / move_time;
  if (t > lift_start && lift_speed * (t - lift_start) < lift_height) return {0, 0, lift_speed};
  return Eigen::Vector3d::Zero();
}

void BaseMotion::calcPrescribedPosition(const SimTK::State& s, int nq, SimTK::Real* q) const {
  const Eigen::Vector3d p = path_->R_GW * path_->position_W(s.getTime());
  for (int i = 0; i < nq; ++i) q[i] = p[i];
}

void BaseMotion::calcPrescribedPositionDot(const SimTK::State& s, int nq, SimTK::Real* qdot) const {
  const Eigen::Vector3d v = path_->R_GW * path_->velocity_W(s.getTime());
  for (int i = 0; i < nq; ++i) qdot[i] = v[i];
}

void BaseMotion::calcPrescribedPositionDotDot(const SimTK::State&, int nq, SimTK::Real* qdotdot) const {
  for (int i = 0; i < nq; ++i) qdotdot[i] = 0;
}

void BodyWeights::realizeTopology(SimTK::State&) const {
  bodies_.clear();
  for (SimTK::MobilizedBodyIndex b(1); b < matter_.getNumBodies(); ++b) {
    const SimTK::MobilizedBody& mobod = matter_.getMobilizedBody(b);
    const SimTK::MassProperties& mp = mobod.getBody().getDefaultRigidBodyMassProperties();
    bodies_.push_back({&mobod, mp.getMass(), mp.getMassCenter()});
  }
}

void BodyWeights::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                            SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  for (const Weighed& b : bodies_) {
    const SimTK::Vec3 p_CB_G = b.mobod->getBodyTransform(s).R() * b.com_B;
    const SimTK::Vec3 F_CB_G = b.mass * gravity_;
    body_forces[b.mobod->getMobilizedBodyIndex()] += SimTK::SpatialVec(p_CB_G % F_CB_G, F_CB_G);
  }
}

void ServoCommand::target_at(double t, double& position, double& velocity) const {
  position = open;
  velocity = 0;
  if (t > close_start) {
    position = open - speed * (t - close_start);
    velocity = -speed;
    if (position < target_min) {
      position = target_min;
      velocity = 0;
    }
  }
}

// Gains for a 0.05 kg finger. The implicit step takes them at any step (docs/physics.md); the explicit one needs
// Kv h / m and Kp h^2 / m well inside its bounds (2 and 4): 0.4 and 0.05 at 0.5 ms.
namespace {
constexpr double kKp = 1e4, kKv = 40;        // N/m, N s/m
constexpr double kStopK = 1e5, kStopD = 1.0;  // N/m, s/m

// The PD law before its force limit.
double servo_demand(double target, double target_v, double q, double u) {
  return kKp * (target - q) + kKv * (target_v - u);
}
}  // namespace

double finger_servo_force(double target, double target_v, double q, double u, double limit) {
  return std::clamp(servo_demand(target, target_v, q, u), -limit, limit);
}

void finger_servo_derivatives(double target, double target_v, double q, double u, double limit, double& k, double& c) {
  const double raw = servo_demand(target, target_v, q, u);
  const bool free = -limit < raw && raw < limit;
  k = free ? kKp : 0;
  c = free ? kKv : 0;
}

void finger_stop_derivatives(double q, double u, double s_min, double s_max, double& k, double& c) {
  k = c = 0;
  const double x = q > s_max ? q - s_max : q < s_min ? q - s_min : 0;
  const double sign = x > 0 ? 1 : -1;
  // Beyond a bound f = -k x (1 + sign d u) while that pushes back, else 0.
  if (x == 0 || !(1 + sign * kStopD * u > 0)) return;
  k = kStopK * (1 + sign * kStopD * u);
  c = kStopK * x * sign * kStopD;
}

double finger_stop_force(double q, double u, double s_min, double s_max) {
  if (q > s_max) {
    const double x = q - s_max, fraw = kStopK * x * (1 + kStopD * u);
    return std::min(0.0, -fraw);
  }
  if (q < s_min) {
    const double x = q - s_min, fraw = kStopK * x * (1 - kStopD * u);
    return std::max(0.0, -fraw);
  }
  return 0;
}

void FingerServo::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                            SimTK::Vector& mobility) const {
  double target, target_v;
  cmd_->target_at(s.getTime(), target, target_v);
  const SimTK::MobilizerQIndex q0(0);
  const SimTK::MobilizerUIndex u0(0);
  const double qr = right_.getOneQ(s, q0), ql = left_.getOneQ(s, q0);
  const double ur = right_.getOneU(s, u0), ul = left_.getOneU(s, u0);
  // Applied only beyond a bound, as the stop elements were: adding their zero would still round -0 differently.
  if (qr > s_max_ || qr < s_min_) right_.applyOneMobilityForce(s, u0, finger_stop_force(qr, ur, s_min_, s_max_), mobility);
  if (ql > s_max_ || ql < s_min_) left_.applyOneMobilityForce(s, u0, finger_stop_force(ql, ul, s_min_, s_max_), mobility);
  const double sideways = kCouple * (ur - ul) / 2;
  right_.applyOneMobilityForce(s, u0, finger_servo_force(target, target_v, qr, ur, limit_) - sideways, mobility);
  left_.applyOneMobilityForce(s, u0, finger_servo_force(target, target_v, ql, ul, limit_) + sideways, mobility);
}

FingerServo::Linearization FingerServo::linearization(const SimTK::State& s) const {
  double target, target_v;
  cmd_->target_at(s.getTime(), target, target_v);
  const SimTK::MobilizerQIndex q0(0);
  const SimTK::MobilizerUIndex u0(0);
  Linearization out;
  for (int i = 0; i < 2; ++i) {
    const double q = finger(i).getOneQ(s, q0), u = finger(i).getOneU(s, u0);
    double k, c, k_stop, c_stop;
    finger_servo_derivatives(target, target_v, q, u, limit_, k, c);
    finger_stop_derivatives(q, u, s_min_, s_max_, k_stop, c_stop);
    out.stiffness[i] = k + k_stop;
    out.damping[i][i] = c + c_stop + kCouple / 2;
    out.damping[i][1 - i] = -kCouple / 2;
  }
  return out;
}

}  // namespace glab
