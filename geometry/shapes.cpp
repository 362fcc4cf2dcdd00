#include "geometry/shapes.hpp"

#include <cmath>
#include <numbers>

#include "geometry/detail/polygon.hpp"
#include "geometry/errors.hpp"

namespace glab {

TriangleMesh make_box(const Eigen::Vector3d& size) {
  GLAB_ASSERT((size.array() > 0).all());
  const std::vector<Eigen::Vector2d> outline = {{-size.x() / 2, -size.y() / 2},
                                                {size.x() / 2, -size.y() / 2},
                                                {size.x() / 2, size.y() / 2},
                                                {-size.x() / 2, size.y() / 2}};
  return make_extruded(outline, -size.z() / 2, size.z() / 2);
}

TriangleMesh make_revolved(const std::vector<Eigen::Vector2d>& profile, int segments) {
  GLAB_ASSERT(profile.size() >= 2 && segments >= 3);
  TriangleMesh mesh;
  const int rings = static_cast<int>(profile.size());
  for (const auto& rz : profile) {
    GLAB_ASSERT(rz.x() > 0);
    for (int s = 0; s < segments; ++s) {
      const double a = 2 * std::numbers::pi * s / segments;
      mesh.vertices.emplace_back(rz.x() * std::cos(a), rz.x() * std::sin(a), rz.y());
    }
  }
  auto at = [&](int ring, int s) { return ring * segments + (s % segments); };
  for (int r = 0; r + 1 < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      mesh.faces.push_back({at(r, s), at(r, s + 1), at(r + 1, s + 1)});
      mesh.faces.push_back({at(r, s), at(r + 1, s + 1), at(r + 1, s)});
    }
  const int bottom = static_cast<int>(mesh.vertices.size());
  mesh.vertices.emplace_back(0, 0, profile.front().y());
  const int top = bottom + 1;
  mesh.vertices.emplace_back(0, 0, profile.back().y());
  for (int s = 0; s < segments; ++s) {
    mesh.faces.push_back({bottom, at(0, s + 1), at(0, s)});
    mesh.faces.push_back({top, at(rings - 1, s), at(rings - 1, s + 1)});
  }
  return mesh;
}

TriangleMesh make_extruded(const std::vector<Eigen::Vector2d>& outline, double z0, double z1) {
  GLAB_ASSERT(outline.size() >= 3 && z1 > z0);
  GLAB_ASSERT(detail::twice_signed_area(outline) > 0);
  const auto caps = detail::triangulate_polygon(outline);
  GLAB_ASSERT(caps.has_value());
  TriangleMesh mesh;
  const int n = static_cast<int>(outline.size());
  for (const auto& p : outline) mesh.vertices.emplace_back(p.x(), p.y(), z0);
  for (const auto& p : outline) mesh.vertices.emplace_back(p.x(), p.y(), z1);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    mesh.faces.push_back({i, j, n + j});
    mesh.faces.push_back({i, n + j, n + i});
  }
  for (const auto& t : *caps) {
    mesh.faces.push_back({t[0], t[2], t[1]});              // bottom faces down
    mesh.faces.push_back({n + t[0], n + t[1], n + t[2]});  // top faces up
  }
  return mesh;
}

}  // namespace glab
