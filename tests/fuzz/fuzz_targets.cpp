#include "fuzz_targets.hpp"

#include <sqlite3.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "geometry/errors.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/mesh_io.hpp"
#include "geometry/objects.hpp"
#include "geometry/scene.hpp"
#include "geometry/shapes.hpp"
#include "report/compare.hpp"
#include "results/detail/grasp_codec.hpp"
#include "report/html_report.hpp"
#include "results/results_db.hpp"
#include "runner/batch.hpp"
#include "runner/context_io.hpp"
#include "runner/design_io.hpp"
#include "runner/design_sheets.hpp"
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

// A stored grasp's columns as a damaged database could hold them: per column a type byte (its value mod 5: NULL,
// INTEGER, REAL, TEXT, BLOB), then 8 bytes for a number or a length byte and that many bytes for a text or blob.
// Whatever decodes must encode and decode again to the same JSON text.
int grasp_record(const std::uint8_t* data, std::size_t size) {
  using grasp_codec::Value;
  std::vector<Value> values(grasp_codec::record_columns().size());
  std::size_t at = 0;
  for (Value& v : values) {
    if (at >= size) break;
    v.type = static_cast<Value::Type>(data[at++] % 5);
    if (v.type == Value::Type::integer || v.type == Value::Type::real) {
      std::uint64_t bits = 0;
      for (int i = 0; i < 8 && at < size; ++i) bits |= static_cast<std::uint64_t>(data[at++]) << (8 * i);
      v.integer = static_cast<std::int64_t>(bits);
      std::memcpy(&v.real, &bits, sizeof bits);
    } else if (v.type != Value::Type::null) {
      const std::size_t n = at < size ? data[at++] : 0;
      v.bytes.assign(reinterpret_cast<const char*>(data) + at, std::min(n, size - at));
      at += v.bytes.size();
    }
  }
  for (const bool contacts : {true, false}) {
    try {
      const nlohmann::json r = grasp_codec::decode("success", values, contacts, "fuzz.sqlite");
      const std::string text = r.dump();
      if (grasp_codec::decode("success", grasp_codec::encode("success", r), contacts, "fuzz.sqlite").dump() != text)
        std::abort();
    } catch (const InputError&) {
    }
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

// A gripper file: its YAML through the gripper parser, then what every run checks of a gripper with the default
// design (the body, the jaws' travel, the mount's plate, holes, counterbores and step, the body clear of the fingers).
int gripper(const std::uint8_t* data, std::size_t size) {
  try {
    Gripper g;
    g.body = parse_gripper_yaml(text_of(data, size), (scratch() / "gripper.yaml").string());
    validate(g);
  } catch (const InputError&) {
  }
  return 0;
}

// The seed database of results_db: a real run's (an evaluation of two grasps and a sweep of two offsets, with their
// keyframes and meshes), made once per process; its bytes, and its tables' columns and primary keys.
struct SeedDatabase {
  std::string bytes;
  struct Table {
    std::string name;
    std::vector<std::string> columns, key;
  };
  std::vector<Table> tables;
};

const SeedDatabase& seed_database() {
  static const SeedDatabase seed = [] {
    const auto dir = scratch() / "seed-db";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    write(dir / "e.yaml", "name: fuzz\ngrasps: 2\nweights: S=1,A=1\nobjects: {cyl: {object: cylinder}}\n"
                          "tasks: {side: {task: side, scene: table}}\ndesigns: {flat: {}}\nstudies:\n"
                          "  - {kind: evaluate}\n  - {kind: sweep, offsets: {x: [0, 0.002, 0.002]}}\n");
    BatchOptions o;
    o.out = dir / "out";
    o.threads = 1;
    o.progress = false;
    run_batch(load_experiment(dir / "e.yaml"), o);
    SeedDatabase s;
    s.bytes = slurp(results_path(o.out));
    sqlite3* db = nullptr;
    sqlite3_open_v2(results_path(o.out).c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
    sqlite3_stmt* st = nullptr;
    sqlite3_prepare_v2(db, "SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%' "
                       "ORDER BY name", -1, &st, nullptr);
    while (sqlite3_step(st) == SQLITE_ROW) s.tables.push_back({reinterpret_cast<const char*>(sqlite3_column_text(st, 0)), {}, {}});
    sqlite3_finalize(st);
    for (SeedDatabase::Table& t : s.tables) {
      sqlite3_prepare_v2(db, ("PRAGMA table_info(" + t.name + ")").c_str(), -1, &st, nullptr);
      while (sqlite3_step(st) == SQLITE_ROW) {
        const std::string column = reinterpret_cast<const char*>(sqlite3_column_text(st, 1));
        t.columns.push_back(column);
        if (sqlite3_column_int(st, 5) > 0) t.key.push_back(column);
      }
      sqlite3_finalize(st);
      if (t.key.empty()) t.key = {"rowid"};
    }
    sqlite3_close(db);
    return s;
  }();
  return seed;
}

// Any bytes as damage to a real results database, then everything that reads one: the digest, the CSV export, a
// comparison with itself and the HTML report. Each edit is [table][column][row][type][length][bytes]: the value
// (NULL, an integer or a real from 8 bytes, a text or a blob of `length` bytes) replaces one column of one row. A
// damage must end as the commands' exit 2: InputError, or a JSON shape no reader expects (the commands' `reading`).
int results_db(const std::uint8_t* data, std::size_t size) {
  const SeedDatabase& seed = seed_database();
  const auto file = scratch() / "damaged.sqlite";
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(file.string() + suffix);
  write(file, seed.bytes);
  sqlite3* db = nullptr;
  sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr);
  // The edits in one transaction, unsynced: the file is scratch, and an edit each committed cost a journal and a
  // sync, a sixth of an input's time.
  sqlite3_exec(db, "PRAGMA synchronous = OFF; BEGIN", nullptr, nullptr, nullptr);
  for (std::size_t at = 0; at + 5 <= size;) {
    const SeedDatabase::Table& t = seed.tables[data[at] % seed.tables.size()];
    const std::string& column = t.columns[data[at + 1] % t.columns.size()];
    const int row = data[at + 2] % 16, type = data[at + 3] % 5;
    const std::size_t length = std::min<std::size_t>(data[at + 4], size - at - 5);
    const std::uint8_t* value = data + at + 5;
    at += 5 + (type == 1 || type == 2 ? std::min<std::size_t>(8, size - at - 5) : length);
    std::string keys;
    for (const std::string& k : t.key) keys += (keys.empty() ? "" : ", ") + k;
    const std::string sql = "UPDATE " + t.name + " SET " + column + " = ? WHERE (" + keys + ") IN (SELECT " + keys +
                            " FROM " + t.name + " LIMIT 1 OFFSET " + std::to_string(row) + ")";
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &st, nullptr) != SQLITE_OK) continue;
    std::uint64_t bits = 0;
    for (std::size_t i = 0; i < 8 && i < size - (value - data); ++i) bits |= static_cast<std::uint64_t>(value[i]) << (8 * i);
    double real = 0;
    std::memcpy(&real, &bits, sizeof real);
    if (type == 0) sqlite3_bind_null(st, 1);
    else if (type == 1) sqlite3_bind_int64(st, 1, static_cast<sqlite3_int64>(bits));
    else if (type == 2) sqlite3_bind_double(st, 1, real);
    else if (type == 3) sqlite3_bind_text(st, 1, reinterpret_cast<const char*>(value), static_cast<int>(length), SQLITE_TRANSIENT);
    else sqlite3_bind_blob(st, 1, value, static_cast<int>(length), SQLITE_TRANSIENT);
    sqlite3_step(st);  // a constraint it breaks (NOT NULL, a repeated key) leaves the row as it was
    sqlite3_finalize(st);
  }
  sqlite3_exec(db, "COMMIT", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  try {
    const ResultsDb results(file, true);
    (void)results.results_digest();
    results.export_csv(scratch() / "csv");
    (void)compare_results(results, results);
    // Every mesh and keyframe is decoded and every picture framed. One input in 16 (by its bytes' FNV-1a hash, so
    // that a crash reproduces from its file) is also drawn, at 16 x 12: drawing takes most of an input's time and
    // meets only meshes the readers have already checked.
    ReportOptions small;
    small.snapshot_width = 16;
    small.snapshot_height = 12;
    std::uint32_t hash = 2166136261u;
    for (std::size_t i = 0; i < size; ++i) hash = (hash ^ data[i]) * 16777619u;
    small.draw = hash % 16 == 0;
    for (const std::string& name : results.experiments()) {
      // One input in 1024 also decodes every stored design and mount and writes their sheets: a database's sheets
      // (each finger's mesh and its stress) cost about 0.5 s under the sanitizers, forty times the rest of an input.
      small.sheets = hash % 1024 == 0 ? design_sheets(results, name) : std::vector<DesignSheet>{};
      write_report(results, name, scratch() / "report.html", small);
    }
  } catch (const InputError&) {
  } catch (const nlohmann::json::exception&) {
  }
  return 0;
}


}  // namespace

const std::vector<NamedTarget>& targets() {
  static const std::vector<NamedTarget> all = {
      {"mesh", mesh},           {"design", design},          {"task", task}, {"scene", scene},
      {"experiment", experiment}, {"grasp_record", grasp_record}, {"gripper", gripper},
      {"results_db", results_db, [] { (void)seed_database(); }}};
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
  // Gripper files: the README's (two parts, the mount with a hole pattern, counterbores and a step), a mesh body,
  // a resized default box with explicit hole positions.
  write(dir / "gripper" / "readme",
        "body:\n  - {box: [0.09, 0.06, 0.08], position: [0, 0, -0.04]}\n  - {cylinder: {radius: 0.03, length: 0.03}, "
        "position: [0, 0, -0.09]}\nmax_stroke: 0.05\nmount:\n  thickness: 0.006\n  footprint: [0.044, 0.035]\n"
        "  holes: {diameter: 0.0045, pattern: {count: 2, spacing: 0.032, axis: y}, counterbore: {diameter: 0.008, "
        "depth: 0.003}}\n  step: {height: 0.002, footprint: [0.01, 0.02]}\n");
  write(dir / "gripper" / "mesh-body", "body: {mesh: cylinder, pose: {position: [0, 0, -0.06], rpy: [0, 0, 0]}}\n"
                                       "base_mass: 1.2\nmax_stroke: 0.05\n");
  write(dir / "gripper" / "positions", "base_size: [0.12, 0.08, 0.06]\nmount:\n  thickness: 0.005\n  footprint: "
                                       "[0.044, 0.035]\n  centre: [0, 0.0125]\n  holes: {diameter: 0.004, positions: "
                                       "[[-0.016, 0], [0.016, 0]]}\n");
  // Results databases: no damage, one text column damaged, one number set NULL (the seed database is made in the
  // target's process).
  write(dir / "results_db" / "undamaged", "");
  write(dir / "results_db" / "a-text", std::string("\x03\x02\x00\x03\x02{}", 7));
  write(dir / "results_db" / "a-null", std::string("\x04\x05\x01\x00\x00", 5));
  // Grasp records, encoded as the database holds them and written in grasp_record's layout (texts and blobs of
  // up to 255 bytes: a contact list of two).
  const nlohmann::json pose = {{"position", {0.01, -0.02, 1.0 / 3}}, {"quaternion_wxyz", {0.5, 0.5, -0.5, 0.5}}};
  const nlohmann::json contact = {{"point", {0.01, 0.02, 0.03}}, {"normal", {0.6, -0.8, 0.0}},
                                  {"force", {1.5, -2.5, 1.0 / 7}}, {"finger", 1}};
  const nlohmann::json target = {{"outcome", "success"}, {"end_reason", "held"}, {"X_GO_before", pose},
                                 {"X_GO_after", pose}, {"slip_m", 1e-5}, {"steps", 1234}, {"index", 7},
                                 {"X_OG", pose}, {"wrench_contacts", {contact, contact}},
                                 {"phase_steps", {{"approach", 1}, {"close", 2}, {"lift", 3}, {"hold", 4}}}};
  const nlohmann::json swept = {{"outcome", "dropped"}, {"class", "dropped"}, {"offset", {0.001, -0.002}},
                                {"slip_m", -0.0}, {"a_later_field", {1, 2}}};
  for (const auto& [name, record] : {std::pair{"target", target}, std::pair{"swept", swept}}) {
    std::string bytes;
    for (const grasp_codec::Value& v : grasp_codec::encode("success", record)) {
      bytes.push_back(static_cast<char>(v.type));
      if (v.type == grasp_codec::Value::Type::integer || v.type == grasp_codec::Value::Type::real) {
        std::uint64_t bits = static_cast<std::uint64_t>(v.integer);
        if (v.type == grasp_codec::Value::Type::real) std::memcpy(&bits, &v.real, sizeof bits);
        for (int i = 0; i < 8; ++i) bytes.push_back(static_cast<char>((bits >> (8 * i)) & 0xff));
      } else if (v.type != grasp_codec::Value::Type::null) {
        bytes.push_back(static_cast<char>(std::min<std::size_t>(v.bytes.size(), 255)));
        bytes += v.bytes.substr(0, 255);
      }
    }
    write(dir / "grasp_record" / name, bytes);
  }
}

}  // namespace glab::fuzz
