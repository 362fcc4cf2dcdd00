#include "fuzz_targets.hpp"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "geometry/errors.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/mesh_io.hpp"
#include "geometry/objects.hpp"
#include "geometry/shapes.hpp"
#include "runner/context_io.hpp"
#include "runner/design_io.hpp"
#include "runner/experiment.hpp"

namespace glab::fuzz {
namespace {

// A folder of this process for the inputs that must be files (the mesh loader reads a path; an experiment resolves
// the files it names against its own folder, where none exist).
const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("gripperlab-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

int mesh(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* const kExtensions[] = {".stl", ".obj", ".ply"};
  const auto path = scratch() / (std::string("input") + kExtensions[data[0] % 3]);
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data + 1),
                                                                static_cast<std::streamsize>(size - 1));
  try {
    ResolvedObject o;
    LoadedMesh loaded = load_mesh_file(path);
    o.name = path.string();
    o.mesh = std::move(loaded.mesh);
    o.report = std::move(loaded.report);
    compute_mass_properties(o.mesh);
    require_simulatable(o);
  } catch (const InputError&) {
  }
  return 0;
}

int design(const std::uint8_t* data, std::size_t size) {
  try {
    parse_design_yaml(text_of(data, size), "design.yaml");
  } catch (const InputError&) {
  }
  return 0;
}

int task(const std::uint8_t* data, std::size_t size) {
  try {
    parse_task_yaml(text_of(data, size), "task.yaml");
  } catch (const InputError&) {
  }
  return 0;
}

int scene(const std::uint8_t* data, std::size_t size) {
  static const SceneObject target = [] {
    SceneObject t;
    t.name = "box";
    t.mesh = std::make_shared<const TriangleMesh>(*builtin_object("box"));
    return t;
  }();
  try {
    parse_scene_yaml(text_of(data, size), (scratch() / "scene.yaml").string(), target);
  } catch (const InputError&) {
  }
  return 0;
}

int experiment(const std::uint8_t* data, std::size_t size) {
  try {
    const Experiment e = parse_experiment(text_of(data, size), scratch() / "experiment.yaml");
    if (expand_cells(e).size() > 1000000) std::abort();  // the loader bounds the matrix
  } catch (const InputError&) {
  }
  return 0;
}

void write(const std::filesystem::path& file, const std::string& bytes) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

const std::vector<NamedTarget>& targets() {
  static const std::vector<NamedTarget> all = {
      {"mesh", mesh}, {"design", design}, {"task", task}, {"scene", scene}, {"experiment", experiment}};
  return all;
}

void write_seed_corpus(const std::filesystem::path& dir) {
  // Meshes: a box as binary STL (saved by the project's writer), as ASCII STL, OBJ and PLY; an open sheet; two
  // crossing cubes. The first byte picks the loader's extension: 0 .stl, 1 .obj, 2 .ply.
  const auto stl = scratch() / "seed.stl";
  save_stl(make_box(Eigen::Vector3d(0.04, 0.03, 0.06)), stl);
  write(dir / "mesh" / "box-binary", std::string(1, '\0') + slurp(stl));
  TriangleMesh two = make_box(Eigen::Vector3d::Constant(0.04));
  Eigen::Affine3d X = Eigen::Affine3d::Identity();
  X.translation() << 0.02, 0.01, 0.005;
  two.append(transformed(make_box(Eigen::Vector3d::Constant(0.04)), X));
  save_stl(two, stl);
  write(dir / "mesh" / "crossing-binary", std::string(1, '\0') + slurp(stl));
  const TriangleMesh box = make_box(Eigen::Vector3d(1, 2, 3));
  std::ostringstream ascii, obj, ply;
  ascii << "solid box\n";
  for (const auto& f : box.faces) {
    ascii << "facet normal 0 0 0\nouter loop\n";
    for (int v : f) ascii << "vertex " << box.vertices[v].x() << " " << box.vertices[v].y() << " " << box.vertices[v].z() << "\n";
    ascii << "endloop\nendfacet\n";
  }
  ascii << "endsolid box\n";
  write(dir / "mesh" / "box-ascii", std::string(1, '\0') + ascii.str());
  for (const auto& v : box.vertices) obj << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& f : box.faces) obj << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
  write(dir / "mesh" / "box-obj", std::string(1, '\1') + obj.str());
  ply << "ply\nformat ascii 1.0\nelement vertex " << box.vertices.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << box.faces.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : box.vertices) ply << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& f : box.faces) ply << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
  write(dir / "mesh" / "box-ply", std::string(1, '\2') + ply.str());
  write(dir / "mesh" / "sheet-ascii", std::string(1, '\0') + "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                                                     "vertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid s\n");
  // YAML: the documented fields of each file.
  write(dir / "design" / "full", "name: d\nlength: 0.1\nwidth: 0.025\ndepth: 0.02\nchamfer_depth: 0.002\n"
                                 "chamfer_angle: 45\ncut_depth: 0.01\ncut_angle: 90\ncut_tilt: 0\n"
                                 "tcp_offset: 0.09\njawdist: 0\nstroke: 0.05\nforce: 50\n");
  write(dir / "task" / "cone", "name: t\napproach: {axis: [0, 0, -1], half_angle: 30}\napproach_tolerance: 30\n"
                               "uncertainty: {distribution: gaussian, position: 0.005, angle: 10}\n"
                               "interference_limit: 5\n");
  write(dir / "task" / "side", "approach: side\n");
  write(dir / "scene" / "full", "name: s\ntable: {size: [0.5, 0.2, 0.02]}\ntarget: {pose: stable, mass: 0.1}\n"
                                "neighbours:\n  - {offset: [0.1, 0, 0], mass: 0.2}\n  - {object: cylinder, pose: "
                                "{position: [0, 0.1, 0], rpy: [0, 0, 0]}}\nobstacles:\n  - {size: [0.1, 0.02, 0.1], "
                                "position: [0, -0.08, 0.05], rpy: [0, 0, 10]}\nfriction: {finger_object: 0.3, "
                                "object_table: 0.3, object_object: 0.4}\ngripper: {base_size: [0.15, 0.1, 0.05], "
                                "base_mass: 1}\n");
  write(dir / "experiment" / "all-kinds",
        "name: e\nseed: 1\ngrasps: 3\nweights: S=1,W=1\nstress_limit: 25e6\nobjects:\n  cyl: {object: cylinder}\n"
        "tasks:\n  side: {task: side, scene: rotor}\ndesigns:\n  flat: {}\n  cut: {set: {cut_depth: 0.01}}\n"
        "studies:\n  - {kind: evaluate}\n  - {kind: slice, designs: [cut], param: cut_depth, from: 0, to: 0.02, "
        "steps: 3}\n  - {kind: slice2d, param: cut_depth, from: 0, to: 0.02, steps: 2, param2: cut_angle, from2: 60, "
        "to2: 120, steps2: 2}\n  - {kind: sweep, designs: [flat], offsets: {x: [-0.01, 0.01, 0.01]}}\n"
        "  - {kind: optimize, designs: [flat], params: [cut_depth], seed_designs: 2, max_evaluations: 3}\n");
}

}  // namespace glab::fuzz
