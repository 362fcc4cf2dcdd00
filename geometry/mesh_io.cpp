#include "geometry/mesh_io.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/errors.hpp"
#include "geometry/output_file.hpp"

namespace glab {

double unit_scale_from_name(const std::string& unit, const std::string& field) {
  if (unit == "m") return 1.0;
  if (unit == "cm") return 1e-2;
  if (unit == "mm") return 1e-3;
  if (unit == "um") return 1e-6;
  if (unit == "in") return 0.0254;
  throw InputError(field + " '" + unit + "' is not a known unit; rule: one of m, cm, mm, um, in");
}

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// A PLY file's header, checked against the format before assimp reads it: assimp 5.2 loops for ever on some malformed
// headers (a property type "i"; a header that opens "Ply", which assimp takes for PLY, with a bad format line: both
// found by the mesh fuzzer). A file is PLY to assimp when it is named .ply or its first line opens "ply" in any case;
// then the lines must be: ply, format, comment / obj_info, element NAME COUNT, property TYPE NAME, property list TYPE
// TYPE NAME, end_header.
void check_ply_header(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  const bool named_ply = lower(path.extension().string()) == ".ply";
  const bool read = static_cast<bool>(std::getline(in, line));
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (!named_ply && lower(line.substr(0, 3)) != "ply") return;  // not PLY: assimp decides by content
  if (!read || line != "ply")
    throw InputError(path.string() + ":1: PLY header: the first line is '" + line.substr(0, 40) +
                     "'; rule: a PLY file opens with the line ply");
  static const std::set<std::string> kTypes = {"char",  "uchar",  "short",   "ushort",  "int",     "uint",
                                               "float", "double", "int8",    "uint8",   "int16",   "uint16",
                                               "int32", "uint32", "float32", "float64"};
  auto fail = [&](int n, const std::string& why) {
    throw InputError(path.string() + ":" + std::to_string(n) + ": PLY header: " + why +
                     "; rule: ply, format, element NAME COUNT, property TYPE NAME or property list TYPE TYPE NAME, "
                     "end_header");
  };
  bool elements = false;
  for (int n = 2; n <= 10000; ++n) {
    if (!std::getline(in, line)) fail(n, "no end_header");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::vector<std::string> w{std::istream_iterator<std::string>(words), {}};
    if (w.empty()) fail(n, "an empty line");
    if (w[0] == "end_header") {
      if (!elements) fail(n, "no element");
      return;
    }
    if (w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "format") {
      if (w.size() != 3 || w[2] != "1.0" ||
          (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian"))
        fail(n, "format '" + line + "'");
    } else if (w[0] == "element") {
      if (w.size() != 3 || w[2].find_first_not_of("0123456789") != std::string::npos || w[2].size() > 10)
        fail(n, "element '" + line + "'");
      elements = true;
    } else if (w[0] == "property") {
      const bool list = w.size() == 5 && w[1] == "list" && kTypes.count(w[2]) && kTypes.count(w[3]);
      if (!elements || !(list || (w.size() == 3 && kTypes.count(w[1])))) fail(n, "property '" + line + "'");
    } else {
      fail(n, "'" + line.substr(0, 40) + "'");
    }
  }
  fail(10001, "more than 10000 header lines");
}

}  // namespace

LoadedMesh load_mesh_file(const std::filesystem::path& path, const LoadOptions& options) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(name + ": no such file");
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(name + ": not a regular file");
  if (std::filesystem::file_size(path, ec) == 0) throw InputError(name + ": the file is empty; rule: a mesh file");
  if (!(options.unit_scale > 0) || !std::isfinite(options.unit_scale))
    throw InputError(name + ": unit scale " + std::to_string(options.unit_scale) + " must be a positive number");

  check_ply_header(path);
  Assimp::Importer importer;
  // Node transforms are applied so multi-part scenes come out in one frame. Polygons are triangulated below, not by
  // assimp's Triangulate step: Debian's assimp 5.2 aborts on an internal assertion there for some malformed faces
  // (the mesh fuzzer's find), where a user's file must get an error.
  const aiScene* scene = importer.ReadFile(name, aiProcess_PreTransformVertices);
  if (!scene) {
    std::string why = importer.GetErrorString();
    for (char& c : why)
      if (c == '\n' || c == '\r') c = ' ';
    throw InputError(name + ": cannot read a mesh from this file (" + why + ")");
  }

  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    const int offset = static_cast<int>(mesh.vertices.size());
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& p = part->mVertices[v];
      const Eigen::Vector3d q(p.x, p.y, p.z);
      if (!q.allFinite()) {
        std::ostringstream msg;
        msg << name << ": vertex " << (offset + static_cast<int>(v)) << " has a non-finite coordinate (" << p.x << ", "
            << p.y << ", " << p.z << "); rule: every coordinate must be a finite number";
        throw InputError(msg.str());
      }
      const Eigen::Vector3d scaled = q * options.unit_scale;
      // Far beyond any part, and within what the ray caster traces (Embree works in floats and refuses rays from
      // beyond 1.8e18).
      constexpr double kMaxCoordinate = 1e9;  // m
      if (!(scaled.cwiseAbs().maxCoeff() <= kMaxCoordinate)) {
        std::ostringstream msg;
        msg << name << ": vertex " << (offset + static_cast<int>(v)) << " lies at (" << scaled.x() << ", "
            << scaled.y() << ", " << scaled.z() << ") m; rule: every coordinate within 1e9 m (check --unit)";
        throw InputError(msg.str());
      }
      mesh.vertices.push_back(scaled);
    }
    // Points and lines are dropped; a polygon becomes a fan about its first corner (CAD exports' polygons are convex).
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      for (unsigned k = 0; k < face.mNumIndices; ++k)
        if (face.mIndices[k] >= part->mNumVertices)
          throw InputError(name + ": face " + std::to_string(f) + " names vertex " + std::to_string(face.mIndices[k]) +
                           " of " + std::to_string(part->mNumVertices) + "; rule: faces name vertices of the file");
      for (unsigned k = 2; k < face.mNumIndices; ++k)
        mesh.faces.push_back({offset + static_cast<int>(face.mIndices[0]),
                              offset + static_cast<int>(face.mIndices[k - 1]),
                              offset + static_cast<int>(face.mIndices[k])});
    }
  }
  if (mesh.faces.empty()) throw InputError(name + ": the file holds no triangles; rule: a surface mesh");

  LoadedMesh loaded;
  if (options.repair) {
    loaded.mesh = repair_mesh(std::move(mesh), options.repair_options, loaded.report);
    if (loaded.mesh.faces.empty())
      throw InputError(name + ": all " + std::to_string(loaded.report.input_triangles) +
                       " triangles are degenerate (zero area); rule: a surface with area");
  } else {
    loaded.report.input_vertices = mesh.vertices.size();
    loaded.report.input_triangles = mesh.faces.size();
    loaded.report.final_edges = count_edges(mesh);
    loaded.report.closed = loaded.report.final_edges.watertight();
    loaded.report.manifold = loaded.report.final_edges.closed_manifold();
    loaded.mesh = std::move(mesh);
  }
  const double extent = loaded.mesh.bounding_box().sizes().maxCoeff();
  if (extent > 5.0)
    loaded.report.warnings.push_back("the part is " + std::to_string(extent) +
                                     " m across; if the file is in millimetres, say so (unit mm)");
  return loaded;
}

void save_stl(const TriangleMesh& mesh, const std::filesystem::path& path, const std::string& header) {
  OutputFile file(path, true);  // all or nothing: a full disk keeps the earlier file
  write_stl(mesh, file.stream(), header);
  file.commit();
}

void write_stl(const TriangleMesh& mesh, std::ostream& out, const std::string& header) {
  char head[80] = {};
  std::memcpy(head, header.data(), std::min<std::size_t>(header.size(), sizeof(head)));
  out.write(head, sizeof(head));
  const auto count = static_cast<std::uint32_t>(mesh.faces.size());
  out.write(reinterpret_cast<const char*>(&count), sizeof(count));
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    float rec[12];
    const Eigen::Vector3d n = mesh.face_normal(f);
    for (int k = 0; k < 3; ++k) rec[k] = static_cast<float>(n[k]);
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) rec[3 + 3 * c + k] = static_cast<float>(mesh.vertices[mesh.faces[f][c]][k]);
    out.write(reinterpret_cast<const char*>(rec), sizeof(rec));
    const std::uint16_t attributes = 0;
    out.write(reinterpret_cast<const char*>(&attributes), sizeof(attributes));
  }
}

}  // namespace glab
