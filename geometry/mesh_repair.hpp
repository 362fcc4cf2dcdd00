// Validation and repair of imported meshes. Real CAD exports are often not watertight; simulation and mass
// properties need a closed, outward-oriented surface. The treatment, in order:
//  1. weld vertices closer than `weld_tolerance` x the bounding-box diagonal;
//  2. drop degenerate faces (repeated or collinear corners) and duplicate faces;
//  3. orient faces consistently across shared edges (a flipped face's edges would look open to steps 4 and 5);
//  4. split faces at T-junctions (a vertex lying on another face's open edge), which closes cracks without new area;
//  5. fill each remaining hole (a loop of open edges) with a cap: ear clipping in the loop's best-fit plane, or a fan
//     around the loop's centroid when the projected loop is not simple;
//  6. orient again, then turn each connected shell outward (a shell nested inside an odd number of others is a cavity
//     and is turned inward), so an inside-out file is never simulated inside out. Nesting is decided per vertex, each
//     by three rays' parities; shells that cross each other (some vertices inside, some outside) are each turned
//     outward and reported, and such a part is not simulated.
// What is found and done is reported; a mesh that is still not watertight keeps a warning and `closed == false`.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "geometry/mesh.hpp"

namespace glab {

struct RepairOptions {
  double weld_tolerance = 1e-6;  // relative to the bounding-box diagonal
  bool fill_holes = true;
};

struct RepairReport {
  std::size_t input_vertices = 0;
  std::size_t input_triangles = 0;
  std::size_t open_edges_found = 0;         // after welding, before any repair
  std::size_t nonmanifold_edges_found = 0;  // after welding, before any repair
  std::size_t vertices_merged = 0;
  std::size_t degenerate_faces_dropped = 0;
  std::size_t duplicate_faces_dropped = 0;
  std::size_t tjunctions_split = 0;
  std::size_t holes_filled = 0;
  std::size_t hole_triangles_added = 0;
  double largest_hole_perimeter = 0;  // m
  std::size_t faces_reoriented = 0;   // flipped to agree with their neighbours
  std::size_t shells = 0;
  std::size_t shells_turned_outward = 0;  // whole shells that were inside out
  std::size_t overlapping_shell_pairs = 0;  // shells partly inside each other: no one solid (see orient, step 5)
  EdgeCounts final_edges;
  bool closed = false;    // watertight after repair: volume and inertia exact (see EdgeCounts::watertight)
  bool manifold = false;  // and a 2-manifold (every edge shared by exactly two faces)

  std::vector<std::string> actions;   // one line per repair done
  std::vector<std::string> warnings;  // one line per problem a user should know of
};

TriangleMesh repair_mesh(TriangleMesh mesh, const RepairOptions& options, RepairReport& report);

}  // namespace glab
