// One writer per study store (study/store.h): a second `study run` on a store another run is
// using stops at once with an error naming the store and the holder's pid (exit 2, no trial
// written twice); the claim ends with the Store, and with its process even when that is
// killed; another process holding SQLite's write lock (here: the test, through the sqlite3
// API) is waited for up to the busy timeout and then reported as using the store.
#include "ahtsim/study/store.h"

#include <fcntl.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <thread>

#include <gtest/gtest.h>

#include "ahtsim/error.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/model_file.h"
#include "ahtsim/io/study_file.h"
#include "ahtsim/study/runner.h"
#include "support/run_command.h"
#include "support/small_study.h"
#include "support/temp_dir_test.h"

namespace ahtsim::study {
namespace {

namespace fs = std::filesystem;

class StoreClaim : public ahtsim::testing::TempDirTest {
 protected:
  StoreClaim() : TempDirTest("claim") {}
  // A study of 0.3-s shakes (a few ms per trial); written to DIR/study.toml.
  PreparedStudy study(int trials, int seed = 7) const {
    const std::string text = testing::small_study_text("claim test study", trials, seed, 0.3);
    std::ofstream(path("study.toml")) << text;
    return io::prepare_study(io::parse_study(text, path("study.toml")));
  }
};

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "<no error>";
}

// Trials stored, read through SQLite directly (not through the Store under test).
long stored_trials(const std::string& store) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(store.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* q = nullptr;
  sqlite3_prepare_v2(db, "SELECT COUNT(*), COUNT(DISTINCT trial) FROM trials", -1, &q, nullptr);
  long n = -1;
  if (sqlite3_step(q) == SQLITE_ROW) {
    n = sqlite3_column_int64(q, 0);
    EXPECT_EQ(n, sqlite3_column_int64(q, 1)) << "a trial stored twice";
  }
  sqlite3_finalize(q);
  sqlite3_close(db);
  return n;
}

TEST_F(StoreClaim, ASecondWriterIsRefusedWhileTheFirstIsOpenAndAdmittedAfter) {
  const PreparedStudy p = study(4);
  const std::string store = path("s.sqlite");
  {
    Store first(store, p, io::format_model(p.model));
    EXPECT_TRUE(fs::exists(store + ".lock"));
    const std::string e = error_of([&] { Store second(store, p, io::format_model(p.model)); });
    EXPECT_NE(e.find(store + ": the store is in use by another ahtsim study run (pid " + std::to_string(::getpid()) + " on host "),
              std::string::npos) << e;
    EXPECT_NE(e.find("per " + store + ".lock"), std::string::npos) << e;
    EXPECT_EQ(Store::open_read_only(store).meta("study_name"), "claim test study");  // readers need no claim
    Store moved = std::move(first);                                                    // the claim moves along
    EXPECT_NE(error_of([&] { Store second(store, p, io::format_model(p.model)); }).find("in use"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(store + ".lock"));  // released and removed
  EXPECT_NO_THROW(Store(store, p, io::format_model(p.model)));
  // A refused open (another study: another seed; more trials would grow this one) releases its claim too.
  const PreparedStudy other = study(4, 8);
  EXPECT_NE(error_of([&] { Store s(store, other, io::format_model(other.model)); }).find("different"), std::string::npos);
  EXPECT_FALSE(fs::exists(store + ".lock"));
  EXPECT_NO_THROW(Store(store, p, io::format_model(p.model)));
}

TEST_F(StoreClaim, ASecondStudyRunStopsAtOnceNamingTheRunningOneAndAKilledRunReleasesIt) {
  // The first run (a child process): 3000 trials, far more than it finishes before the kill.
  study(3000);
  const std::string store = path("s.sqlite"), lock = store + ".lock";
  const pid_t first = fork();
  ASSERT_GE(first, 0);
  if (first == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, 1), dup2(null, 2);
    execl(AHTSIM_CLI, AHTSIM_CLI, "study", "run", path("study.toml").c_str(), "--store", store.c_str(), "--threads", "1",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Its claim names it once it holds it.
  const std::string holder = "pid " + std::to_string(first) + " on host ";
  bool claimed = false;
  for (int i = 0; i < 3000 && !claimed; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    claimed = fs::exists(lock) && io::read_text_file(lock).find(holder) == 0;
  }
  ASSERT_TRUE(claimed) << "the first run never claimed " << store;
  const auto second = testing::run_cli("study run " + path("study.toml") + " --store " + store + " --threads 1");
  const bool first_still_running = ::waitpid(first, nullptr, WNOHANG) == 0;
  kill(first, SIGKILL);
  int status = 0;
  waitpid(first, &status, 0);
  ASSERT_TRUE(first_still_running) << "the first run ended before the second started";
  EXPECT_EQ(second.exit_code, 2) << second.output;
  EXPECT_NE(second.output.find("ahtsim: error: " + store + ": the store is in use by another ahtsim study run (" + holder),
            std::string::npos) << second.output;
  EXPECT_EQ(second.output.find("UNIQUE"), std::string::npos) << second.output;
  EXPECT_EQ(second.output.find("  trials "), std::string::npos) << "the second run ran trials:\n" << second.output;
  const long stored = stored_trials(store);  // each trial once
  EXPECT_GE(stored, 0);
  EXPECT_LT(stored, 3000);
  // Killed, the first run holds nothing: its stale lock file is claimed again at once.
  const PreparedStudy p = study(3000);
  EXPECT_NO_THROW(Store(store, p, io::format_model(p.model)));
}

TEST_F(StoreClaim, AnotherProcessHoldingTheWriteLockIsWaitedForThenReported) {
  const PreparedStudy p = study(3);
  const std::string store = path("s.sqlite");
  { Store s(store, p, io::format_model(p.model)); }
  // The test holds SQLite's write lock (a transaction), as the sqlite3 shell in BEGIN IMMEDIATE would.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(store.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr), SQLITE_OK);
  const auto r = testing::run_cli("study run " + path("study.toml") + " --store " + store + " --busy-timeout 0.5");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("ahtsim: error: " + store + ": the store is in use by another process: it has held a write lock "
                          "on the file for over 0.5 s"),
            std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(store + ".lock")) << "the refused run kept its claim";
  // Released within the busy timeout, the lock is waited for and the store opens.
  std::thread holder([db] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    sqlite3_exec(db, "COMMIT", nullptr, nullptr, nullptr);
  });
  EXPECT_NO_THROW(Store(store, p, io::format_model(p.model), 30.0));
  holder.join();
  sqlite3_close(db);
  EXPECT_EQ(stored_trials(store), 0);
  // A nonsensical timeout is refused before anything is opened.
  EXPECT_NE(error_of([&] { Store s(path("t.sqlite"), p, io::format_model(p.model), -1.0); }).find("busy timeout -1 s"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(path("t.sqlite")));
}

}  // namespace
}  // namespace ahtsim::study
