// The results database: one SQLite file per output folder holding everything a run produced, enough to recompute
// every index and redraw every plot without simulating again. The runner writes it; reports and exports read it.
//
// Tables (JSON columns hold the same JSON the CLI prints; doubles round-trip exactly, in JSON and typed columns alike):
//   experiments       name, the experiment file's text, and the keys of its cells in order (the latest expansion)
//   designs           key (of the parameters) -> parameters in user units
//   evaluations       key (content hash of every input) -> kind (evaluation | sweep), labels, indices, summary
//   grasps            per evaluation: round (0 targets, 1 perturbed, 2 swept), position, outcome, the record in typed
//                     columns (results/detail/grasp_codec.hpp, docs/results-format.md), wall_ms
//   cells             key -> experiment, ordinal, kind, object, task, design, definition, result
//   cell_evaluations  the evaluations of a cell, in order, with their labels (slice point, trial number, ...)
//   keyframes         per evaluation: the representative grasps (the first of each outcome), their frames as float32
//   meshes            key (content hash) -> a triangle mesh (object, neighbours, fingers) for the report's pictures
//   runs              one row per `gripperlab run` (start, end, shard, threads, version); not part of the results
//
// Crash safety: WAL journal; an evaluation (its row and all its grasps) and a cell are each one transaction, so a
// killed writer leaves whole evaluations and whole cells, and a concurrent reader never sees half of either. Keys are
// primary keys and writes are INSERT OR IGNORE: a restarted run cannot double anything.
#pragma once

#include "geometry/content_hash.hpp"
#include "geometry/pose_json.hpp"
#include "results/study_kind.hpp"

#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "geometry/mesh.hpp"

struct sqlite3;

namespace glab {

struct StoredGrasp {
  int round = 0;  // 0 the evaluation's targets, 1 perturbed successes, 2 swept offsets
  int position = 0;
  std::string outcome;
  nlohmann::json record;  // record_to_json() without its timing
  double wall_ms = 0;
};

// One snapshot of a grasp's moving bodies (sim's Keyframe, stored in float32: 0.1 um at a metre).
struct StoredFrame {
  double t = 0;       // s
  std::string event;  // "" between phase boundaries; "start", "close", "first contact", "fingers stopped", ...
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity(), X_WO = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Isometry3d> X_WN;  // neighbours, the scene's order
  double q_right = 0, q_left = 0;       // m, each finger's distance from G's z axis
};

// The keyframes of one stored grasp (its round and position as in StoredGrasp).
struct StoredKeyframes {
  int round = 0;
  int position = 0;
  std::string outcome;
  std::vector<StoredFrame> frames;
};

struct StoredEvaluation {
  std::string key;
  std::string kind = "evaluation";  // or "sweep"
  std::string design_key;
  nlohmann::json design;   // parameters, user units
  nlohmann::json indices;  // indices_to_json(), or a sweep's class counts
  nlohmann::json summary;  // set sizes, feasibility, validity, ...
  double seconds = 0;
};

struct StoredCell {
  std::string key;
  std::string experiment;
  int ordinal = 0;  // position in the experiment's expansion
  StudyKind kind = StudyKind::evaluate;
  std::string study, object, task, design;
  nlohmann::json definition;  // every input that went into its key
  nlohmann::json result;      // a cell kind's own summary (best trial, class shares, ...)
  double seconds = 0;
};

struct CellEvaluation {
  std::string evaluation;  // key
  nlohmann::json label;    // e.g. {"cut_depth": 0.01} for a slice point, {"number": 3, "phase": "seed"} for a trial
};

// The schema this gripperlab writes (the database's user_version).
int results_schema_version();

class ResultsDb {
 public:
  // Opens or creates the file. Throws InputError naming it when it cannot be opened, is not a GripperLab database or
  // has a schema this gripperlab cannot read. Opened for writing, a schema-3 database (grasp records as JSON text) is
  // first migrated in place, in one transaction; read-only, it is refused with how to migrate it.
  explicit ResultsDb(const std::filesystem::path& file, bool read_only = false);
  ~ResultsDb();
  ResultsDb(const ResultsDb&) = delete;
  ResultsDb& operator=(const ResultsDb&) = delete;
  const std::filesystem::path& path() const { return path_; }

  void put_experiment(const std::string& name, const std::string& text, const std::vector<std::string>& cell_keys);
  // The cell keys of the experiment's latest expansion (empty when unknown).
  std::vector<std::string> experiment_cells(const std::string& name) const;
  std::vector<std::string> experiments() const;
  // `wanted`, or when it is empty the one experiment the database holds (InputError when it holds several or none).
  std::string experiment_named(const std::string& wanted) const;
  std::string experiment_text(const std::string& name) const;

  std::optional<StoredEvaluation> evaluation(const std::string& key) const;
  // The evaluation, its grasps and its keyframes, in one transaction.
  void put_evaluation(const StoredEvaluation& e, const std::vector<StoredGrasp>& grasps,
                      const std::vector<StoredKeyframes>& keyframes = {});
  // The evaluation's grasps by round and position, each record whole.
  std::vector<StoredGrasp> grasps(const std::string& evaluation_key) const;
  // The same without the records' contact lists, which no report or export reads.
  std::vector<StoredGrasp> grasp_summaries(const std::string& evaluation_key) const;
  std::vector<StoredKeyframes> keyframes(const std::string& evaluation_key) const;  // by round, position

  std::optional<StoredCell> cell(const std::string& key) const;
  void put_cell(const StoredCell& c, const std::vector<CellEvaluation>& evaluations);  // one transaction
  std::vector<CellEvaluation> cell_evaluations(const std::string& cell_key) const;
  // Every stored cell, by experiment and ordinal (cells of earlier expansions included).
  std::vector<std::string> cell_keys() const;

  // Stores a mesh under its content hash (returned); the same mesh twice is stored once.
  std::string put_mesh(const TriangleMesh& mesh);
  std::optional<TriangleMesh> mesh(const std::string& key) const;

  std::int64_t begin_run(const nlohmann::json& run);
  void finish_run(std::int64_t id, const nlohmann::json& run);
  nlohmann::json runs() const;

  // A hash of every result (cells, evaluations, grasps) in key order, leaving out timings and run metadata: two
  // databases with the same digest hold the same results.
  std::string results_digest() const;
  // Copies every row of another database in (INSERT OR IGNORE), in one transaction.
  void merge_from(const std::filesystem::path& other);
  // A compact copy of the whole database at `to` (VACUUM INTO), which must not exist.
  void copy_to(const std::filesystem::path& to) const;
  // evaluations.csv (one row per evaluation of each cell) and grasps.csv (one row per grasp of each cell), each row
  // named by its cell's study, object, task and design, with its slice point or sweep offset (results/results_export.cpp).
  void export_csv(const std::filesystem::path& dir) const;

 private:
  void exec(const char* sql) const;
  std::vector<StoredGrasp> read_grasps(const std::string& evaluation_key, bool contacts) const;
  sqlite3* db_ = nullptr;
  std::filesystem::path path_;
};

}  // namespace glab
