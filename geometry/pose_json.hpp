// Poses in the project's JSON (results, records, exports): {"position": [x, y, z], "quaternion_wxyz": [w, x, y, z]}.
#pragma once

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

namespace glab {

nlohmann::json pose_to_json(const Eigen::Isometry3d& X);
Eigen::Isometry3d pose_from_json(const nlohmann::json& j);  // the quaternion normalised

}  // namespace glab
