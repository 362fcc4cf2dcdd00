// The greedy grasp filter of paper Section 3.1.3: grasps as g = (x, y, z, eaa_x, eaa_y, eaa_z, eaa_angle) (eq. 2),
// distance D = || diag(1/d, 1/d, 1/d, 1/theta, 1/theta, 1/theta, 1/theta) (g_j - g_i) ||_inf (eq. 3). In order of
// decreasing quality, each grasp not yet removed is kept and removes every grasp within D < 1 of it.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

namespace glab {

struct FilterSettings {
  double distance = 1e-3;                  // d, m
  double angle = 0.2617993877991494;       // theta, rad (15 deg)
};

double grasp_distance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, const FilterSettings& settings);

// Indices of the kept grasps, in selection order (higher quality first, ties by lower index). A spatial grid of cell
// d finds the candidates within reach, so the cost grows with the number of grasps, not its square.
std::vector<std::size_t> filter_grasps(const std::vector<Eigen::Isometry3d>& poses, const std::vector<double>& quality,
                                       const FilterSettings& settings);

}  // namespace glab
