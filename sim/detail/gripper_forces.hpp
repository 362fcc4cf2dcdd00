// Internal to sim: what moves the gripper in a grasp's Simbody system. The base follows a prescribed path (approach,
// then lift); the two fingers are driven by position servos with joint stops and a damper on their sideways mode;
// and every body carries its weight.
#pragma once

#include <Simbody.h>

#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace glab {

// The base's path in the world: straight along the approach from `start_W` to `grasp_W`, then straight up.
struct BasePath {
  Eigen::Matrix3d R_GW;  // the mobilizer frame F is the world rotated into G, so q = R_GW p_WG
  Eigen::Vector3d start_W, grasp_W;
  double t_move = 0, move_time = 0;  // the approach
  double lift_start = INFINITY, lift_height = 0, lift_speed = 0;
  Eigen::Vector3d position_W(double t) const;
  Eigen::Vector3d velocity_W(double t) const;
};

// The base's prescribed motion: BasePath at the state's time.
class BaseMotion : public SimTK::Motion::Custom::Implementation {
 public:
  explicit BaseMotion(const BasePath* path) : path_(path) {}
  SimTK::Motion::Level getLevel(const SimTK::State&) const override { return SimTK::Motion::Position; }
  void calcPrescribedPosition(const SimTK::State& s, int nq, SimTK::Real* q) const override;
  void calcPrescribedPositionDot(const SimTK::State& s, int nq, SimTK::Real* qdot) const override;
  void calcPrescribedPositionDotDot(const SimTK::State&, int nq, SimTK::Real* qdotdot) const override;

 private:
  const BasePath* path_;
};

// Gravity on every body, as SimTK::Force::Gravity computes it (the same expressions, so the same bits: each body's
// weight m g at its centre of mass, as a spatial force about its origin), without that element's lazily validated
// cache entry read at every step. It must be the system's first force element, so that the body forces are summed
// in the order Force::Gravity gave.
class BodyWeights : public SimTK::Force::Custom::Implementation {
 public:
  BodyWeights(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::Vec3& gravity) : matter_(matter), gravity_(gravity) {}
  void realizeTopology(SimTK::State&) const override;
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector&) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  struct Weighed {
    const SimTK::MobilizedBody* mobod;
    double mass;
    SimTK::Vec3 com_B;
  };
  const SimTK::SimbodyMatterSubsystem& matter_;
  SimTK::Vec3 gravity_;
  mutable std::vector<Weighed> bodies_;  // filled when the topology is realized, once every body exists
};

// The fingers' command: hold `open` until `close_start`, then ramp each finger's slider position down at `speed`
// to `target_min`.
struct ServoCommand {
  double close_start = INFINITY;
  double open = 0, target_min = 0, speed = 0.1;
  // The ramp's position and speed at time t.
  void target_at(double t, double& position, double& velocity) const;
};

// The laws, each on one slider coordinate q (m) and its speed u (m/s), as mobility forces (N, + opens):
// a PD servo toward (target, target_v), clamped at +-limit like an electric gripper's force limit;
double finger_servo_force(double target, double target_v, double q, double u, double limit);
// Force::MobilityLinearStop's law at [s_min, s_max]: beyond a bound k x (1 +- d u), only ever pushing back.
double finger_stop_force(double q, double u, double s_min, double s_max);
// Their derivatives -df/dq and -df/du at (q, u) (0 where the law is clamped or inactive).
void finger_servo_derivatives(double target, double target_v, double q, double u, double limit, double& k, double& c);
void finger_stop_derivatives(double q, double u, double s_min, double s_max, double& k, double& c);

// Both fingers: stops first, then the servo and the sideways damper, as one force element (the stops were
// MobilityLinearStop elements created just before it; one element saves their per-step parameter reads).
class FingerServo : public SimTK::Force::Custom::Implementation {
 public:
  FingerServo(const SimTK::MobilizedBody& right, const SimTK::MobilizedBody& left, double force_limit,
              const ServoCommand* cmd, double s_min, double s_max)
      : right_(right), left_(left), limit_(force_limit), cmd_(cmd), s_min_(s_min), s_max_(s_max) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobility) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
  static constexpr double kCouple = 20;  // N s/m on the fingers' common sideways speed
  // The forces' derivatives at `s` for the linearly implicit step, on the sliders' (right, left) coordinates:
  // df_i = -stiffness[i] dq_i - sum_j damping[i][j] du_j (the servo's gains while it is not at its limit, the stops'
  // beyond their bounds, and the sideways damper).
  struct Linearization {
    double stiffness[2] = {0, 0};
    double damping[2][2] = {{0, 0}, {0, 0}};
  };
  Linearization linearization(const SimTK::State& s) const;
  const SimTK::MobilizedBody& finger(int i) const { return i == 0 ? right_ : left_; }

 private:
  const SimTK::MobilizedBody &right_, &left_;
  double limit_;
  const ServoCommand* cmd_;
  double s_min_, s_max_;
};

}  // namespace glab
