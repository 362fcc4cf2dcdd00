// Internal: splits a convex polygon into convex cells along a set of lines (a line arrangement restricted to the
// polygon). Cells share whole edges, so the cells form a conforming subdivision without T-junctions.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace glab::detail {

struct Line2 {
  Eigen::Vector2d normal;  // points p with normal.dot(p) == offset
  double offset = 0;
};

using ConvexPolygon = std::vector<Eigen::Vector2d>;  // counter-clockwise

// Points closer than `eps` to a line count as on it (no sliver cells thinner than eps).
std::vector<ConvexPolygon> split_by_lines(const ConvexPolygon& domain, const std::vector<Line2>& lines, double eps);

}  // namespace glab::detail
