#include "geometry/detail/arrangement.hpp"

#include <cmath>

namespace glab::detail {
namespace {

// The crossing point of edge p-q with the line, computed from the lexicographically smaller end so that the two cells
// sharing the edge (which traverse it in opposite directions) get bit-identical points.
Eigen::Vector2d crossing(Eigen::Vector2d p, Eigen::Vector2d q, double sp, double sq) {
  if (q.x() < p.x() || (q.x() == p.x() && q.y() < p.y())) {
    std::swap(p, q);
    std::swap(sp, sq);
  }
  const double t = sp / (sp - sq);
  return p + t * (q - p);
}

}  // namespace

std::vector<ConvexPolygon> split_by_lines(const ConvexPolygon& domain, const std::vector<Line2>& lines, double eps) {
  std::vector<ConvexPolygon> cells = {domain};
  for (const Line2& line : lines) {
    std::vector<ConvexPolygon> next;
    next.reserve(cells.size() + 8);
    for (const ConvexPolygon& cell : cells) {
      const std::size_t n = cell.size();
      std::vector<double> side(n);
      bool has_neg = false, has_pos = false;
      for (std::size_t i = 0; i < n; ++i) {
        double s = line.normal.dot(cell[i]) - line.offset;
        if (std::abs(s) <= eps) s = 0;
        side[i] = s;
        has_neg |= s < 0;
        has_pos |= s > 0;
      }
      if (!(has_neg && has_pos)) {
        next.push_back(cell);
        continue;
      }
      ConvexPolygon neg, pos;
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1) % n;
        if (side[i] <= 0) neg.push_back(cell[i]);
        if (side[i] >= 0) pos.push_back(cell[i]);
        if ((side[i] < 0 && side[j] > 0) || (side[i] > 0 && side[j] < 0)) {
          const Eigen::Vector2d x = crossing(cell[i], cell[j], side[i], side[j]);
          neg.push_back(x);
          pos.push_back(x);
        }
      }
      next.push_back(std::move(neg));
      next.push_back(std::move(pos));
    }
    cells = std::move(next);
  }
  return cells;
}

}  // namespace glab::detail
