#include "geometry/pose_json.hpp"

namespace glab {

nlohmann::json pose_to_json(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.rotation());
  const Eigen::Vector3d& p = X.translation();
  return {{"position", {p.x(), p.y(), p.z()}}, {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}

Eigen::Isometry3d pose_from_json(const nlohmann::json& j) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const auto& p = j.at("position");
  const auto& q = j.at("quaternion_wxyz");
  X.translation() << p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>();
  X.linear() = Eigen::Quaterniond(q.at(0).get<double>(), q.at(1).get<double>(), q.at(2).get<double>(),
                                  q.at(3).get<double>())
                   .normalized()
                   .toRotationMatrix();
  return X;
}

}  // namespace glab
