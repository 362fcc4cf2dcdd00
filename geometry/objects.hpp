// Target objects: built-in shapes (so the project runs with no external files) or any mesh file.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "geometry/mesh.hpp"
#include "geometry/mesh_io.hpp"

namespace glab {

// rotorcap  the paper's rotor cap: 45 x 45 x 115 mm solid of revolution standing on z = 0 (profile from the original
//           mesh: flange R 22.5, cones and cylinders down to R 15), 64 segments.
// cylinder  the reference scene's cylinder: r 20 mm, h 60 mm, 48 segments, base on z = 0.
// box       40 x 30 x 60 mm, base on z = 0.
// housing   a pump-housing-like part (not the paper's mesh): a round body of R 40 mm with a tangential outlet port
//           24 mm wide and two mounting lugs 12 mm wide, extruded 40 mm, base on z = 0. About 106 x 104 x 40 mm.
std::vector<std::string> builtin_object_names();
std::optional<TriangleMesh> builtin_object(const std::string& name);

struct ResolvedObject {
  std::string name;  // the built-in name or the file path
  bool builtin = false;
  TriangleMesh mesh;
  RepairReport report;
};

// A built-in name, or else a mesh file path. Throws InputError for an unknown name or a bad file.
ResolvedObject resolve_object(const std::string& name_or_path, const LoadOptions& options = {});

// The parts simulated. Least: an enclosed volume of 0.001 mm^3 (a 0.1 mm cube), well above round-off of the signed
// volume and below any part a parallel-jaw gripper handles. Largest: 0.5 m along each side of the bounding box, where
// the signed-distance field of contact has grown to a 2.1 mm spacing (from 0.5 mm up to about 118 mm) at its memory
// bound (signed_distance.hpp), and a part is beyond any gripper of this kind.
constexpr double kMinPartVolume = 1e-12;  // m^3
constexpr double kMaxPartSize = 0.5;      // m, each side of the bounding box

// Throws InputError, naming the object, unless it is a closed surface enclosing more than kMinPartVolume, faces
// facing out, within kMaxPartSize on every axis. `role` says what it is in the message ("object", "neighbour").
void require_simulatable(const ResolvedObject& obj, const std::string& role = "object");

}  // namespace glab
