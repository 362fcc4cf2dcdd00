#include "sim/detail/kinematic_moves.hpp"

#include <algorithm>

namespace glab {

ApproachStart approach_start(const OpenGripperShapes& gripper, const Eigen::Isometry3d& X_WG, const PlacedShapes& world,
                             double standoff, double gap) {
  const Eigen::Vector3d approach_W = X_WG.linear().col(2);
  auto free_at = [&](double back) {
    Eigen::Isometry3d X = X_WG;
    X.translation() -= back * approach_W;
    const std::pair<const CollisionShape*, Eigen::Isometry3d> parts[3] = {
        {gripper.base, X * gripper.X_GBase}, {gripper.right, X * gripper.X_GR}, {gripper.left, X * gripper.X_GL}};
    for (const auto& [shape, X_W] : parts)
      for (const auto& [other, X_Wo] : world)
        if (collide(*shape, X_W, *other, X_Wo)) return false;
    return true;
  };
  ApproachStart out;
  out.blocked = !free_at(standoff);
  if (out.blocked) {
    out.back = standoff;
    return out;
  }
  double contact_at = -1;
  // The standoff itself was just found free: walk in from one step inside it.
  for (double back = standoff - 5e-3; back > 0; back -= 5e-3)
    if (!free_at(back)) {
      contact_at = back;
      break;
    }
  if (contact_at <= 0) {
    out.back = std::min(standoff, gap);
    return out;
  }
  double lo = contact_at, hi = std::min(standoff, contact_at + 5e-3);  // lo collides, hi is free
  while (hi - lo > 1e-3) {
    const double mid = (lo + hi) / 2;
    (free_at(mid) ? hi : lo) = mid;
  }
  out.back = std::min(standoff, hi + gap);
  return out;
}

double free_close_travel(const CollisionShape& finger, const Eigen::Isometry3d& X_WF, const Eigen::Vector3d& move_W,
                         const PlacedShapes& others, double travel, double gap) {
  constexpr double kProbe = 0.5e-3;  // m: the small move within the gap
  for (const auto& [other, X_Wo] : others) {
    auto gap_at = [&, &o = *other, &X_Woi = X_Wo](double t) {
      return distance(finger, Eigen::Translation3d(t * move_W) * X_WF, o, X_Woi);
    };
    double t = 0, d = gap_at(0);
    for (int k = 0; k < 64 && t < travel; ++k) {
      if (d >= gap + kProbe) {
        t = std::min(travel, t + d - gap);
        d = gap_at(t);
        continue;
      }
      const double d_next = gap_at(t + kProbe);
      // Closing in, or still touching (friction with it must be simulated): stop here. An equal gap is a surface
      // alongside.
      if (!(d_next >= d - 1e-7 && d_next > 0)) break;
      t += kProbe;
      d = d_next;
    }
    travel = std::min(travel, t);
  }
  return travel;
}

}  // namespace glab
