#include "geometry/detail/polygon.hpp"

#include <numeric>

namespace glab::detail {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

bool inside_or_on(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                  const Eigen::Vector2d& c) {
  return cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0;
}

}  // namespace

double twice_signed_area(const std::vector<Eigen::Vector2d>& polygon) {
  double a = 0;
  for (std::size_t i = 0, n = polygon.size(); i < n; ++i) {
    const auto& p = polygon[i];
    const auto& q = polygon[(i + 1) % n];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return a;
}

std::optional<std::vector<std::array<int, 3>>> triangulate_polygon(const std::vector<Eigen::Vector2d>& polygon) {
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> remaining(polygon.size());
  std::iota(remaining.begin(), remaining.end(), 0);
  while (remaining.size() > 3) {
    const std::size_t n = remaining.size();
    bool clipped = false;
    for (std::size_t i = 0; i < n && !clipped; ++i) {
      const int ia = remaining[(i + n - 1) % n], ib = remaining[i], ic = remaining[(i + 1) % n];
      const auto &a = polygon[ia], &b = polygon[ib], &c = polygon[ic];
      if (cross(a, b, c) <= 0) continue;  // reflex or collinear corner: not an ear
      bool blocked = false;
      for (int j : remaining) {
        if (j == ia || j == ib || j == ic) continue;
        if (polygon[j] == a || polygon[j] == b || polygon[j] == c) continue;
        if (inside_or_on(polygon[j], a, b, c)) {
          blocked = true;
          break;
        }
      }
      if (blocked) continue;
      triangles.push_back({ia, ib, ic});
      remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (!clipped) return std::nullopt;
  }
  // The last three must make a proper triangle too: a skipped remainder would leave its edges uncovered.
  if (remaining.size() < 3 || cross(polygon[remaining[0]], polygon[remaining[1]], polygon[remaining[2]]) <= 0)
    return std::nullopt;
  triangles.push_back({remaining[0], remaining[1], remaining[2]});
  return triangles;
}

}  // namespace glab::detail
