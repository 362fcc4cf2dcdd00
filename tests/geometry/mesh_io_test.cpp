#include "geometry/mesh_io.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "../test_support.hpp"
#include "geometry/errors.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/shapes.hpp"

namespace glab {
namespace {

void write_text(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

std::string ascii_stl(const TriangleMesh& m, double scale) {
  std::ostringstream s;
  s.precision(17);
  s << "solid t\n";
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    s << " facet normal 0 0 0\n  outer loop\n";
    for (int v : m.faces[f]) s << "   vertex " << m.vertices[v].transpose() * scale << "\n";
    s << "  endloop\n endfacet\n";
  }
  s << "endsolid t\n";
  return s.str();
}

using test::error_of;

TEST(MeshIo, BinaryStlRoundTripKeepsTheVolume) {
  const auto dir = test::temp_dir();
  const TriangleMesh box = make_revolved({{0.02, 0}, {0.015, 0.03}, {0.015, 0.05}}, 32);
  save_stl(box, dir / "part.stl");
  const LoadedMesh back = load_mesh_file(dir / "part.stl");
  EXPECT_TRUE(back.report.closed);
  EXPECT_NEAR(signed_volume(back.mesh) / signed_volume(box), 1.0, 1e-6);  // STL stores floats
}

TEST(MeshIo, AsciiStlInMillimetres) {
  const auto dir = test::temp_dir();
  write_text(dir / "box_mm.stl", ascii_stl(make_box({0.04, 0.03, 0.02}), 1000.0));
  LoadOptions mm;
  mm.unit_scale = unit_scale_from_name("mm");
  const LoadedMesh m = load_mesh_file(dir / "box_mm.stl", mm);
  EXPECT_NEAR(signed_volume(m.mesh), 0.04 * 0.03 * 0.02, 1e-15);
  // Read as metres the same file is 1000 times too large, and the loader says so.
  const LoadedMesh metres = load_mesh_file(dir / "box_mm.stl");
  EXPECT_NEAR(metres.mesh.bounding_box().sizes().x(), 40.0, 1e-9);
  ASSERT_FALSE(metres.report.warnings.empty());
  EXPECT_NE(metres.report.warnings.back().find("unit mm"), std::string::npos);
}

TEST(MeshIo, ObjAndPlyLoadToTheSameSolid) {
  const auto dir = test::temp_dir();
  const TriangleMesh box = make_box({1, 2, 3});
  std::ostringstream obj, ply;
  for (const auto& v : box.vertices) obj << "v " << v.transpose() << "\n";
  for (const auto& f : box.faces) obj << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
  ply << "ply\nformat ascii 1.0\nelement vertex " << box.vertices.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << box.faces.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : box.vertices) ply << v.transpose() << "\n";
  for (const auto& f : box.faces) ply << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
  write_text(dir / "box.obj", obj.str());
  write_text(dir / "box.ply", ply.str());
  for (const char* name : {"box.obj", "box.ply"}) {
    const LoadedMesh m = load_mesh_file(dir / name);
    EXPECT_TRUE(m.report.closed) << name;
    EXPECT_NEAR(signed_volume(m.mesh), 6.0, 1e-9) << name;
  }
}

TEST(MeshIo, InvertedFileIsNeverLoadedInsideOut) {
  const auto dir = test::temp_dir();
  TriangleMesh box = make_box({0.1, 0.1, 0.1});
  box.flip_orientation();
  write_text(dir / "inverted.stl", ascii_stl(box, 1.0));
  const LoadedMesh m = load_mesh_file(dir / "inverted.stl");
  EXPECT_EQ(m.report.shells_turned_outward, 1u);
  EXPECT_NEAR(signed_volume(m.mesh), 1e-3, 1e-9);  // assimp reads STL as floats
}

TEST(MeshIo, ZeroAreaFacesAreDroppedAndReported) {
  const auto dir = test::temp_dir();
  std::string text = ascii_stl(make_box({1, 1, 1}), 1.0);
  text.insert(text.rfind("endsolid"),
              " facet normal 0 0 0\n  outer loop\n   vertex 0 0 0\n   vertex 0.5 0 0\n   vertex 1 0 0\n  endloop\n "
              "endfacet\n");
  write_text(dir / "sliver.stl", text);
  const LoadedMesh m = load_mesh_file(dir / "sliver.stl");
  EXPECT_EQ(m.report.degenerate_faces_dropped, 1u);
  EXPECT_NEAR(signed_volume(m.mesh), 1.0, 1e-12);
}

// A PLY header outside the format is refused before assimp reads it: assimp 5.2 looped for ever on this one, the mesh
// fuzzer's find (a property type "i"), and the same check refuses the other ways a header can break.
TEST(MeshIo, AMalformedPlyHeaderIsRefusedWithItsLine) {
  const auto dir = test::temp_dir();
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                           "property float z\nelement face 1\n";
  const std::string body = "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  const std::pair<std::string, std::string> cases[] = {
      {head + "property list uchar i -1.5\n" + body, ":8: PLY header: property 'property list uchar i -1.5'"},
      {head + "property list uchar int vertex_indices\n", ":9: PLY header: no end_header"},
      {"ply\nformat ascii 2\n" + body, ":2: PLY header: format 'format ascii 2'"},
      {"ply\nformat ascii 1.0\nelement vertex -3\n" + body, ":3: PLY header: element 'element vertex -3'"},
      {"ply\nformat ascii 1.0\nvertices 3\n" + body, ":3: PLY header: 'vertices 3'"},
  };
  for (const auto& [text, expected] : cases) {
    write_text(dir / "bad.ply", text);
    EXPECT_NE(error_of([&] { load_mesh_file(dir / "bad.ply"); }).find("bad.ply" + expected), std::string::npos)
        << error_of([&] { load_mesh_file(dir / "bad.ply"); });
  }
  // Assimp takes "Ply" in any case for PLY, and a file named .ply for PLY whatever it opens with: it looped for ever on
  // the mesh fuzzer's "Ply" header with a broken format line (its regression file). Each is held to the format too.
  const std::string hang = "Ply\nformat ascii 1el01.\n. 3 7\n3 2 7 6\n";
  const std::pair<std::string, std::string> named[] = {
      {"hang.ply", hang}, {"hang.stl", hang}, {"hang.obj", "PLY\r\n" + body}, {"notply.ply", "solid s\nendsolid s\n"}};
  for (const auto& [file, text] : named) {
    write_text(dir / file, text);
    const std::filesystem::path path = dir / file;  // clang 14 cannot capture a structured binding
    const std::string e = error_of([&] { load_mesh_file(path); });
    EXPECT_NE(e.find(file + ":1: PLY header: the first line is '"), std::string::npos) << e;
  }
}

// The error of loading `text` as DIR/bad.ply.
std::string ply_error(const std::filesystem::path& dir, const std::string& text) {
  write_text(dir / "bad.ply", text);
  return error_of([&] { load_mesh_file(dir / "bad.ply"); });
}

// The body is held to the header before assimp reads it: a list count of 3e18 in an ASCII face made assimp ask for
// 3.3 GB (the mesh fuzzer's find, its regression file), and a binary list may not claim more bytes than remain.
TEST(MeshIo, APlyBodyThatDoesNotHoldWhatItsHeaderSaysIsRefusedWithWhere) {
  const auto dir = test::temp_dir();
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                           "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n";
  write_text(dir / "good.ply", head + vertices + "3 0 1 2\n");
  EXPECT_NO_THROW(load_mesh_file(dir / "good.ply"));
  const std::pair<std::string, std::string> cases[] = {
      {head + vertices + "3000000000000000000 0 1 2\n", ":13: PLY body: face 0: the list count '3000000000000000000'"},
      {head + vertices + "4 0 1 2\n", ":13: PLY body: face 0 has 4 values where its properties take 5"},
      {head + "0 0 0\n1 0 0\n", ":12: PLY body: the file ends at vertex 2 of 3"},
      {"ply\nformat ascii 1.0\nelement vertex 3\nend_header\n", ":4: PLY header: element vertex has no property"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string e = ply_error(dir, text);
    EXPECT_NE(e.find("bad.ply" + expected), std::string::npos) << e;
  }
  // Binary: one face whose int count says 2^30 indices, in a file of a few bytes.
  std::string binary = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                       "property float y\nproperty float z\nelement face 1\nproperty list int int vertex_indices\n"
                       "end_header\n";
  const std::size_t body = binary.size();
  binary += std::string(36, '\0');
  binary += std::string("\0\0\0\x40", 4) + std::string(12, '\0');
  const std::string e = ply_error(dir, binary);
  EXPECT_NE(e.find("bad.ply:byte " + std::to_string(body + 36) + ": PLY body: face 0: a list of 1073741824 values "
                   "where 12 bytes remain"),
            std::string::npos)
      << e;
}

// A face's corners name the file's vertices: a corner of 4,888,888,888 in an ASCII face made assimp ask for 17.8 GB
// (the mesh fuzzer's find at 374,491 executions: regressions/mesh/ply-ascii-face-corner-of-4.9e9).
TEST(MeshIo, APlyFaceCornerThatNamesNoVertexIsRefusedWithWhere) {
  const auto dir = test::temp_dir();
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                           "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                           "0 0 0\n1 0 0\n0 1 0\n";
  for (const char* corner : {"4888888888", "3", "-1", "1.5", "99999999999999999999999"}) {
    const std::string e = ply_error(dir, head + "3 0 1 " + corner + "\n");
    EXPECT_NE(e.find("bad.ply:13: PLY body: face 0: the corner '" + std::string(corner).substr(0, 20) +
                     "' is not a vertex index below 3"),
              std::string::npos)
        << e;
  }
  // Binary, little-endian ints: corners 0, 1, 3, then 0, 1, -1.
  const std::string binary_head = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                                  "property float y\nproperty float z\nelement face 1\n"
                                  "property list uchar int vertex_indices\nend_header\n";
  const std::size_t first_corner = binary_head.size() + 36 + 1;
  for (const auto& [last, shown] : {std::pair<std::string, std::string>{std::string("\x03\0\0\0", 4), "3"},
                                    {std::string("\xff\xff\xff\xff", 4), "negative"}}) {
    const std::string body = std::string(36, '\0') + "\x03" + std::string("\0\0\0\0\x01\0\0\0", 8) + last;
    const std::string e = ply_error(dir, binary_head + body);
    EXPECT_NE(e.find("bad.ply:byte " + std::to_string(first_corner + 8) + ": PLY body: face 0: the corner '" + shown +
                     "' is not a vertex index below 3"),
              std::string::npos)
        << e;
  }
}

// A PLY header, and an ASCII body, are text: assimp reads up to a NUL and splits words otherwise than at whitespace
// (a face line holding "\x01\x00" made it ask for 17.8 GB, under a property name of bytes above 127 as well:
// regressions/mesh/ply-*-of-4.9e9 and ply-property-name-with-bytes-above-127).
TEST(MeshIo, APlyTextLineWithAControlOrNonAsciiByteIsRefusedWithWhere) {
  const auto dir = test::temp_dir();
  const std::string vertex_head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                  "property float z\nelement face 1\n";
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n";
  const std::pair<std::string, std::string> cases[] = {
      {vertex_head + "property list uchar int vertex\xa1\x9dndices\nend_header\n" + vertices + "3 0 1 2\n",
       ":8: PLY header: byte 0xa1 at column 31 is not text"},
      {vertex_head + "property list uchar int vertex_indices\nend_header\n" + vertices + std::string("3 0 1 2\x01\x00 7\n", 13),
       ":13: PLY body: face 0: byte 0x01 at column 8 is not text"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string e = ply_error(dir, text);
    EXPECT_NE(e.find("bad.ply" + expected), std::string::npos) << e;
  }
}

TEST(MeshIo, BadFilesGiveOneLineErrorsNamingTheFile) {
  const auto dir = test::temp_dir();
  write_text(dir / "empty.stl", "");
  std::ofstream(dir / "noise.stl", std::ios::binary) << std::string("\x01\x02garbage\xff\xfe", 12) << "not a mesh";
  std::string nan_stl = ascii_stl(make_box({1, 1, 1}), 1.0);
  nan_stl.replace(nan_stl.find("vertex ") + 7, 1, "nan");
  write_text(dir / "nan.stl", nan_stl);
  write_text(dir / "flat.stl",
             "solid f\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 2 0 0\n  "
             "endloop\n endfacet\nendsolid f\n");
  const std::pair<std::string, std::string> cases[] = {
      {"missing.stl", "no such file"},
      {"empty.stl", "empty"},
      {"noise.stl", "cannot read"},
      {"nan.stl", "non-finite"},
      {"flat.stl", "degenerate"},
  };
  for (const auto& [file, expected] : cases) {
    const std::filesystem::path path = dir / file;  // clang 14 cannot capture a structured binding
    const std::string msg = error_of([&] { load_mesh_file(path); });
    EXPECT_NE(msg.find(file), std::string::npos) << msg;
    EXPECT_NE(msg.find(expected), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(MeshIo, RandomBytesNeverCrash) {
  const auto dir = test::temp_dir();
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    std::string bytes(84 + 50 * (trial % 3) + trial, '\0');  // some sizes look like binary STL
    for (char& c : bytes) c = static_cast<char>(rng() & 0xff);
    const auto path = dir / ("noise" + std::to_string(trial) + ".stl");
    std::ofstream(path, std::ios::binary) << bytes;
    try {
      const LoadedMesh m = load_mesh_file(path);
      // Whatever assimp made of it, a result must be an honest one: finite and reported.
      for (const auto& v : m.mesh.vertices) EXPECT_TRUE(v.allFinite());
      if (!m.report.closed) {
        EXPECT_FALSE(m.report.warnings.empty());
      }
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos);
    }
  }
}

TEST(MeshIo, UnknownUnitIsRejected) {
  EXPECT_NE(error_of([] { unit_scale_from_name("furlong", "--unit"); }).find("--unit 'furlong'"), std::string::npos);
}

TEST(MeshIo, PaperPumpIsRepairedWatertight) {
  const auto path = test::shared_object("pump.stl");
  GLAB_REQUIRE_SHARED(path);
  const LoadedMesh m = load_mesh_file(path);
  EXPECT_EQ(m.report.input_triangles, 3259u);
  EXPECT_EQ(m.report.open_edges_found, 402u);  // 405 edges not shared by exactly two faces: 402 open, 3 by three
  EXPECT_EQ(m.report.nonmanifold_edges_found, 3u);
  ASSERT_FALSE(m.report.warnings.empty());
  EXPECT_NE(m.report.warnings[0].find("not watertight"), std::string::npos);
  EXPECT_TRUE(m.report.closed);
  EXPECT_EQ(m.report.final_edges.boundary_edges, 0u);
  // Bounding box of the original: 133.5 x 95.2 x 54.7 mm; the caps stay inside it.
  const Eigen::Vector3d size = m.mesh.bounding_box().sizes() * 1e3;
  EXPECT_NEAR(size.x(), 133.5, 0.1);
  EXPECT_NEAR(size.y(), 95.2, 0.1);
  EXPECT_NEAR(size.z(), 54.7, 0.1);
  // An independent expectation: pump_simple.stl is a separate, coarser mesh of the same part. The repaired volumes
  // agree within 2 % (measured: 146.06 vs 147.77 cm^3).
  const auto simple_path = test::shared_object("pump_simple.stl");
  const LoadedMesh simple = load_mesh_file(simple_path);
  EXPECT_NEAR(signed_volume(m.mesh) / signed_volume(simple.mesh), 1.0, 0.02);
}

TEST(MeshIo, PaperPumpSimpleIsClosedByHoleFilling) {
  const auto path = test::shared_object("pump_simple.stl");
  GLAB_REQUIRE_SHARED(path);
  const LoadedMesh m = load_mesh_file(path);
  EXPECT_EQ(m.report.open_edges_found, 34u);
  EXPECT_TRUE(m.report.closed);
  EXPECT_TRUE(m.report.manifold);
  const double v = signed_volume(m.mesh) * 1e6;
  EXPECT_GT(v, 100.0);
  EXPECT_LT(v, 0.1335 * 0.0952 * 0.0551 * 1e6);
}

}  // namespace
}  // namespace glab

namespace glab {
namespace {

// A coordinate past 1e9 m is refused: no part is that large, and the ray caster (Embree, in floats) cannot trace
// from there (a fuzzed STL with 4.9e32 m coordinates aborted inside it).
TEST(MeshIo, ACoordinateFarBeyondAnyPartIsRefused) {
  const auto dir = test::temp_dir();
  std::ofstream(dir / "far.stl") << "solid far\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                                    "vertex 0 4.9e32 0\nendloop\nendfacet\nendsolid far\n";
  const std::string err = test::error_of([&] { load_mesh_file(dir / "far.stl"); });
  EXPECT_NE(err.find("far.stl: vertex 2 lies at (0, 4.9e+32, 0) m; rule: every coordinate within 1e9 m"),
            std::string::npos)
      << err;
}

}  // namespace
}  // namespace glab
