#include "sim/grasp_filter.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "geometry/errors.hpp"

namespace glab {
namespace {

using Coordinates = Eigen::Matrix<double, 7, 1>;

Coordinates coordinates(const Eigen::Isometry3d& X) {
  const Eigen::AngleAxisd eaa(X.rotation());
  Coordinates g;
  g << X.translation(), eaa.axis(), eaa.angle();
  return g;
}

double distance(const Coordinates& a, const Coordinates& b, const FilterSettings& s) {
  const Coordinates diff = (b - a).cwiseAbs();
  return std::max(diff.head<3>().maxCoeff() / s.distance, diff.tail<4>().maxCoeff() / s.angle);
}

}  // namespace

double grasp_distance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, const FilterSettings& s) {
  return distance(coordinates(a), coordinates(b), s);
}

std::vector<std::size_t> filter_grasps(const std::vector<Eigen::Isometry3d>& poses, const std::vector<double>& quality,
                                       const FilterSettings& s) {
  GLAB_ASSERT(poses.size() == quality.size());
  GLAB_ASSERT(s.distance > 0 && s.angle > 0);
  const std::size_t n = poses.size();
  std::vector<Coordinates> g(n);
  for (std::size_t i = 0; i < n; ++i) g[i] = coordinates(poses[i]);

  using Cell = std::array<long long, 3>;
  struct CellHash {
    std::size_t operator()(const Cell& c) const {
      return static_cast<std::size_t>(c[0] * 73856093LL ^ c[1] * 19349663LL ^ c[2] * 83492791LL);
    }
  };
  auto cell_of = [&](const Coordinates& c) {
    return Cell{static_cast<long long>(std::floor(c[0] / s.distance)), static_cast<long long>(std::floor(c[1] / s.distance)),
                static_cast<long long>(std::floor(c[2] / s.distance))};
  };
  std::unordered_map<Cell, std::vector<std::size_t>, CellHash> grid;
  grid.reserve(n);
  for (std::size_t i = 0; i < n; ++i) grid[cell_of(g[i])].push_back(i);

  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return quality[a] > quality[b]; });

  std::vector<char> removed(n, 0);
  std::vector<std::size_t> kept;
  for (std::size_t i : order) {
    if (removed[i]) continue;
    kept.push_back(i);
    removed[i] = 1;
    const Cell c = cell_of(g[i]);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid.end()) continue;
          for (std::size_t j : it->second)
            if (!removed[j] && distance(g[i], g[j], s) < 1) removed[j] = 1;
        }
  }
  return kept;
}

}  // namespace glab
