#pragma once
// The store of a worst-case search (SQLite, layout "ahtsim-worst-case-store/1"): every
// evaluation, keyed by its input x (the exact bits of each double), committed as soon as it
// is made. A search run again on the same store finds each point it asks for there, so an
// interrupted search resumes where it stopped and ends where an uninterrupted one would
// (study/worst_case_search.h: a start's sequence of points depends only on the values it
// gets back). The store also holds what makes an evaluation's value: a text naming the
// model, shaker, objective, constraint, solver and variables; opening a store made for a
// different one is refused, since its values would not be this search's.
//
// Tables: meta(key, value): format, identity, ahtsim_version, created;
// evaluations(key, x, ok, reason, objective, constraint, peak_angular_velocity_rad_per_s,
// peak_angular_acceleration_rad_per_s2, peak_positive_torque_<joint>_Nm,
// peak_negative_torque_<joint>_Nm, positive_ratio_<joint>, negative_ratio_<joint>, steps).
// Thread-safe: calls are serialised on one connection.
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "ahtsim/study/worst_case.h"

struct sqlite3;

namespace ahtsim::study {

class WorstCaseStore {
 public:
  /// Opens or creates the store at `path` for a search whose evaluations are described by
  /// `identity`. Throws ahtsim::Error naming the file when it cannot be opened, is not a
  /// worst-case store, or was made for another identity.
  WorstCaseStore(const std::string& path, const std::string& identity);
  ~WorstCaseStore();
  WorstCaseStore(const WorstCaseStore&) = delete;
  WorstCaseStore& operator=(const WorstCaseStore&) = delete;

  std::optional<WorstCaseEvaluation> find(const std::vector<double>& x) const;
  void put(const std::vector<double>& x, const WorstCaseEvaluation& e);
  long size() const;
  const std::string& path() const { return path_; }

  /// The key of x: each double's 64 bits in hex, comma-separated.
  static std::string key(const std::vector<double>& x);

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
  mutable std::mutex mutex_;
};

}  // namespace ahtsim::study
