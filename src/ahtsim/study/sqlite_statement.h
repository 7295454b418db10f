#pragma once
// The SQLite glue the study layer's stores share (study/store.h, study/worst_case_store.h): a
// prepared statement that finalizes itself, and one-shot statements, each failure an
// ahtsim::Error naming the store's file.
#include <sqlite3.h>

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "ahtsim/error.h"

namespace ahtsim::study {

/// A prepared statement that finalizes itself.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const std::string& path) : db_(db), path_(path) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s_, nullptr) != SQLITE_OK)
      throw Error(path + ": SQLite: " + sqlite3_errmsg(db) + " in: " + sql);
  }
  ~Statement() { sqlite3_finalize(s_); }
  Statement& bind(int i, double v) { return check(sqlite3_bind_double(s_, i, v)); }
  Statement& bind(int i, long v) { return check(sqlite3_bind_int64(s_, i, v)); }
  Statement& bind(int i, const std::string& v) { return check(sqlite3_bind_text(s_, i, v.c_str(), -1, SQLITE_TRANSIENT)); }
  bool step() {
    const int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw Error(path_ + ": SQLite: " + sqlite3_errmsg(db_));
  }
  double real(int c) const { return sqlite3_column_double(s_, c); }
  /// NaN for an empty (NULL) cell: a value the store's layout did not keep.
  double real_or_nan(int c) const { return sqlite3_column_type(s_, c) == SQLITE_NULL ? std::nan("") : real(c); }
  long integer(int c) const { return static_cast<long>(sqlite3_column_int64(s_, c)); }
  std::string text(int c) const {
    const unsigned char* t = sqlite3_column_text(s_, c);
    return t ? reinterpret_cast<const char*>(t) : "";
  }
  int columns() const { return sqlite3_column_count(s_); }
  /// A cell as exact text: doubles in their shortest round-trip form.
  std::string exact(int c) const {
    return sqlite3_column_type(s_, c) == SQLITE_FLOAT ? fmt::format("{}", real(c)) : text(c);
  }

 private:
  Statement& check(int rc) {
    if (rc != SQLITE_OK) throw Error(path_ + ": SQLite bind: " + sqlite3_errmsg(db_));
    return *this;
  }
  sqlite3* db_;
  sqlite3_stmt* s_ = nullptr;
  std::string path_;
};

/// Runs `sql` (one or more statements without results) on `db`.
inline void exec_on(sqlite3* db, const std::string& path, const std::string& sql) {
  char* err = nullptr;
  if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string why = err ? err : "?";
    sqlite3_free(err);
    throw Error(path + ": SQLite: " + why);
  }
}

}  // namespace ahtsim::study
