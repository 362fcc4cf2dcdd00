// Boolean difference of closed triangle meshes (CGAL's corefinement with exact constructions). Used to mould a
// finger around an object, the "inverse of the object" baseline of the paper's Fig. 19.
#pragma once

#include "geometry/mesh.hpp"

namespace glab {

// a minus b. Both must be closed, outward and free of self-intersections; throws InputError saying which rule
// failed.
TriangleMesh mesh_difference(const TriangleMesh& a, const TriangleMesh& b);

}  // namespace glab
