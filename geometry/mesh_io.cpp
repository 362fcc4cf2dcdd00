#include "geometry/mesh_io.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/errors.hpp"
#include "geometry/input_files.hpp"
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

// A PLY element as its header declares it: its count and its properties, each a scalar or a list (count type, then
// value type).
struct PlyProperty {
  bool list = false;
  std::string count_type, type, name;
  // A face's list of corners: every value must name one of the file's vertices.
  bool indices() const { return list && (name == "vertex_indices" || name == "vertex_index"); }
};
struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

std::size_t ply_type_bytes(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "double" || t == "float64") return 8;
  return 4;
}

// The first control or non-ASCII byte of a PLY text line (its header, or an ASCII body), or npos: assimp reads such
// text up to a NUL and tokenizes it otherwise than a whitespace split (a face line holding "\x01\x00" made assimp 5.2
// ask for 17.8 GB, whatever the list's property was named: the mesh fuzzer's finds).
std::size_t first_non_text(const std::string& line) {
  for (std::size_t i = 0; i < line.size(); ++i) {
    const auto c = static_cast<unsigned char>(line[i]);
    if ((c < 0x20 && c != '\t' && c != '\r') || c > 0x7e) return i;
  }
  return std::string::npos;
}

std::string byte_name(const std::string& line, std::size_t i) {
  char hex[8];
  std::snprintf(hex, sizeof hex, "0x%02x", static_cast<unsigned char>(line[i]));
  return "byte " + std::string(hex) + " at column " + std::to_string(i + 1);
}

// A PLY body checked against its header before assimp reads it, so that no count or index makes it allocate more
// than the file holds (the mesh fuzzer's finds: a list count of 3e18 in an ASCII face made assimp 5.2 ask for 3.3 GB,
// and a face corner of 4.9e9 for 17.8 GB). ASCII: one element a line, each a number per scalar and, per list, a count
// c (a whole number) and c numbers. Binary: every element's bytes, its lists' counts included, within the file.
// Either way a face's corners (vertex_indices) are whole numbers below the vertex count.
void check_ply_body(const std::filesystem::path& path, const std::string& bytes, std::istream& in, std::size_t at,
                    const std::string& format, const std::vector<PlyElement>& elements, int header_lines) {
  const auto fail = [&](const std::string& where, const std::string& why) {
    throw InputError(path.string() + ":" + where + ": PLY body: " + why +
                     "; rule: the elements the header declares, each property's values in the file, a face's "
                     "corners below the vertex count");
  };
  std::uint64_t vertices = 0;
  for (const PlyElement& e : elements)
    if (e.name == "vertex" || e.name == "vertices") {
      vertices = e.count;
      break;
    }
  const auto bad_corner = [&](const PlyElement& e, std::uint64_t k, const std::string& value) {
    return e.name + " " + std::to_string(k) + ": the corner '" + value.substr(0, 20) + "' is not a vertex index below " +
           std::to_string(vertices);
  };
  if (format == "ascii") {  // from `in`, which stands at the body
    int n = header_lines;
    std::string line;
    for (const PlyElement& e : elements)
      for (std::uint64_t k = 0; k < e.count; ++k) {
        ++n;
        if (!std::getline(in, line))
          fail(std::to_string(n), "the file ends at " + e.name + " " + std::to_string(k) + " of " +
                                      std::to_string(e.count));
        if (const std::size_t bad = first_non_text(line); bad != std::string::npos)
          fail(std::to_string(n), e.name + " " + std::to_string(k) + ": " + byte_name(line, bad) + " is not text");
        std::istringstream words(line);
        std::vector<std::string> w{std::istream_iterator<std::string>(words), {}};
        std::size_t used = 0;
        for (const PlyProperty& p : e.properties) {
          if (!p.list) {
            ++used;
            continue;
          }
          if (used >= w.size() || w[used].find_first_not_of("0123456789") != std::string::npos || w[used].size() > 9)
            fail(std::to_string(n), e.name + " " + std::to_string(k) + ": the list count '" +
                                        (used < w.size() ? w[used].substr(0, 20) : std::string()) +
                                        "' is not a whole number below 10^9");
          const std::size_t c = std::stoul(w[used]);
          if (p.indices())
            for (std::size_t i = used + 1; i < w.size() && i <= used + c; ++i)
              if (w[i].find_first_not_of("0123456789") != std::string::npos || w[i].size() > 19 ||
                  std::stoull(w[i]) >= vertices)
                fail(std::to_string(n), bad_corner(e, k, w[i]));
          used += 1 + c;
        }
        if (used > w.size())
          fail(std::to_string(n), e.name + " " + std::to_string(k) + " has " + std::to_string(w.size()) +
                                      " values where its properties take " + std::to_string(used));
      }
    return;
  }
  const bool little = format == "binary_little_endian";
  const auto read_count = [&](std::size_t where, const std::string& type) {
    const std::size_t size = ply_type_bytes(type);
    std::uint64_t v = 0;
    for (std::size_t b = 0; b < size; ++b)
      v |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[where + (little ? b : size - 1 - b)]))
           << (8 * b);
    const bool is_signed = type == "char" || type == "short" || type == "int" || type.rfind("int", 0) == 0;
    if (is_signed && size < 8 && (v >> (8 * size - 1)) & 1) return std::numeric_limits<std::uint64_t>::max();
    return v;
  };
  std::size_t offset = at;
  for (const PlyElement& e : elements)
    for (std::uint64_t k = 0; k < e.count; ++k)
      for (const PlyProperty& p : e.properties) {
        const std::size_t head = ply_type_bytes(p.list ? p.count_type : p.type);
        if (bytes.size() - offset < head)
          fail("byte " + std::to_string(offset), "the file ends at " + e.name + " " + std::to_string(k) + " of " +
                                                     std::to_string(e.count));
        if (!p.list) {
          offset += head;
          continue;
        }
        const std::uint64_t c = read_count(offset, p.count_type);
        offset += head;
        const std::uint64_t need = ply_type_bytes(p.type);
        if (c > (bytes.size() - offset) / need)
          fail("byte " + std::to_string(offset - head),
               e.name + " " + std::to_string(k) + ": a list of " +
                   (c == std::numeric_limits<std::uint64_t>::max() ? std::string("a negative count")
                                                                     : std::to_string(c) + " values") +
                   " where " + std::to_string(bytes.size() - offset) + " bytes remain");
        if (p.indices())
          for (std::uint64_t i = 0; i < c; ++i)
            if (const std::uint64_t v = read_count(offset + i * need, p.type); v >= vertices)
              fail("byte " + std::to_string(offset + i * need),
                   bad_corner(e, k, v == std::numeric_limits<std::uint64_t>::max() ? "negative" : std::to_string(v)));
        offset += static_cast<std::size_t>(c * need);
      }
}

// A PLY file's header, checked against the format before assimp reads it: assimp 5.2 loops for ever on some malformed
// headers (a property type "i"; a header that opens "Ply", which assimp takes for PLY, with a bad format line: both
// found by the mesh fuzzer). A file is PLY to assimp when it is named .ply or its first line opens "ply" in any case;
// then the lines must be: ply, format, comment / obj_info, element NAME COUNT, property TYPE NAME, property list TYPE
// TYPE NAME, end_header. The body is then held to the header (check_ply_body).
void check_ply_header(const std::filesystem::path& path, const std::string& bytes) {
  // The first line decides, before any copy of the bytes (a mesh that is not PLY is never copied).
  const bool named_ply = lower(path.extension().string()) == ".ply";
  if (!named_ply && lower(bytes.substr(0, 3)) != "ply") return;  // not PLY: assimp decides by content
  std::istringstream in(bytes);
  std::string line;
  const bool read = static_cast<bool>(std::getline(in, line));
  if (!line.empty() && line.back() == '\r') line.pop_back();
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
  std::vector<PlyElement> elements;
  std::string format;
  for (int n = 2; n <= 10000; ++n) {
    if (!std::getline(in, line)) fail(n, "no end_header");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (const std::size_t bad = first_non_text(line); bad != std::string::npos) fail(n, byte_name(line, bad) + " is not text");
    std::istringstream words(line);
    std::vector<std::string> w{std::istream_iterator<std::string>(words), {}};
    if (w.empty()) fail(n, "an empty line");
    if (w[0] == "end_header") {
      if (elements.empty()) fail(n, "no element");
      if (format.empty()) fail(n, "no format line");
      for (const PlyElement& e : elements)
        if (e.count > 0 && e.properties.empty()) fail(n, "element " + e.name + " has no property");
      const std::streamoff body_at = in.tellg();
      check_ply_body(path, bytes, in, body_at < 0 ? bytes.size() : static_cast<std::size_t>(body_at), format,
                     elements, n);
      return;
    }
    if (w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "format") {
      if (w.size() != 3 || w[2] != "1.0" ||
          (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian"))
        fail(n, "format '" + line + "'");
      format = w[1];
    } else if (w[0] == "element") {
      if (w.size() != 3 || w[2].find_first_not_of("0123456789") != std::string::npos || w[2].size() > 10)
        fail(n, "element '" + line + "'");
      elements.push_back({w[1], std::stoull(w[2]), {}});
    } else if (w[0] == "property") {
      const bool list = w.size() == 5 && w[1] == "list" && kTypes.count(w[2]) && kTypes.count(w[3]);
      if (elements.empty() || !(list || (w.size() == 3 && kTypes.count(w[1])))) fail(n, "property '" + line + "'");
      elements.back().properties.push_back(list ? PlyProperty{true, w[2], w[3], w[4]} : PlyProperty{false, "", w[1], w[2]});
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

  const std::shared_ptr<const std::string> bytes = read_input_file(path, "mesh", kMaxMeshBytes);
  check_ply_header(path, *bytes);
  Assimp::Importer importer;
  // Node transforms are applied so multi-part scenes come out in one frame. Polygons are triangulated below, not by
  // assimp's Triangulate step: Debian's assimp 5.2 aborts on an internal assertion there for some malformed faces
  // (the mesh fuzzer's find), where a user's file must get an error.
  // From the bytes read once (geometry/input_files.hpp); the extension is assimp's hint, as a file name's would be.
  const std::string hint = lower(path.extension().string()).substr(path.has_extension() ? 1 : 0);
  const aiScene* scene = importer.ReadFileFromMemory(bytes->data(), bytes->size(), aiProcess_PreTransformVertices,
                                                     hint.c_str());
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
