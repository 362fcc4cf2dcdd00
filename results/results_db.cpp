#include "results/results_db.hpp"

#include <unistd.h>

#include <sqlite3.h>

#include <cctype>
#include <chrono>
#include <cstring>
#include <functional>
#include <map>
#include <thread>

#include "geometry/errors.hpp"
#include "results/detail/grasp_codec.hpp"
#include "results/detail/keyframe_codec.hpp"
#include "results/detail/sqlite.hpp"

namespace glab {
namespace {

using detail::file_of;
using detail::sqlite_failure;
using detail::Statement;
using detail::Transaction;

constexpr int kApplicationId = 0x474c4142;  // "GLAB"
// 4: grasp records in typed columns (results/detail/grasp_codec.hpp); 3: keyframes, grasp records as JSON text (migrated
// in place when opened for writing); 2: keys are XXH3-128 (32 hex digits); 1 had 64-bit FNV-1a keys
constexpr int kSchemaVersion = 4;
constexpr int kMigratableVersion = 3;

const char* const kSchema = R"sql(
CREATE TABLE IF NOT EXISTS experiments(name TEXT PRIMARY KEY, text TEXT NOT NULL, cells TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS designs(key TEXT PRIMARY KEY, parameters TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS evaluations(key TEXT PRIMARY KEY, kind TEXT NOT NULL, design TEXT NOT NULL,
  indices TEXT NOT NULL, summary TEXT NOT NULL, seconds REAL NOT NULL);
CREATE TABLE IF NOT EXISTS cells(key TEXT PRIMARY KEY, experiment TEXT NOT NULL, ordinal INTEGER NOT NULL,
  kind TEXT NOT NULL, study TEXT NOT NULL, object TEXT NOT NULL, task TEXT NOT NULL, design TEXT NOT NULL,
  definition TEXT NOT NULL, result TEXT NOT NULL, seconds REAL NOT NULL);
CREATE TABLE IF NOT EXISTS cell_evaluations(cell TEXT NOT NULL, position INTEGER NOT NULL, evaluation TEXT NOT NULL,
  label TEXT NOT NULL, PRIMARY KEY(cell, position));
CREATE TABLE IF NOT EXISTS keyframes(evaluation TEXT NOT NULL, round INTEGER NOT NULL, position INTEGER NOT NULL,
  outcome TEXT NOT NULL, layout TEXT NOT NULL, frames BLOB NOT NULL, PRIMARY KEY(evaluation, round, position));
CREATE TABLE IF NOT EXISTS meshes(key TEXT PRIMARY KEY, vertices BLOB NOT NULL, faces BLOB NOT NULL);
CREATE TABLE IF NOT EXISTS runs(id INTEGER PRIMARY KEY AUTOINCREMENT, info TEXT NOT NULL);
)sql";

// The grasps table: the row's place and outcome, the record's columns (grasp_codec), and the wall time (not a result).
std::string grasps_schema() {
  std::string sql = "CREATE TABLE IF NOT EXISTS grasps(evaluation TEXT NOT NULL, round INTEGER NOT NULL, "
                    "position INTEGER NOT NULL, outcome TEXT NOT NULL";
  for (const grasp_codec::Column& c : grasp_codec::record_columns()) sql += std::string(", ") + c.name + " " + c.type;
  return sql + ", wall_ms REAL NOT NULL, PRIMARY KEY(evaluation, round, position)) WITHOUT ROWID";
}

// The record's column names, comma-separated, and as many parameters.
std::string record_column_list() {
  std::string s;
  for (const grasp_codec::Column& c : grasp_codec::record_columns()) s += (s.empty() ? "" : ", ") + c.name;
  return s;
}


// A grasp row's INSERT (OR IGNORE: a restarted run doubles nothing), and one grasp written through it.
std::string insert_grasp_sql() {
  std::string parameters;
  for (std::size_t i = 0; i < grasp_codec::record_columns().size(); ++i) parameters += ", ?";
  return "INSERT OR IGNORE INTO grasps(evaluation, round, position, outcome, " + record_column_list() +
         ", wall_ms) VALUES(?, ?, ?, ?" + parameters + ", ?)";
}
void write_grasp(Statement& insert, const std::string& evaluation, const StoredGrasp& g) {
  insert.bind(1, evaluation).bind(2, g.round).bind(3, g.position).bind(4, g.outcome);
  const std::vector<grasp_codec::Value> values = grasp_codec::encode(g.outcome, g.record);
  for (std::size_t i = 0; i < values.size(); ++i) insert.bind(static_cast<int>(5 + i), values[i]);
  insert.bind(static_cast<int>(5 + values.size()), g.wall_ms).run();
}
// The record's columns of a row read with record_column_list() from column `first` on.
std::vector<grasp_codec::Value> record_values(const Statement& row, int first) {
  std::vector<grasp_codec::Value> values(grasp_codec::record_columns().size());
  for (std::size_t c = 0; c < values.size(); ++c) values[c] = row.value(first + static_cast<int>(c));
  return values;
}

// Refuses a schema this gripperlab cannot read as it is. A schema-3 database is migrated when opened for writing
// (`gripperlab migrate`); read-only, it is refused with how to migrate it.
void require_schema(const std::filesystem::path& file, std::int64_t version, bool read_only) {
  if (version == kSchemaVersion || (version == kMigratableVersion && !read_only)) return;
  if (version == kMigratableVersion)
    throw InputError(file.string() + ": results database schema 3 (grasp records as JSON text); rule: this " +
                     "gripperlab reads schema " + std::to_string(kSchemaVersion) + " (convert it in place with " +
                     "`gripperlab migrate " + file.string() + "`)");
  throw InputError(file.string() + ": results database schema " + std::to_string(version) +
                   (version < kSchemaVersion ? " (an older gripperlab's, with other cache keys)" : "") +
                   "; rule: this gripperlab reads schema " + std::to_string(kSchemaVersion) +
                   " (run into a new --out folder)");
}

// Schema 3 to 4 in one transaction: each JSON record is parsed and written into the typed columns, where it keeps
// every field (grasp_codec keeps what it has no column for as JSON), so the digest is the same after as before. A
// process killed during it leaves the schema-3 database as it was.
void migrate_from_3(sqlite3* db, const std::function<void(const char*)>& exec) {
  {
    Transaction t(db);
    {  // another process may have migrated it while this one waited for the lock
      Statement version(db, "PRAGMA user_version");
      version.step();
      if (version.integer(0) != kMigratableVersion) return;
    }
    exec("ALTER TABLE grasps RENAME TO grasps_v3");
    exec(grasps_schema().c_str());
    Statement read(db, "SELECT evaluation, round, position, outcome, record, wall_ms FROM grasps_v3");
    Statement write(db, insert_grasp_sql());
    while (read.step()) {
      const StoredGrasp g{static_cast<int>(read.integer(1)), static_cast<int>(read.integer(2)), read.text(3),
                          read.json(4), read.real(5)};
      if (!g.record.is_object())
        throw InputError(file_of(db) + ": a stored record is not a JSON object; rule: a results database gripperlab "
                         "wrote (the file is damaged)");
      write_grasp(write, read.text(0), g);
    }
    exec("DROP TABLE grasps_v3");
    exec(("PRAGMA user_version=" + std::to_string(kSchemaVersion)).c_str());
    t.commit();
  }
  exec("VACUUM");  // gives the JSON text's pages back to the file system; atomic, as every SQLite write is
}


// The switch from a rollback journal to WAL reads the header and then upgrades to a write lock. SQLite calls no busy
// handler on that upgrade (two readers waiting for each other would deadlock), so when another process is switching
// the same file at that moment it returns SQLITE_BUSY at once. That process holds the lock for a moment only, so the
// switch is retried, within the same 60 s as every other wait on the lock.
void switch_to_wal(sqlite3* db, const std::filesystem::path& file) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  for (;;) {
    char* err = nullptr;
    const int rc = sqlite3_exec(db, "PRAGMA journal_mode=WAL", nullptr, nullptr, &err);
    const std::string msg = err ? err : "unknown error";
    sqlite3_free(err);
    if (rc == SQLITE_OK) return;
    if ((rc & 0xff) != SQLITE_BUSY || std::chrono::steady_clock::now() > give_up)
      sqlite_failure(rc, file.string() + ": PRAGMA journal_mode=WAL: " + msg);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

// A path as a URI's path: every byte but the unreserved ones and '/' percent-encoded.
std::string uri_path(const std::string& path) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (const unsigned char ch : path) {
    if (std::isalnum(ch) || ch == '/' || ch == '-' || ch == '_' || ch == '.' || ch == '~') {
      out.push_back(static_cast<char>(ch));
    } else {
      out.push_back('%');
      out.push_back(hex[ch >> 4]);
      out.push_back(hex[ch & 15]);
    }
  }
  return out;
}

bool is_object(const nlohmann::json& j) { return j.is_object(); }

// An interval index as indices_to_json writes it.
bool is_interval(const nlohmann::json& j) {
  if (!j.is_object()) return false;
  for (const char* k : {"value", "low", "high"})
    if (!j.contains(k) || !j[k].is_number()) return false;
  return j.contains("n") && j["n"].is_number();
}

// An evaluation's indices: those of S, R, C, W, A it holds with intervals, and V, zeta, Q as numbers; a sweep's:
// its nominal grasp's outcome and class, its grasp count and its classes with their counts and shares. Readers take
// an absent index as not measured; a present one must have its shape.
bool is_indices(const nlohmann::json& j, const std::string& kind) {
  if (!j.is_object()) return false;
  auto number = [&](const char* k) { return !j.contains(k) || j[k].is_number(); };
  if (kind == "sweep") {
    if (j.contains("nominal")) {
      if (!j["nominal"].is_object()) return false;
      for (const char* k : {"outcome", "class"})
        if (j["nominal"].contains(k) && !j["nominal"][k].is_string()) return false;
    }
    if (j.contains("classes")) {
      if (!j["classes"].is_object()) return false;
      for (const auto& [name, c] : j["classes"].items())
        if (!c.is_object() || !c.contains("count") || !c["count"].is_number() || !c.contains("share") ||
            !c["share"].is_number())
          return false;
    }
    return number("grasps") && (!j.contains("transition") || j["transition"].is_object());
  }
  for (const char* k : {"S", "R", "C", "W", "A"})
    if (j.contains(k) && !is_interval(j[k])) return false;
  return number("V") && number("zeta") && number("Q");
}

bool is_design(const nlohmann::json& j) {
  if (!j.is_object()) return false;
  for (const auto& [name, v] : j.items())
    if (!v.is_number() && !v.is_string()) return false;
  return true;
}

bool is_string_list(const nlohmann::json& j) {
  if (!j.is_array()) return false;
  for (const auto& v : j)
    if (!v.is_string()) return false;
  return true;
}

}  // namespace

int results_schema_version() { return kSchemaVersion; }

ResultsDb::ResultsDb(const std::filesystem::path& file, bool read_only) : path_(file) {
  std::error_code ec;  // a path that cannot be looked up (too long, a loop) holds no database either
  if (read_only && !std::filesystem::exists(file, ec))
    throw InputError(file.string() + ": no such results database");
  int flags = read_only ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  std::string name = file.string();
  // A WAL database read where its reader may not write (the folder, for the -shm file; or the file itself) opens as
  // immutable: nothing can be changing it there, and SQLite then needs no write access to read it.
  const std::filesystem::path folder = file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
  if (read_only && (::access(folder.c_str(), W_OK) != 0 || ::access(file.c_str(), W_OK) != 0)) {
    flags |= SQLITE_OPEN_URI;
    name = "file:" + uri_path(std::filesystem::absolute(file, ec).string()) + "?immutable=1";
  }
  if (const int rc = sqlite3_open_v2(name.c_str(), &db_, flags, nullptr); rc != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    sqlite_failure(rc, file.string() + ": cannot open the results database (" + msg + ")");
  }
  sqlite3_busy_timeout(db_, 60000);  // a reader and a writer wait for each other's transactions
  try {
    auto scalar = [&](const char* sql) {
      Statement q(db_, sql);
      q.step();
      return q.integer(0);
    };
    const std::int64_t app = scalar("PRAGMA application_id");
    const bool empty = scalar("SELECT count(*) FROM sqlite_master") == 0;
    if (!empty && app != kApplicationId)
      throw InputError(file.string() + ": not a GripperLab results database (application_id " + std::to_string(app) +
                       ")");
    if (read_only && empty) throw InputError(file.string() + ": the results database is empty");
    // Before anything is written: a schema this gripperlab cannot read, or read-only cannot migrate, is refused.
    const std::int64_t version = empty ? kSchemaVersion : scalar("PRAGMA user_version");
    if (!empty) require_schema(file, version, read_only);
    if (!read_only) {
      switch_to_wal(db_, file);
      exec("PRAGMA synchronous=NORMAL");  // WAL + NORMAL: a killed process loses no committed transaction
      if (empty) {
        // The tables and the header's ids in one transaction: a process killed while creating the database leaves
        // it empty (and so rebuilt by the next run), never tables without the application id.
        Transaction create(db_);
        exec(kSchema);
        exec(grasps_schema().c_str());
        exec(("PRAGMA application_id=" + std::to_string(kApplicationId)).c_str());
        exec(("PRAGMA user_version=" + std::to_string(kSchemaVersion)).c_str());
        create.commit();
      }
      if (version == kMigratableVersion) migrate_from_3(db_, [this](const char* sql) { exec(sql); });
    }
  } catch (const InputError& e) {
    sqlite3_close(db_);
    db_ = nullptr;
    const std::string what = e.what();
    if (what.rfind(file.string(), 0) == 0) throw;
    throw InputError(file.string() + ": " + what);
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

ResultsDb::~ResultsDb() { sqlite3_close(db_); }

void ResultsDb::exec(const char* sql) const {
  char* err = nullptr;
  if (const int rc = sqlite3_exec(db_, sql, nullptr, nullptr, &err); rc != SQLITE_OK) {
    const std::string msg = err ? err : "unknown error";
    sqlite3_free(err);
    sqlite_failure(rc, path_.string() + ": " + msg);
  }
}

void ResultsDb::put_experiment(const std::string& name, const std::string& text,
                               const std::vector<std::string>& cell_keys) {
  Statement s(db_, "INSERT OR REPLACE INTO experiments(name, text, cells) VALUES(?, ?, ?)");
  s.bind(1, name).bind(2, text).bind(3, nlohmann::json(cell_keys).dump()).run();
}

std::vector<std::string> ResultsDb::experiment_cells(const std::string& name) const {
  Statement s(db_, "SELECT cells FROM experiments WHERE name = ?");
  s.bind(1, name);
  if (!s.step()) return {};
  return s.json(0, "experiments.cells", "experiment '" + name + "'", is_string_list).get<std::vector<std::string>>();
}

std::vector<std::string> ResultsDb::experiments() const {
  Statement s(db_, "SELECT name FROM experiments ORDER BY name");
  std::vector<std::string> v;
  while (s.step()) v.push_back(s.text(0));
  return v;
}

std::string ResultsDb::experiment_text(const std::string& name) const {
  Statement s(db_, "SELECT text FROM experiments WHERE name = ?");
  s.bind(1, name);
  return s.step() ? s.text(0) : std::string();
}

std::optional<StoredEvaluation> ResultsDb::evaluation(const std::string& key) const {
  Statement s(db_,
              "SELECT e.kind, e.design, d.parameters, e.indices, e.summary, e.seconds FROM evaluations e "
              "LEFT JOIN designs d ON d.key = e.design WHERE e.key = ?");
  s.bind(1, key);
  if (!s.step()) return std::nullopt;
  StoredEvaluation e;
  e.key = key;
  e.kind = s.text(0);
  e.design_key = s.text(1);
  const std::string row = "evaluation " + key;
  e.design = s.text(2).empty() ? nlohmann::json() : s.json(2, "designs.parameters", row, is_design);
  e.indices = s.json(3, "evaluations.indices", row, [&](const nlohmann::json& j) { return is_indices(j, e.kind); });
  e.summary = s.json(4, "evaluations.summary", row, is_object);
  e.seconds = s.real(5);
  return e;
}

void ResultsDb::put_evaluation(const StoredEvaluation& e, const std::vector<StoredGrasp>& grasps,
                               const std::vector<StoredKeyframes>& keyframes) {
  Transaction t(db_);
  if (!e.design_key.empty())
    Statement(db_, "INSERT OR IGNORE INTO designs(key, parameters) VALUES(?, ?)")
        .bind(1, e.design_key)
        .bind(2, e.design.dump())
        .run();
  Statement(db_, "INSERT OR IGNORE INTO evaluations(key, kind, design, indices, summary, seconds) "
                 "VALUES(?, ?, ?, ?, ?, ?)")
      .bind(1, e.key)
      .bind(2, e.kind)
      .bind(3, e.design_key)
      .bind(4, e.indices.dump())
      .bind(5, e.summary.dump())
      .bind(6, e.seconds)
      .run();
  Statement g(db_, insert_grasp_sql());
  for (const StoredGrasp& x : grasps) write_grasp(g, e.key, x);
  Statement k(db_, "INSERT OR IGNORE INTO keyframes(evaluation, round, position, outcome, layout, frames) "
                   "VALUES(?, ?, ?, ?, ?, ?)");
  for (const StoredKeyframes& x : keyframes) {
    const keyframe_codec::EncodedFrames enc = keyframe_codec::encode(x.frames);
    k.bind(1, e.key).bind(2, x.round).bind(3, x.position).bind(4, x.outcome).bind(5, enc.layout.dump());
    k.bind_blob(6, enc.floats.data(), enc.floats.size() * sizeof(float)).run();
  }
  t.commit();
}

std::vector<StoredKeyframes> ResultsDb::keyframes(const std::string& evaluation_key) const {
  Statement s(db_, "SELECT round, position, outcome, layout, frames FROM keyframes WHERE evaluation = ? "
                   "ORDER BY round, position");
  s.bind(1, evaluation_key);
  std::vector<StoredKeyframes> v;
  while (s.step()) {
    StoredKeyframes x{static_cast<int>(s.integer(0)), static_cast<int>(s.integer(1)), s.text(2), {}};
    x.frames = keyframe_codec::decode(s.json(3), s.blob(4), file_of(db_));
    v.push_back(std::move(x));
  }
  return v;
}

std::vector<StoredGrasp> ResultsDb::read_grasps(const std::string& evaluation_key, bool contacts) const {
  Statement s(db_, "SELECT round, position, outcome, " + record_column_list() +
                       ", wall_ms FROM grasps WHERE evaluation = ? ORDER BY round, position");
  s.bind(1, evaluation_key);
  const int wall_ms = 3 + static_cast<int>(grasp_codec::record_columns().size());
  std::vector<StoredGrasp> v;
  while (s.step()) {
    const std::string outcome = s.text(2);
    v.push_back({static_cast<int>(s.integer(0)), static_cast<int>(s.integer(1)), outcome,
                 grasp_codec::decode(outcome, record_values(s, 3), contacts, path_.string()), s.real(wall_ms)});
  }
  return v;
}

std::vector<StoredGrasp> ResultsDb::grasps(const std::string& evaluation_key) const {
  return read_grasps(evaluation_key, true);
}

std::vector<StoredGrasp> ResultsDb::grasp_summaries(const std::string& evaluation_key) const {
  return read_grasps(evaluation_key, false);
}

std::optional<StoredCell> ResultsDb::cell(const std::string& key) const {
  Statement s(db_, "SELECT experiment, ordinal, kind, study, object, task, design, definition, result, seconds "
                   "FROM cells WHERE key = ?");
  s.bind(1, key);
  if (!s.step()) return std::nullopt;
  StoredCell c;
  c.key = key;
  c.experiment = s.text(0);
  c.ordinal = static_cast<int>(s.integer(1));
  const std::optional<StudyKind> kind = study_kind_from_name(s.text(2));
  if (!kind)
    throw InputError(file_of(db_) + ": cell " + key + " has the kind '" + s.text(2) +
                     "'; rule: a results database gripperlab wrote (the file is damaged)");
  c.kind = *kind;
  c.study = s.text(3);
  c.object = s.text(4);
  c.task = s.text(5);
  c.design = s.text(6);
  c.definition = s.json(7, "cells.definition", "cell " + key, [](const nlohmann::json& j) {
    return j.is_object() && (!j.contains("study") || j["study"].is_object());
  });
  c.result = s.json(8, "cells.result", "cell " + key, is_object);
  c.seconds = s.real(9);
  return c;
}

void ResultsDb::put_cell(const StoredCell& c, const std::vector<CellEvaluation>& evaluations) {
  Transaction t(db_);
  Statement(db_, "INSERT OR IGNORE INTO cells(key, experiment, ordinal, kind, study, object, task, design, definition, "
                 "result, seconds) VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")
      .bind(1, c.key)
      .bind(2, c.experiment)
      .bind(3, c.ordinal)
      .bind(4, std::string(study_kind_name(c.kind)))
      .bind(5, c.study)
      .bind(6, c.object)
      .bind(7, c.task)
      .bind(8, c.design)
      .bind(9, c.definition.dump())
      .bind(10, c.result.dump())
      .bind(11, c.seconds)
      .run();
  Statement s(db_, "INSERT OR IGNORE INTO cell_evaluations(cell, position, evaluation, label) VALUES(?, ?, ?, ?)");
  for (std::size_t i = 0; i < evaluations.size(); ++i)
    s.bind(1, c.key).bind(2, static_cast<int>(i)).bind(3, evaluations[i].evaluation).bind(4, evaluations[i].label.dump()).run();
  t.commit();
}

std::vector<CellEvaluation> ResultsDb::cell_evaluations(const std::string& cell_key) const {
  Statement s(db_, "SELECT evaluation, label FROM cell_evaluations WHERE cell = ? ORDER BY position");
  s.bind(1, cell_key);
  std::vector<CellEvaluation> v;
  while (s.step()) v.push_back({s.text(0), s.json(1, "cell_evaluations.label", "cell " + cell_key, is_object)});
  return v;
}

std::vector<std::string> ResultsDb::cell_keys() const {
  // SQLite lets a primary key that is not an INTEGER be NULL, and one bound as a blob stays a blob: cell() could
  // then not find the key it was given back.
  Statement s(db_, "SELECT key, typeof(key) FROM cells ORDER BY experiment, ordinal, key");
  std::vector<std::string> v;
  while (s.step()) {
    if (s.text(1) != "text")
      throw InputError(file_of(db_) + ": a cell's key is " + s.text(1) + " '" + s.text(0) +
                       "'; rule: a results database gripperlab wrote, whose keys are texts (the file is damaged)");
    v.push_back(s.text(0));
  }
  return v;
}

std::string ResultsDb::put_mesh(const TriangleMesh& m) {
  const std::size_t vbytes = m.vertices.size() * sizeof(Eigen::Vector3d), fbytes = m.faces.size() * sizeof(m.faces[0]);
  const std::string key = mesh_hash(m).hex();
  Statement(db_, "INSERT OR IGNORE INTO meshes(key, vertices, faces) VALUES(?, ?, ?)")
      .bind(1, key)
      .bind_blob(2, m.vertices.data(), vbytes)
      .bind_blob(3, m.faces.data(), fbytes)
      .run();
  return key;
}

std::optional<TriangleMesh> ResultsDb::mesh(const std::string& key) const {
  Statement s(db_, "SELECT vertices, faces FROM meshes WHERE key = ?");
  s.bind(1, key);
  if (!s.step()) return std::nullopt;
  const std::string v = s.blob(0), f = s.blob(1);
  // The blobs are exactly put_mesh's: whole vertices and faces, finite coordinates, indices into the vertices.
  const auto damaged = [&](const std::string& why) {
    return InputError(path_.string() + ": meshes row '" + key + "': " + why + "; rule: a results database gripperlab "
                      "wrote (the file is damaged: delete it, or restore it, and run again)");
  };
  TriangleMesh m;
  if (v.size() % sizeof(Eigen::Vector3d) != 0 || f.size() % sizeof(m.faces[0]) != 0)
    throw damaged("vertices of " + std::to_string(v.size()) + " bytes and faces of " + std::to_string(f.size()) +
                  " bytes are not whole records");
  m.vertices.resize(v.size() / sizeof(Eigen::Vector3d));
  m.faces.resize(f.size() / sizeof(m.faces[0]));
  // memcpy of nothing still needs a valid pointer, and an empty vector has none.
  if (!m.vertices.empty())
    std::memcpy(static_cast<void*>(m.vertices.data()), v.data(), m.vertices.size() * sizeof(Eigen::Vector3d));
  if (!m.faces.empty()) std::memcpy(m.faces.data(), f.data(), m.faces.size() * sizeof(m.faces[0]));
  for (const Eigen::Vector3d& p : m.vertices)
    if (!p.allFinite()) throw damaged("a vertex is not finite");
  for (const auto& face : m.faces)
    for (int i : face)
      if (i < 0 || static_cast<std::size_t>(i) >= m.vertices.size())
        throw damaged("a face names vertex " + std::to_string(i) + " of " + std::to_string(m.vertices.size()));
  return m;
}

std::int64_t ResultsDb::begin_run(const nlohmann::json& run) {
  Statement(db_, "INSERT INTO runs(info) VALUES(?)").bind(1, run.dump()).run();
  return sqlite3_last_insert_rowid(db_);
}

void ResultsDb::finish_run(std::int64_t id, const nlohmann::json& run) {
  Statement(db_, "UPDATE runs SET info = ? WHERE id = ?").bind(1, run.dump()).bind(2, id).run();
}

nlohmann::json ResultsDb::runs() const {
  Statement s(db_, "SELECT info FROM runs ORDER BY id");
  nlohmann::json v = nlohmann::json::array();
  while (s.step()) v.push_back(s.json(0, "runs.info", "a run", is_object));
  return v;
}

std::string ResultsDb::experiment_named(const std::string& wanted) const {
  if (!wanted.empty()) return wanted;
  const auto names = experiments();
  if (names.size() != 1)
    throw InputError(path_.string() + ": holds " + std::to_string(names.size()) +
                     " experiments; rule: name one with --experiment");
  return names.front();
}

std::string ResultsDb::results_digest() const {
  // Streamed row by row (memory stays bounded however large the database): the hash of the rows' texts, each field
  // ended by 0x1f, each row by 0x1e and each table by 0x1d.
  ContentHasher all;
  auto add = [&](const char* sql, int columns) {
    Statement s(db_, sql);
    while (s.step()) {
      for (int c = 0; c < columns; ++c) all.add(s.text(c)).add("\x1f");
      all.add("\x1e");
    }
    all.add("\x1d");
  };
  add("SELECT key, experiment, ordinal, kind, study, object, task, design, definition, result FROM cells ORDER BY key",
      10);
  add("SELECT cell, position, evaluation, label FROM cell_evaluations ORDER BY cell, position", 4);
  add("SELECT key, kind, design, indices, summary FROM evaluations ORDER BY key", 5);
  add("SELECT key, parameters FROM designs ORDER BY key", 2);
  {  // each record as the JSON text it is (grasp_codec), whatever columns hold it
    Statement s(db_, "SELECT evaluation, round, position, outcome, " + record_column_list() +
                         " FROM grasps ORDER BY evaluation, round, position");
    while (s.step()) {
      for (int c = 0; c < 4; ++c) all.add(s.text(c)).add("\x1f");
      all.add(grasp_codec::decode(s.text(3), record_values(s, 4), true, path_.string()).dump()).add("\x1f").add("\x1e");
    }
    all.add("\x1d");
  }
  add("SELECT evaluation, round, position, outcome, layout, hex(frames) FROM keyframes "
      "ORDER BY evaluation, round, position", 6);
  return all.digest().hex();
}

void ResultsDb::copy_to(const std::filesystem::path& to) const {
  Statement(db_, "VACUUM INTO ?").bind(1, to.string()).run();
}

void ResultsDb::merge_from(const std::filesystem::path& other) {
  { ResultsDb check(other, true); }  // names the file when it is not a results database
  Statement(db_, "ATTACH DATABASE ? AS src").bind(1, other.string()).run();
  try {
    Transaction t(db_);
    exec("INSERT OR REPLACE INTO main.experiments SELECT * FROM src.experiments");
    for (const char* table : {"designs", "evaluations", "grasps", "keyframes", "cells", "cell_evaluations", "meshes"})
      exec(("INSERT OR IGNORE INTO main." + std::string(table) + " SELECT * FROM src." + table).c_str());
    exec("INSERT INTO main.runs(info) SELECT info FROM src.runs ORDER BY id");
    t.commit();
  } catch (...) {
    sqlite3_exec(db_, "DETACH DATABASE src", nullptr, nullptr, nullptr);
    throw;
  }
  exec("DETACH DATABASE src");
}

}  // namespace glab
