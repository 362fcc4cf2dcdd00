// Grows a results database without simulating, for the scale benchmark (results_scale_bench.cpp) and its unit test
// at 10^4 grasps (tests/runner/results_scale_test.cpp): clones of the template's cells through the database API,
// each evaluation with `grasps` target records cycled from the template's (and perturbed and swept records in the
// template's proportions). Clone k of a cell gets keys derived from (key, k) and its study's name suffixed "#k", so
// clones of one copy number written into different files (shards) merge without conflict, the same copy number always
// gives the same rows, and each clone is a cell of its own name (scenes and designs keep theirs: the report draws
// each once).
#pragma once

#include <sqlite3.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "geometry/content_hash.hpp"
#include "results/results_db.hpp"

namespace glab::growth {


struct TemplateCell {
  StoredCell cell;
  std::vector<CellEvaluation> evaluations;
};

// A consistent copy of the template (its WAL folded in), written by SQLite itself.
inline void copy_database(const std::filesystem::path& from, const std::filesystem::path& to) {
  std::filesystem::remove(to);
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(from.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    std::fprintf(stderr, "%s: cannot open\n", from.c_str());
    std::exit(1);
  }
  // The target is bound, not spliced into the statement: a path may hold a quote.
  sqlite3_stmt* vacuum = nullptr;
  const bool done = sqlite3_prepare_v2(db, "VACUUM INTO ?1", -1, &vacuum, nullptr) == SQLITE_OK &&
                    sqlite3_bind_text(vacuum, 1, to.c_str(), -1, SQLITE_TRANSIENT) == SQLITE_OK &&
                    sqlite3_step(vacuum) == SQLITE_DONE;
  if (!done) {
    std::fprintf(stderr, "%s: %s\n", to.c_str(), sqlite3_errmsg(db));
    std::exit(1);
  }
  sqlite3_finalize(vacuum);
  sqlite3_close(db);
}

// `count` records of one round cycled from `from`, starting `shift` records in, at positions 0..count-1.
inline void cycle_round(const std::vector<StoredGrasp>& from, std::size_t count, std::size_t shift,
                 std::vector<StoredGrasp>& out) {
  for (std::size_t i = 0; i < count && !from.empty(); ++i) {
    StoredGrasp g = from[(i + shift) % from.size()];
    g.position = static_cast<int>(i);
    out.push_back(std::move(g));
  }
}

inline std::string clone_key(const std::string& key, std::size_t copy) {
  return content_hash(key + "/" + std::to_string(copy));
}

struct Written {
  std::size_t copies = 0, of = 0, evaluations = 0, grasps = 0, cells = 0;
};

// Adds the clones of `db`'s experiment's cells (see the top of the file) and lists every copy's cells as the
// experiment's expansion, as a shard of a real run lists its whole expansion.
inline Written grow(ResultsDb& db, std::size_t evaluations, std::size_t grasps, std::size_t shard, std::size_t shards,
             std::size_t variant) {
  const std::string experiment = db.experiment_named("");
  std::vector<TemplateCell> cells;
  std::size_t per_copy = 0;
  for (const std::string& key : db.experiment_cells(experiment)) {
    TemplateCell t{*db.cell(key), db.cell_evaluations(key)};
    per_copy += t.evaluations.size();
    cells.push_back(std::move(t));
  }
  if (per_copy == 0) {
    std::fprintf(stderr, "%s: the template's experiment has no evaluations\n", db.path().c_str());
    std::exit(1);
  }
  Written w;
  w.of = (evaluations + per_copy - 1) / per_copy;
  std::vector<std::string> keys;
  for (std::size_t copy = 0; copy < w.of; ++copy)
    for (const TemplateCell& t : cells) keys.push_back(clone_key(t.cell.key, copy));
  for (std::size_t copy = shard; copy < w.of; copy += shards) {
    ++w.copies;
    for (const TemplateCell& t : cells) {
      std::vector<CellEvaluation> labels;
      for (const CellEvaluation& ce : t.evaluations) {
        StoredEvaluation e = *db.evaluation(ce.evaluation);
        const std::vector<StoredGrasp> stored = db.grasps(e.key);
        std::vector<StoredGrasp> rounds[3];
        for (const StoredGrasp& g : stored) rounds[std::clamp(g.round, 0, 2)].push_back(g);
        // Each round grows by the factor that brings the first (or the only) one to `grasps`.
        const std::size_t base = std::max<std::size_t>(1, !rounds[0].empty() ? rounds[0].size() : stored.size());
        std::vector<StoredGrasp> records;
        for (const auto& round : rounds)
          cycle_round(round, (round.size() * grasps + base - 1) / base, copy + variant, records);
        e.key = clone_key(e.key, copy);
        db.put_evaluation(e, records, db.keyframes(ce.evaluation));
        labels.push_back({e.key, ce.label});
        ++w.evaluations;
        w.grasps += records.size();
      }
      StoredCell c = t.cell;
      c.key = clone_key(c.key, copy);
      c.study.append("#").append(std::to_string(copy));  // each clone its own cell for `compare`, which matches cells by name
      db.put_cell(c, labels);
      ++w.cells;
    }
  }
  db.put_experiment(experiment, db.experiment_text(experiment), keys);
  return w;
}

}  // namespace glab::growth
