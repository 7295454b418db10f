#pragma once
// What every harness shares: the input as a string, the reader's own rejection
// (ahtsim::Error) accepted as a normal outcome, and everything else a finding.
//
// A finding is anything but "parsed" or "ahtsim::Error": another exception type (e.g.
// std::bad_alloc, std::out_of_range: a reader that does not check a size or an index read
// from the file), a crash or sanitizer report, a timeout or an allocation beyond libFuzzer's
// -rss_limit_mb / -malloc_limit_mb. Other exceptions abort so libFuzzer saves the input.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>

#include <unistd.h>

#include "ahtsim/error.h"

namespace ahtsim::fuzz {

inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// The origin named in messages, and against which relative paths in the input resolve:
// AHTSIM_FUZZ_ORIGIN (the campaign sets it to the seed's own folder, so that a setup file's
// data files are found), else `fallback` in the current directory.
inline std::string origin(const char* fallback) {
  const char* o = std::getenv("AHTSIM_FUZZ_ORIGIN");
  return o && *o ? std::string(o) : std::string(fallback);
}

// For readers that only take a path: the input written to a file of this process in the
// current directory (the campaign runs each harness in its own scratch folder), with the
// extension the reader dispatches on; removed again when the TempInput goes.
class TempInput {
 public:
  TempInput(const std::string& text, const std::string& extension)
      : path_(".fuzz-input-" + std::to_string(::getpid()) + extension) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) {
      std::fprintf(stderr, "fuzz harness: cannot write %s\n", path_.c_str());
      std::abort();
    }
  }
  ~TempInput() { std::remove(path_.c_str()); }
  TempInput(const TempInput&) = delete;
  TempInput& operator=(const TempInput&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Runs `read`; ahtsim::Error is the reader's normal rejection, anything else aborts.
template <class Read>
int run(Read&& read) {
  try {
    read();
  } catch (const ahtsim::Error&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz finding: exception other than ahtsim::Error: %s\n", e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz finding: non-std exception\n");
    std::abort();
  }
  return 0;
}

}  // namespace ahtsim::fuzz
