#include "geometry/mesh_io.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "geometry/errors.hpp"

namespace glab {

double unit_scale_from_name(const std::string& unit, const std::string& field) {
  if (unit == "m") return 1.0;
  if (unit == "cm") return 1e-2;
  if (unit == "mm") return 1e-3;
  if (unit == "um") return 1e-6;
  if (unit == "in") return 0.0254;
  throw InputError(field + " '" + unit + "' is not a known unit; rule: one of m, cm, mm, um, in");
}

LoadedMesh load_mesh_file(const std::filesystem::path& path, const LoadOptions& options) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(name + ": no such file");
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(name + ": not a regular file");
  if (std::filesystem::file_size(path, ec) == 0) throw InputError(name + ": the file is empty; rule: a mesh file");
  if (!(options.unit_scale > 0) || !std::isfinite(options.unit_scale))
    throw InputError(name + ": unit scale " + std::to_string(options.unit_scale) + " must be a positive number");

  Assimp::Importer importer;
  // Points and lines are dropped; node transforms are applied so multi-part scenes come out in one frame.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene =
      importer.ReadFile(name, aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_PreTransformVertices);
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
      mesh.vertices.push_back(q * options.unit_scale);
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) continue;
      mesh.faces.push_back({offset + static_cast<int>(face.mIndices[0]), offset + static_cast<int>(face.mIndices[1]),
                            offset + static_cast<int>(face.mIndices[2])});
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
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path.string() + ": cannot open for writing");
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
  if (!out) throw InputError(path.string() + ": write failed");
}

}  // namespace glab
