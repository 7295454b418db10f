#pragma once
// A test fixture that owns a fresh folder: TMP/ahtsim_<prefix>_<pid>_<test name>, emptied
// before each test and removed after it, so tests running in parallel (ctest -j) never share
// files.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include <gtest/gtest.h>

namespace ahtsim::testing {

class TempDirTest : public ::testing::Test {
 protected:
  explicit TempDirTest(std::string prefix) : prefix_(std::move(prefix)) {}
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("ahtsim_" + prefix_ + "_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  /// A path inside the test's folder.
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  /// Writes `text` to a file of the test's folder; its path.
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return path(name);
  }
  std::filesystem::path dir_;

 private:
  std::string prefix_;
};

}  // namespace ahtsim::testing
