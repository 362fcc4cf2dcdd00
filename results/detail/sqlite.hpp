// Internal to results: SQLite calls with gripperlab's errors. A statement and a transaction that throw InputError
// for a file that is not a results database or is damaged, and IoError for the environment's failures (a full disk,
// an I/O error, a lock held past the timeout); every message names the file.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "geometry/errors.hpp"

namespace glab::detail {

// The database's file, for messages: every error names it.
inline std::string file_of(sqlite3* db) {
  const char* f = sqlite3_db_filename(db, "main");
  return f && *f ? f : "results database";
}

// A failed SQLite call: a file that is not a database, or a damaged one, is bad input; anything else (a full disk, an
// I/O error, a lock held past the timeout, a read-only file) is the environment's.
[[noreturn]] inline void sqlite_failure(int rc, const std::string& what) {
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
  Statement& bind(int i, const grasp_codec::Value& v) {
    using T = grasp_codec::Value::Type;
    switch (v.type) {
      case T::null: sqlite3_bind_null(s_, i); break;
      case T::integer: bind(i, v.integer); break;
      case T::real: bind(i, v.real); break;
      case T::text: bind(i, v.bytes); break;
      case T::blob: bind_blob(i, v.bytes.data(), v.bytes.size()); break;
    }
    return *this;
  }
  grasp_codec::Value value(int c) const {
    using T = grasp_codec::Value::Type;
    switch (sqlite3_column_type(s_, c)) {
      case SQLITE_INTEGER: return {T::integer, integer(c), 0, {}};
      case SQLITE_FLOAT: return {T::real, 0, real(c), {}};
      case SQLITE_TEXT: return {T::text, 0, 0, text(c)};
      case SQLITE_BLOB: return {T::blob, 0, 0, blob(c)};
      default: return {};
    }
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
  // Column c as JSON of the shape gripperlab writes there; a damaged value names the file, the column and the row.
  nlohmann::json json(int c, const char* column, const std::string& row,
                      const std::function<bool(const nlohmann::json&)>& shape) const {
    nlohmann::json j = json(c);
    if (!shape(j))
      throw InputError(file_of(db_) + ": " + column + " of " + row + " is not what gripperlab writes there (" +
                       j.dump().substr(0, 60) + "); rule: a results database gripperlab wrote (the file is damaged: "
                       "delete it, or restore it, and run again)");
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

}  // namespace glab::detail
