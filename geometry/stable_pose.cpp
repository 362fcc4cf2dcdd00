#include "geometry/stable_pose.hpp"

#include <algorithm>

#include "geometry/convex_hull.hpp"

namespace glab {

std::vector<RestingPose> resting_poses(const TriangleMesh& mesh, const Eigen::Vector3d& com) {
  const ConvexHull hull = convex_hull(mesh.vertices);
  std::vector<RestingPose> poses;
  for (const HullFacet& f : hull.facets) {
    // Distance of the centre of mass's projection inside each edge of the support polygon.
    const double height = -(f.normal.dot(com) + f.offset);
    const Eigen::Vector3d foot = com + height * f.normal;
    double margin = INFINITY;
    for (std::size_t i = 0; i < f.vertices.size(); ++i) {
      const Eigen::Vector3d a = mesh.vertices[f.vertices[i]], b = mesh.vertices[f.vertices[(i + 1) % f.vertices.size()]];
      const Eigen::Vector3d inward = f.normal.cross(b - a).normalized();  // counter-clockwise about the normal
      margin = std::min(margin, (foot - a).dot(inward));
    }
    if (!(margin > 0)) continue;
    RestingPose pose;
    pose.com_height = height;
    pose.margin = margin;
    // Turn the facet normal to -z (shortest arc), put the facet on z = 0 and the centre of mass over the origin.
    const Eigen::Matrix3d R = Eigen::Quaterniond::FromTwoVectors(f.normal, -Eigen::Vector3d::UnitZ()).toRotationMatrix();
    pose.X_WO = Eigen::Isometry3d::Identity();
    pose.X_WO.linear() = R;
    const Eigen::Vector3d com_W = R * com;
    pose.X_WO.translation() = Eigen::Vector3d(-com_W.x(), -com_W.y(), height - com_W.z());
    poses.push_back(pose);
  }
  std::stable_sort(poses.begin(), poses.end(),
                   [](const RestingPose& a, const RestingPose& b) { return a.com_height < b.com_height; });
  return poses;
}

}  // namespace glab
