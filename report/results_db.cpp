#include "report/results_db.hpp"

#include <sqlite3.h>

#include <cstring>
#include <map>

#include "geometry/errors.hpp"

namespace glab {
namespace {

constexpr int kApplicationId = 0x474c4142;  // "GLAB"
// 3: keyframes; 2: keys are XXH3-128 (32 hex digits); 1 had 64-bit FNV-1a keys
constexpr int kSchemaVersion = 3;

const char* const kSchema = R"sql(
CREATE TABLE IF NOT EXISTS experiments(name TEXT PRIMARY KEY, text TEXT NOT NULL, cells TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS designs(key TEXT PRIMARY KEY, parameters TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS evaluations(key TEXT PRIMARY KEY, kind TEXT NOT NULL, design TEXT NOT NULL,
  indices TEXT NOT NULL, summary TEXT NOT NULL, seconds REAL NOT NULL);
CREATE TABLE IF NOT EXISTS grasps(evaluation TEXT NOT NULL, round INTEGER NOT NULL, position INTEGER NOT NULL,
  outcome TEXT NOT NULL, record TEXT NOT NULL, wall_ms REAL NOT NULL, PRIMARY KEY(evaluation, round, position));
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

// The database's file, for messages: every error names it.
std::string file_of(sqlite3* db) {
  const char* f = sqlite3_db_filename(db, "main");
  return f && *f ? f : "results database";
}

// A failed SQLite call: a file that is not a database, or a damaged one, is bad input; anything else (a full disk, an
// I/O error, a lock held past the timeout, a read-only file) is the environment's.
[[noreturn]] void sqlite_failure(int rc, const std::string& what) {
  const int primary = rc & 0xff;
  if (primary == SQLITE_NOTADB || primary == SQLITE_CORRUPT)
    throw InputError(what + "; rule: a results database gripperlab wrote (this file is not one, or is damaged)");
  throw IoError(what);
}

// One prepared statement; columns and parameters are 0-based and 1-based as in SQLite.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql) : db_(db) {
    if (const int rc = sqlite3_prepare_v2(db, sql.c_str(), -1, &s_, nullptr); rc != SQLITE_OK)
      sqlite_failure(rc, file_of(db) + ": " + sqlite3_errmsg(db) + " in: " + sql);
  }
  ~Statement() { sqlite3_finalize(s_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement& bind(int i, const std::string& v) {
    sqlite3_bind_text(s_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bind(int i, double v) {
    sqlite3_bind_double(s_, i, v);
    return *this;
  }
  Statement& bind(int i, std::int64_t v) {
    sqlite3_bind_int64(s_, i, v);
    return *this;
  }
  Statement& bind(int i, int v) { return bind(i, static_cast<std::int64_t>(v)); }
  Statement& bind_blob(int i, const void* data, std::size_t bytes) {
    if (bytes == 0) sqlite3_bind_zeroblob(s_, i, 0);  // an empty blob, not NULL (a null pointer binds NULL)
    else sqlite3_bind_blob(s_, i, data, static_cast<int>(bytes), SQLITE_TRANSIENT);
    return *this;
  }
  std::string blob(int c) const {
    const auto* p = static_cast<const char*>(sqlite3_column_blob(s_, c));
    return p ? std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(s_, c))) : std::string();
  }
  bool step() {
    const int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    sqlite_failure(rc, file_of(db_) + ": " + sqlite3_errmsg(db_));
  }
  void run() {
    step();
    sqlite3_reset(s_);
    sqlite3_clear_bindings(s_);
  }
  std::string text(int c) const {
    const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(s_, c));
    return p ? std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(s_, c))) : std::string();
  }
  double real(int c) const { return sqlite3_column_double(s_, c); }
  std::int64_t integer(int c) const { return sqlite3_column_int64(s_, c); }
  nlohmann::json json(int c) const {
    nlohmann::json j = nlohmann::json::parse(text(c), nullptr, false);
    if (j.is_discarded())
      throw InputError(file_of(db_) + ": a stored record is not JSON; rule: a results database gripperlab wrote "
                       "(the file is damaged: delete it, or restore it, and run again)");
    return j;
  }

 private:
  sqlite3* db_;
  sqlite3_stmt* s_ = nullptr;
};

// BEGIN IMMEDIATE ... COMMIT, rolled back when the scope is left by an exception.
class Transaction {
 public:
  explicit Transaction(sqlite3* db) : db_(db) { exec("BEGIN IMMEDIATE"); }
  ~Transaction() {
    if (!done_) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
  }
  void commit() {
    exec("COMMIT");
    done_ = true;
  }

 private:
  void exec(const char* sql) {
    char* err = nullptr;
    if (const int rc = sqlite3_exec(db_, sql, nullptr, nullptr, &err); rc != SQLITE_OK) {
      const std::string msg = err ? err : "unknown error";
      sqlite3_free(err);
      sqlite_failure(rc, file_of(db_) + ": " + sql + ": " + msg);
    }
  }
  sqlite3* db_;
  bool done_ = false;
};

// Keyframes as one float32 array, frame after frame: t, q_right, q_left, then per body (G, the target, each
// neighbour) its position and quaternion (w x y z). The layout JSON holds the neighbour count and, per phase
// boundary, its frame.
struct EncodedFrames {
  nlohmann::json layout;
  std::vector<float> floats;
};
constexpr std::size_t kFrameHead = 3, kPoseFloats = 7;

void push_pose(std::vector<float>& f, const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  for (double v : {X.translation().x(), X.translation().y(), X.translation().z(), q.w(), q.x(), q.y(), q.z()})
    f.push_back(static_cast<float>(v));
}
Eigen::Isometry3d read_pose(const float* f) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(f[0], f[1], f[2]);
  X.linear() = Eigen::Quaterniond(f[3], f[4], f[5], f[6]).normalized().toRotationMatrix();
  return X;
}

EncodedFrames encode_frames(const std::vector<StoredFrame>& frames) {
  EncodedFrames e;
  const std::size_t neighbours = frames.empty() ? 0 : frames[0].X_WN.size();
  e.layout = {{"neighbours", neighbours}, {"events", nlohmann::json::array()}};
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const StoredFrame& k = frames[i];
    GLAB_ASSERT(k.X_WN.size() == neighbours);
    if (!k.event.empty()) e.layout["events"].push_back({i, k.event});
    for (double v : {k.t, k.q_right, k.q_left}) e.floats.push_back(static_cast<float>(v));
    push_pose(e.floats, k.X_WG);
    push_pose(e.floats, k.X_WO);
    for (const Eigen::Isometry3d& X : k.X_WN) push_pose(e.floats, X);
  }
  return e;
}

std::vector<StoredFrame> decode_frames(const nlohmann::json& layout, const std::string& blob, const std::string& file) {
  auto damaged = [&] {
    return InputError(file + ": stored keyframes do not match their layout; rule: a results database gripperlab "
                      "wrote (the file is damaged)");
  };
  if (!layout.is_object() || !layout.contains("neighbours") || !layout["neighbours"].is_number_unsigned() ||
      !layout.contains("events") || !layout["events"].is_array())
    throw damaged();
  const std::size_t neighbours = layout["neighbours"].get<std::size_t>();
  if (neighbours > 10000) throw damaged();
  const std::size_t per_frame = kFrameHead + kPoseFloats * (2 + neighbours);
  if (blob.size() % (per_frame * sizeof(float)) != 0) throw damaged();
  std::vector<float> f(blob.size() / sizeof(float));
  if (!blob.empty()) std::memcpy(f.data(), blob.data(), blob.size());
  std::vector<StoredFrame> frames(f.size() / per_frame);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const float* p = f.data() + i * per_frame;
    StoredFrame& k = frames[i];
    k.t = p[0];
    k.q_right = p[1];
    k.q_left = p[2];
    k.X_WG = read_pose(p + kFrameHead);
    k.X_WO = read_pose(p + kFrameHead + kPoseFloats);
    for (std::size_t n = 0; n < neighbours; ++n) k.X_WN.push_back(read_pose(p + kFrameHead + kPoseFloats * (2 + n)));
  }
  for (const nlohmann::json& ev : layout["events"]) {
    if (!ev.is_array() || ev.size() != 2 || !ev[0].is_number_unsigned() || !ev[1].is_string() ||
        ev[0].get<std::size_t>() >= frames.size())
      throw damaged();
    frames[ev[0].get<std::size_t>()].event = ev[1].get<std::string>();
  }
  return frames;
}

void require_schema(const std::filesystem::path& file, std::int64_t version) {
  if (version != kSchemaVersion)
    throw InputError(file.string() + ": results database schema " + std::to_string(version) +
                     (version < kSchemaVersion ? " (an older gripperlab's, with other cache keys)" : "") +
                     "; rule: this gripperlab reads schema " + std::to_string(kSchemaVersion) +
                     " (run into a new --out folder)");
}

}  // namespace

ResultsDb::ResultsDb(const std::filesystem::path& file, bool read_only) : path_(file) {
  std::error_code ec;  // a path that cannot be looked up (too long, a loop) holds no database either
  if (read_only && !std::filesystem::exists(file, ec))
    throw InputError(file.string() + ": no such results database");
  const int flags = read_only ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  if (const int rc = sqlite3_open_v2(file.c_str(), &db_, flags, nullptr); rc != SQLITE_OK) {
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
    // Before anything is written: an older schema's database is refused as it is, never upgraded in place.
    if (!empty) require_schema(file, scalar("PRAGMA user_version"));
    if (!read_only) {
      exec("PRAGMA journal_mode=WAL");
      exec("PRAGMA synchronous=NORMAL");  // WAL + NORMAL: a killed process loses no committed transaction
      if (empty) {
        // The tables and the header's ids in one transaction: a process killed while creating the database leaves
        // it empty (and so rebuilt by the next run), never tables without the application id.
        Transaction create(db_);
        exec(kSchema);
        exec(("PRAGMA application_id=" + std::to_string(kApplicationId)).c_str());
        exec(("PRAGMA user_version=" + std::to_string(kSchemaVersion)).c_str());
        create.commit();
      }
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
  return s.json(0).get<std::vector<std::string>>();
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
  e.design = s.text(2).empty() ? nlohmann::json() : s.json(2);
  e.indices = s.json(3);
  e.summary = s.json(4);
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
  Statement g(db_, "INSERT OR IGNORE INTO grasps(evaluation, round, position, outcome, record, wall_ms) "
                   "VALUES(?, ?, ?, ?, ?, ?)");
  for (const StoredGrasp& x : grasps)
    g.bind(1, e.key).bind(2, x.round).bind(3, x.position).bind(4, x.outcome).bind(5, x.record.dump()).bind(6, x.wall_ms).run();
  Statement k(db_, "INSERT OR IGNORE INTO keyframes(evaluation, round, position, outcome, layout, frames) "
                   "VALUES(?, ?, ?, ?, ?, ?)");
  for (const StoredKeyframes& x : keyframes) {
    const EncodedFrames enc = encode_frames(x.frames);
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
    x.frames = decode_frames(s.json(3), s.blob(4), file_of(db_));
    v.push_back(std::move(x));
  }
  return v;
}

std::vector<StoredGrasp> ResultsDb::grasps(const std::string& evaluation_key) const {
  Statement s(db_, "SELECT round, position, outcome, record, wall_ms FROM grasps WHERE evaluation = ? "
                   "ORDER BY round, position");
  s.bind(1, evaluation_key);
  std::vector<StoredGrasp> v;
  while (s.step())
    v.push_back({static_cast<int>(s.integer(0)), static_cast<int>(s.integer(1)), s.text(2), s.json(3), s.real(4)});
  return v;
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
  c.definition = s.json(7);
  c.result = s.json(8);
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
  while (s.step()) v.push_back({s.text(0), s.json(1)});
  return v;
}

std::vector<std::string> ResultsDb::cell_keys() const {
  Statement s(db_, "SELECT key FROM cells ORDER BY experiment, ordinal, key");
  std::vector<std::string> v;
  while (s.step()) v.push_back(s.text(0));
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
  TriangleMesh m;
  m.vertices.resize(v.size() / sizeof(Eigen::Vector3d));
  m.faces.resize(f.size() / sizeof(m.faces[0]));
  std::memcpy(static_cast<void*>(m.vertices.data()), v.data(), m.vertices.size() * sizeof(Eigen::Vector3d));
  std::memcpy(m.faces.data(), f.data(), m.faces.size() * sizeof(m.faces[0]));
  for (const auto& face : m.faces)
    for (int i : face) GLAB_ASSERT(i >= 0 && static_cast<std::size_t>(i) < m.vertices.size());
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
  while (s.step()) v.push_back(s.json(0));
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
  add("SELECT evaluation, round, position, outcome, record FROM grasps ORDER BY evaluation, round, position", 5);
  add("SELECT evaluation, round, position, outcome, layout, hex(frames) FROM keyframes "
      "ORDER BY evaluation, round, position", 6);
  return all.digest().hex();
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
