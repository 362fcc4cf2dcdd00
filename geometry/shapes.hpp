// Closed, outward-oriented primitive meshes, built exactly (no boolean operations).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry/mesh.hpp"

namespace glab {

// Axis-aligned box centred on the origin.
TriangleMesh make_box(const Eigen::Vector3d& size);

// Solid of revolution about z. `profile` holds (radius, z) points from the bottom to the top, radii > 0; the bottom
// and top are closed by discs. Each ring is a regular polygon of `segments` sides with the profile radius as its
// circumradius.
TriangleMesh make_revolved(const std::vector<Eigen::Vector2d>& profile, int segments);

// Prism: the simple polygon `outline` (counter-clockwise in the x-y plane) extruded from z0 to z1 > z0.
TriangleMesh make_extruded(const std::vector<Eigen::Vector2d>& outline, double z0, double z1);

}  // namespace glab
