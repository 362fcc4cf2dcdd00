// Convex hull of a point set (Qhull), as planar facets with outward normals.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace glab {

struct HullFacet {
  Eigen::Vector3d normal;     // outward unit normal
  double offset = 0;          // normal . p + offset = 0 on the facet's plane; < 0 inside
  std::vector<int> vertices;  // indices into the input points, counter-clockwise about `normal`
};

struct ConvexHull {
  std::vector<HullFacet> facets;
  double volume = 0;
};

// Coplanar facets are merged. Throws InputError when the points span no volume (fewer than 4, or all coplanar).
ConvexHull convex_hull(const std::vector<Eigen::Vector3d>& points);

}  // namespace glab
