// Schema 3 of the results database (gripperlab before issue 27: each grasp record one JSON text), written and hashed
// the way that version did, for the migration tests. The test side's own copy of the old format, so the tests
// check the migration against the format as it was rather than against today's reader.
#pragma once

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <string>

#include "geometry/content_hash.hpp"
#include "results/results_db.hpp"

namespace glab::test {

inline void sql(sqlite3* db, const std::string& text) {
  char* err = nullptr;
  ASSERT_EQ(sqlite3_exec(db, text.c_str(), nullptr, nullptr, &err), SQLITE_OK) << (err ? err : "") << " in " << text;
}

// A copy of a schema-4 database `from` as schema 3 wrote it: its grasps table holds each record's JSON text.
inline void write_schema3_copy(const std::filesystem::path& from, const std::filesystem::path& to) {
  std::filesystem::remove(to);
  std::vector<std::pair<std::string, StoredGrasp>> rows;
  {
    const ResultsDb src(from, true);
    for (const std::string& cell : src.cell_keys())
      for (const CellEvaluation& ce : src.cell_evaluations(cell))
        for (StoredGrasp& g : src.grasps(ce.evaluation)) rows.emplace_back(ce.evaluation, std::move(g));
  }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(from.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* vacuum = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db, "VACUUM INTO ?1", -1, &vacuum, nullptr), SQLITE_OK);
  sqlite3_bind_text(vacuum, 1, to.c_str(), -1, SQLITE_TRANSIENT);
  ASSERT_EQ(sqlite3_step(vacuum), SQLITE_DONE);
  sqlite3_finalize(vacuum);
  sqlite3_close(db);
  ASSERT_EQ(sqlite3_open(to.c_str(), &db), SQLITE_OK);
  sql(db, "BEGIN");
  sql(db, "DROP TABLE grasps");
  sql(db, "CREATE TABLE grasps(evaluation TEXT NOT NULL, round INTEGER NOT NULL, position INTEGER NOT NULL, "
          "outcome TEXT NOT NULL, record TEXT NOT NULL, wall_ms REAL NOT NULL, PRIMARY KEY(evaluation, round, "
          "position))");
  sqlite3_stmt* put = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db, "INSERT OR IGNORE INTO grasps VALUES(?, ?, ?, ?, ?, ?)", -1, &put, nullptr),
            SQLITE_OK);
  for (const auto& [evaluation, g] : rows) {
    const std::string record = g.record.dump();
    sqlite3_bind_text(put, 1, evaluation.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_int(put, 2, g.round);
    sqlite3_bind_int(put, 3, g.position);
    sqlite3_bind_text(put, 4, g.outcome.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(put, 5, record.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_double(put, 6, g.wall_ms);
    ASSERT_EQ(sqlite3_step(put), SQLITE_DONE);
    sqlite3_reset(put);
  }
  sqlite3_finalize(put);
  sql(db, "PRAGMA user_version=3");
  sql(db, "COMMIT");
  sqlite3_close(db);
}

// The digest as schema 3's gripperlab computed it: the rows' texts in key order, each field ended by 0x1f, each row
// by 0x1e and each table by 0x1d.
inline std::string schema3_digest(const std::filesystem::path& file) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  ContentHasher all;
  for (const char* query :
       {"SELECT key, experiment, ordinal, kind, study, object, task, design, definition, result FROM cells ORDER BY "
        "key",
        "SELECT cell, position, evaluation, label FROM cell_evaluations ORDER BY cell, position",
        "SELECT key, kind, design, indices, summary FROM evaluations ORDER BY key",
        "SELECT key, parameters FROM designs ORDER BY key",
        "SELECT evaluation, round, position, outcome, record FROM grasps ORDER BY evaluation, round, position",
        "SELECT evaluation, round, position, outcome, layout, hex(frames) FROM keyframes ORDER BY evaluation, round, "
        "position"}) {
    sqlite3_stmt* s = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(db, query, -1, &s, nullptr), SQLITE_OK) << query;
    while (sqlite3_step(s) == SQLITE_ROW) {
      for (int c = 0; c < sqlite3_column_count(s); ++c) {
        const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(s, c));
        all.add(std::string(text ? text : "", static_cast<std::size_t>(sqlite3_column_bytes(s, c)))).add("\x1f");
      }
      all.add("\x1e");
    }
    sqlite3_finalize(s);
    all.add("\x1d");
  }
  sqlite3_close(db);
  return all.digest().hex();
}

}  // namespace glab::test
