// Internal: simple-polygon triangulation (ear clipping), used for hole caps and extruded shapes.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

namespace glab::detail {

// Triangulates a simple polygon given counter-clockwise; returns index triples into `polygon`, each
// counter-clockwise, covering every edge. Returns nullopt when that is impossible (self-intersecting, collinear or
// clockwise input), so the caller can fall back.
std::optional<std::vector<std::array<int, 3>>> triangulate_polygon(const std::vector<Eigen::Vector2d>& polygon);

// Twice the signed area (positive for counter-clockwise).
double twice_signed_area(const std::vector<Eigen::Vector2d>& polygon);

}  // namespace glab::detail
